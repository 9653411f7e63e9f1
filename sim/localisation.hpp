#pragma once
// The localiser the robot runs, as its output: the `map → odom` transform that AMCL (on a 2-D
// map) or an RTK-GNSS fusion (robot_localization's navsat_transform) would publish
// (shared/reference/realism.md). It is a model of that output, not a particle filter: at its rate
// it measures base_link in the map with Gaussian error, and sets map → odom so that the estimate
// holds at that instant; between corrections map → odom is held and the wheel odometry's drift
// shows. The `localisation:` section of a scenario selects it (docs/sim.md):
//
//   localisation:
//     mode: corrected        # perfect (default) | odometry | corrected
//     rate: 10               # [Hz] corrections per second
//     sigma_xy: 0.015        # [m] std dev of a correction's position error, per axis
//     sigma_yaw: 0.01        # [rad]
//     update_min_d: 0.0      # [m] nav2_amcl: no correction until moved this far (default 0.25)
//     update_min_a: 0.0      # [rad] ... or turned this much (default 0.2)
//     outages:
//       under_canopy: true   # no fix while base_link is under a tree canopy (blocked sky)
//       canopy_margin: 0.3   # [m] ... or within this distance of its outline
//       regions: [{min: [10, 2], max: [14, 6]}]   # [m] world frame: no fix inside
//
// Ground truth is an input here (the localiser's error is measured against it); the runner uses
// only the estimate to navigate.

#include <cstdint>
#include <string>
#include <vector>

#include "common/random.hpp"
#include "common/yaml_params.hpp"
#include "msgs/geometry.hpp"
#include "msgs/pose2d.hpp"
#include "msgs/time.hpp"
#include "sim/polygon.hpp"

namespace ob::sim {

class Scene;

enum class LocalisationMode {
  kPerfect,   //!< map ≡ odom ≡ ground truth (the robot knows where it is; the default)
  kOdometry,  //!< no localiser: map → odom fixed at the (exact) start pose, the odometry drifts
  kCorrected  //!< a localiser corrects map → odom at `rate`, with noise and outages
};
const char* toString(LocalisationMode m);

//! A rectangle of the world (map) frame [m].
struct OutageRegion {
  Vec2 min, max;
};

struct LocalisationConfig {
  LocalisationMode mode = LocalisationMode::kPerfect;
  double rate = 10.0;  //!< [Hz] > 0: corrections per second (RTK receivers 10 Hz; AMCL per scan)
  //! [m] std dev of each correction's error in x and in y (independent draws per correction).
  //! Default: AMCL converged on a good map, a few cm; RTK with a fix is 0.01–0.02.
  double sigma_xy = 0.05;
  double sigma_yaw = 0.02;     //!< [rad] std dev of each correction's heading error
  double update_min_d = 0.25;  //!< [m] nav2_amcl's update_min_d: no correction until moved this far
  double update_min_a = 0.2;   //!< [rad] nav2_amcl's update_min_a: ... or turned this much
  //! No correction while base_link is under a canopy (inside a canopy's outline grown by
  //! canopy_margin): RTK loses its fix under trees. The odometry carries on alone meanwhile.
  bool outage_under_canopy = false;
  double canopy_margin = 0.0;  //!< [m] >= 0
  std::vector<OutageRegion> outage_regions;
  std::string file;  //!< where it was read (for messages)
  int line = 0;

  //! Reads the `localisation:` mapping (absent: perfect). UserError `FILE:LINE: KEY: expected ...`.
  static LocalisationConfig fromParams(const YamlParams& section);
};

//! The localiser's output over a run. Feed it every sim step; it decides when to correct.
class Localisation {
 public:
  //! `start_truth`: base_link in the world at t = 0; `start_odom`: base_link in odom then. The
  //! initial map → odom is exact (Nav2's initial pose, or an RTK fix at the start).
  Localisation(const LocalisationConfig& config, const Scene& scene, std::uint64_t seed,
               const msgs::Pose2D& start_truth, const msgs::Pose2D& start_odom);

  //! One step at `now`: base_link's ground-truth pose in the world and its odometry pose in odom
  //! (what the odometry reported last). A correction that is due and allowed is applied.
  void update(msgs::Time now, const msgs::Pose2D& truth, const msgs::Pose2D& odom);

  //! The pose of odom in map (the map → odom transform) [m, rad].
  const msgs::Pose2D& mapToOdom() const { return map_to_odom_; }
  //! True when the last update fell in an outage (no correction possible).
  bool inOutage() const { return in_outage_; }
  std::uint64_t corrections() const { return corrections_; }
  const LocalisationConfig& config() const { return config_; }

 private:
  bool outageAt(const msgs::Pose2D& truth) const;

  LocalisationConfig config_;
  std::vector<std::vector<Vec2>> canopies_;  // outlines grown by canopy_margin
  Rng rng_;
  msgs::Pose2D map_to_odom_;
  msgs::Pose2D last_odom_;  // odometry pose at the last correction
  msgs::Time next_;         // the next correction slot
  msgs::Duration period_;
  bool in_outage_ = false;
  std::uint64_t corrections_ = 0;
};

}  // namespace ob::sim
