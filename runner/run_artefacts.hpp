#pragma once
// The engine's side of the run folder (records/run_folder.hpp has its format): the logs a run
// accumulates while it runs — events.jsonl, trajectory.csv, plan.csv — and the writers of the
// files that need the simulator or the costmaps (top-down map, costmap PNGs, perception.json).

#include <optional>
#include <string>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/time.hpp"
#include "navigation/nav_events.hpp"
#include "pipeline/costmap/costmap_2d.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/perception/external_segmenter.hpp"
#include "pipeline/perception/perception_pipeline.hpp"
#include "planner/path.hpp"
#include "records/results.hpp"
#include "records/run_folder.hpp"
#include "sim/polygon.hpp"

namespace ob::sim {
class Simulator;
}

namespace ob::runner {

//! events.jsonl, trajectory.csv and plan.csv as they grow. Every event — the navigator's and the
//! simulator's collisions — is written by event(), one JSON object per line with the goal index.
class RunLog {
 public:
  //! A navigator event (navEventToJson) of goal `goal_index`.
  void event(const navigation::NavEvent& e, int goal_index);
  //! A contact with a SOLID object, at `stamp` (sim clock).
  void collision(const records::CollisionEvent& c, msgs::Time stamp, int goal_index);
  //! The robot's ground-truth pose at `t` and its own estimate of it (map → base_link): a
  //! trajectory row and a point of the driven path.
  void sample(msgs::Time t, const msgs::Pose2D& pose, const msgs::Pose2D& estimate, int goal_index);
  //! The first plan of a goal.
  void plan(const planner::Path& path, int goal_index);

  const std::string& events() const { return events_; }
  const std::string& trajectory() const { return trajectory_; }
  const std::string& plans() const { return plans_; }
  //! The sampled positions, as in trajectory.csv [m], world frame.
  const std::vector<sim::Vec2>& driven() const { return driven_; }

 private:
  std::string events_;
  std::string trajectory_ = records::kTrajectoryHeader;
  std::string plans_ = records::kPlanHeader;
  std::vector<sim::Vec2> driven_;
};

//! A costmap as an RGBA PNG (costmap::encodeCostmapPng) with its geometry .json beside it.
void writeCostmapImage(const costmap::Costmap2D& map, const std::string& frame, const std::string& png_path);

//! The run's costmap moments (records::MomentIndex): both costmaps, encoded, at the first control
//! step at or after each multiple of records::kMomentPeriod, and the first vegetation contact.
//! Reads the costmaps and the clock only, so a run's numbers are the same with or without it.
class CostmapMoments {
 public:
  //! After every control step (and once at t = 0): `on_vegetation` when the robot touches
  //! vegetation that slows it.
  void observe(msgs::Time now, bool on_vegetation, const costmap::CostmapStack& local,
               const costmap::CostmapStack& global);
  //! moments/*.png (+ .json) and moments/moments.json into the run folder `dir`.
  void write(const std::string& dir) const;

 private:
  struct Image {
    std::string png, geometry;
  };
  struct Moment {
    double t = 0.0;  // [s] nominal
    Image local, global;
  };
  std::vector<Moment> moments_;
  std::optional<double> first_vegetation_;
  long next_ = 0;  // index k of the next moment, at k · kMomentPeriod
};

//! What a finished run leaves besides scenario.yaml, written into `dir` in this order:
//! nav2_params.yaml, events.jsonl, trajectory.csv, plan.csv, topdown.png (+ topdown_path.png),
//! topdown.json, the final costmaps, perception.json, and records.jsonl last.
struct RunArtefacts {
  std::string nav2_params_yaml;
  const RunLog* log = nullptr;
  sim::Simulator* sim = nullptr;                      //!< the world and the robot's final pose
  const std::vector<sim::Vec2>* footprint = nullptr;  //!< [m] robot frame, drawn at the final pose
  const costmap::CostmapStack* local = nullptr;
  const costmap::CostmapStack* global = nullptr;
  std::string segmenter;           //!< the segmenter's name
  std::string segmenter_identity;  //!< perception::segmenterIdentity()
  //! The external back-end's measured wall time per frame beside its simulated latency
  //! (perception.json "external"; machine-dependent, like log.txt).
  struct ExternalTiming {
    std::string child_name, reply_form, classes;  //!< what the child said in READY
    double latency = 0.0;                         //!< [s] the simulated delay the costmap saw
    perception::ExternalSegmenterStats stats;
  };
  std::optional<ExternalTiming> external;
  perception::PerceptionStats perception;  //!< the pipeline's counters (sync: the camera feed's)
  const std::vector<records::GoalRecord>* records = nullptr;
  //! Clouds and scans the map-frame costmap did not get: no map → odom at their stamp.
  std::uint64_t dropped_no_map_transform = 0;
  const CostmapMoments* moments = nullptr;  //!< written before records.jsonl when set
};
void writeRunArtefacts(const std::string& dir, const RunArtefacts& a);

}  // namespace ob::runner
