#pragma once
// Where the simulator meets the production code, as a robot's drivers and ROS topics would
// connect them: the Husky as the navigator's robot, the costmap stacks as its costmaps, the
// pipeline's output fanned out to both stacks, and the camera's frames into the pipeline.
//
// The robot's frames are estimates (robot_frames.hpp): odom → base_link from the wheel odometry,
// map → odom from the localiser; with `localisation: perfect` both are the ground truth.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "msgs/geometry.hpp"
#include "navigation/nav_interfaces.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/perception/frame_sync.hpp"
#include "pipeline/perception/perception_pipeline.hpp"
#include "sim/camera.hpp"

namespace ob::sim {
class Simulator;
}

namespace ob::runner {

class RobotFrames;
class SegmentationTally;

//! The simulated Husky as the navigator sees it, through its estimated frames: base_link in map
//! and in odom, map → odom, the odometry's body twist; commands held until the next one.
class SimRobot : public navigation::RobotInterface {
 public:
  SimRobot(sim::Simulator& sim, const RobotFrames& frames) : sim_(sim), frames_(frames) {}
  msgs::Pose2D pose() const override;
  msgs::Pose2D localPose() const override;
  msgs::Pose2D localInGlobal() const override;
  msgs::Twist velocity() const override;
  void command(const msgs::Twist& cmd) override;

 private:
  sim::Simulator& sim_;
  const RobotFrames& frames_;
};

//! A CostmapStack as the navigator's costmap (Costmap2DROS: the grid, clear_entirely, the
//! footprint, track_unknown_space).
class NavCostmap : public navigation::CostmapInterface {
 public:
  explicit NavCostmap(costmap::CostmapStack& stack) : stack_(stack) {}
  const costmap::Costmap2D& costmap() const override { return stack_.getCostmap(); }
  void clearEntirely() override { stack_.resetLayers(); }
  costmap::Footprint footprint() const override { return stack_.getRobotFootprint(); }
  bool isTrackingUnknown() const override { return stack_.config().track_unknown_space; }

 private:
  costmap::CostmapStack& stack_;
};

//! Hands the pipeline's output to every stack, as two ROS subscribers of the same topics would
//! get it; each stack keeps what its layers subscribe to. The pipeline publishes in odom; a stack
//! in map gets it transformed with map → odom at the message's stamp (as its ObservationBuffer
//! would with TF), and drops it when that stamp is outside the kept history. With perfect
//! localisation map ≡ odom and the frame is only relabelled. The stacks and the frames must
//! outlive the fan-out.
class CostmapFanOut : public perception::CostmapSink {
 public:
  //! `frames` null: map ≡ odom (a relabel), as with perfect localisation.
  explicit CostmapFanOut(std::vector<costmap::CostmapStack*> stacks, const RobotFrames* frames = nullptr)
      : stacks_(std::move(stacks)), frames_(frames) {}
  //! A lazy cloud stays lazy: a map-frame stack gets one that is moved when it is made.
  void addPointCloud(const std::string& topic, const msgs::Lazy<msgs::PointCloud>& cloud,
                     const msgs::Point& origin) override;
  void addLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                    const msgs::TransformStamped& laser_in_global) override;
  //! Messages a map-frame stack did not get: no map → odom at their stamp.
  std::uint64_t droppedNoTransform() const { return dropped_no_transform_; }

 private:
  //! map → odom at `stamp` when `stack` needs the message moved out of `frame` (odom), the
  //! identity when a relabel is exact (same frame, or perfect localisation), none to drop it.
  std::optional<msgs::Pose2D> transformFor(const costmap::CostmapStack& stack, const std::string& frame,
                                           msgs::Time stamp);

  std::vector<costmap::CostmapStack*> stacks_;
  const RobotFrames* frames_;
  std::uint64_t dropped_no_transform_ = 0;
};

//! The camera's frames into the pipeline, through a FrameSync of the pipeline's own parameters.
//! Frames the simulator delivered without pixels (its lazy camera) go into the sync as headers
//! and are rendered only when a set of them comes out, so 2 frames of 10 a second are rendered,
//! not 10; sync and gate look at stamps only, so the pipeline sees what an eager camera gives.
class CameraFeed {
 public:
  //! `tally` gets the labels and object ids of every frame that is rendered (the segmentation's
  //! ground truth); they are moved, not copied.
  CameraFeed(sim::Simulator& sim, perception::PerceptionPipeline& pipeline, SegmentationTally& tally);

  //! One frame of the simulator (its camera info to the pipeline, its images to the sync).
  void add(sim::CameraFrame frame);
  //! The sync's counters (the pipeline's own sync sees no frame).
  std::uint64_t syncedSets() const { return sync_.syncedSets(); }
  std::uint64_t skippedByRate() const { return sync_.skippedByRate(); }

 private:
  //! A frame delivered without pixels, waiting for the sync. Its images are looked up by their
  //! own stamps — the sync may pair the RGB of one frame with the depth of another after a drop —
  //! and moved out once used (the sync uses each message once).
  struct Unrendered {
    sim::CameraFrame frame;
    msgs::Time rgb_stamp, depth_stamp;
  };
  static constexpr std::size_t kUnrenderedKept = 64;  // frames waiting for the sync (~6 s at 10 Hz)

  void onSynced(const perception::ImageConstPtr& rgb, const perception::ImageConstPtr& depth,
                const perception::ImageConstPtr& labels);
  Unrendered& renderedWith(msgs::Time stamp, bool is_depth);

  sim::Simulator& sim_;
  perception::PerceptionPipeline& pipeline_;
  SegmentationTally& tally_;
  perception::FrameSync sync_;
  std::deque<Unrendered> unrendered_;
};

}  // namespace ob::runner
