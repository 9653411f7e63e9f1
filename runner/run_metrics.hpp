#pragma once
// What a run measures of each goal, against the simulator's ground truth: distance driven,
// clearance, collisions, the cells the TraversabilityLayer cleared over SOLID objects (false
// clears) and the segmentation's confusion counts. Ground truth is used here only, never to
// navigate.

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <unordered_set>
#include <vector>

#include "common/detection_metrics.hpp"
#include "msgs/image.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/perception/annotation.hpp"
#include "pipeline/perception/perception_pipeline.hpp"
#include "pipeline/perception/segmentation_metrics.hpp"
#include "records/results.hpp"
#include "sim/ground_truth.hpp"

namespace ob::runner {

//! What the run loop measures of one goal.
struct GoalTally {
  double driven = 0.0;                                             //!< [m] ground-truth path length
  double min_clearance = std::numeric_limits<double>::infinity();  //!< [m] footprint to a SOLID object
  std::vector<records::CollisionEvent> collisions;
  std::unordered_set<std::uint64_t> false_clear_cells;  //!< FalseClearCounter's cell keys
  std::optional<double> planned_length;                 //!< [m] the first successful plan
  // Localisation error samples (one per control period) and the events while lost.
  std::size_t loc_samples = 0;
  double loc_sum_xy = 0.0, loc_max_xy = 0.0;    //!< [m]
  double loc_sum_yaw = 0.0, loc_max_yaw = 0.0;  //!< [rad]
  int collisions_while_lost = 0;
  int false_clears_while_lost = 0;
};

//! Counts the cells a stack's TraversabilityLayers lowered in its last update that hold a SOLID
//! object in the ground truth. The truth raster is at half the costmap resolution and a costmap
//! cell counts when any of its four sub-cells holds an object, so a thin post is not missed.
class FalseClearCounter {
 public:
  FalseClearCounter(const sim::GroundTruth& truth, double costmap_resolution);

  //! Adds to `cells` the costmap cells (keyed by their centre on a world-aligned grid of the
  //! costmap's resolution) that the stack's enabled TraversabilityLayers lowered in its last update
  //! and that hold a SOLID object. `world_from_costmap`: where the costmap's frame really lies
  //! in the world when the robot's estimate is off (RobotFrames::worldFromEstimated); none when
  //! the frames coincide.
  void count(const costmap::CostmapStack& stack, std::unordered_set<std::uint64_t>& cells,
             const std::optional<msgs::Pose2D>& world_from_costmap = std::nullopt) const;

 private:
  sim::SolidRaster raster_;
  double res_ = 0.025, ox_ = 0, oy_ = 0;  // [m/cell], [m] world frame
  unsigned sx_ = 0, sy_ = 0;
};

//! Segmentation metrics of the frames the pipeline handed on, against the annotation
//! (perception/annotation.hpp) of the simulator's labels and object ids of the same RGB stamp:
//! the pixel confusion counts, and the instance counts (instance_metrics.hpp) of Table I.
class SegmentationTally {
 public:
  //! The truth is the one ground truth, perception::annotateFrame() (kAnnotationClosingPx).
  SegmentationTally() = default;
  //! Keeps the ground truth of a rendered frame (at most the newest 64) until the pipeline hands it on:
  //! its label image and the scene object id per pixel (row-major, the labels' size; null or empty
  //! when the camera gave none: obstacles are then split by label components).
  void rememberFrame(const std::shared_ptr<const msgs::Image>& labels,
                     const std::shared_ptr<const std::vector<std::uint32_t>>& objects);
  //! Call after spinUntil(); measures the newest handed-on frame when one was added.
  void update(const perception::PerceptionPipeline& pipeline);
  records::SegmentationCounts counts() const;
  void resetGoal();

 private:
  struct Truth {
    std::shared_ptr<const msgs::Image> labels;
    std::shared_ptr<const std::vector<std::uint32_t>> objects;
  };
  std::map<std::int64_t, Truth> truth_;  // by stamp [ns]
  std::uint64_t delivered_ = 0;
  std::uint64_t frames_ = 0;
  perception::ConfusionMatrix total_;
  DetectionCounts instances_;
};

//! Fills the record's measured fields from a goal's tallies; `sim_time` [s] is the goal's sim
//! time, `wall_time` [s] what it took.
void fillGoalMetrics(records::GoalRecord& r, const GoalTally& tally, const SegmentationTally& segmentation,
                     double sim_time, double wall_time);

}  // namespace ob::runner
