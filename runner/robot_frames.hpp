#pragma once
// The robot's transform tree as Nav2 sees it (REP 105): odom → base_link from the wheel odometry
// as it is received, map → odom from the localiser (sim/localisation.hpp), kept over time so an
// observation can be placed with the transform at its own stamp. The run loop navigates on these
// estimates only; ground truth is read here solely to measure the localisation error.
//
// With `localisation: perfect` (the default) both transforms are ground truth and map ≡ odom:
// odom → base_link is the true pose at every sim step and map → odom is the identity, exactly, so
// a run gives the numbers it gave before estimated frames existed.

#include <optional>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/time.hpp"
#include "pipeline/perception/pose_buffer.hpp"
#include "sim/localisation.hpp"

namespace ob::sim {
class Simulator;
}

namespace ob::runner {

class RobotFrames {
 public:
  //! `history` [s]: how long map → odom is kept for lookups at a stamp (tf2's buffer: 10 s).
  RobotFrames(const sim::LocalisationConfig& config, const sim::Simulator& sim, std::uint64_t seed,
              double history = 10.0);

  bool perfect() const { return !localiser_; }
  sim::LocalisationMode mode() const { return mode_; }

  //! After each sim step at `now`: the odometry messages it delivered (in delivery order), then
  //! the localiser's update and map → odom recorded at `now`.
  void step(msgs::Time now, const std::vector<msgs::Odometry>& odometry);

  //! base_link in odom: the newest odometry (perfect: the ground truth) [m, rad].
  const msgs::Pose2D& odomPose() const { return odom_pose_; }
  //! base_link in map: map → odom → base_link [m, rad].
  msgs::Pose2D mapPose() const { return msgs::compose(map_to_odom_, odom_pose_); }
  //! The pose of odom in map (the map → odom transform); the identity when perfect.
  const msgs::Pose2D& mapToOdom() const { return map_to_odom_; }
  //! map → odom at `stamp`, interpolated between the recorded steps; none when `stamp` lies
  //! outside the kept history (tf2's ExtrapolationException). Always the identity when perfect.
  std::optional<msgs::Pose2D> mapToOdomAt(msgs::Time stamp) const;
  //! Body twist from the newest odometry (perfect: the simulator's true body twist).
  const msgs::Twist& velocity() const { return velocity_; }

  //! base_link in odom as a 3-D pose for the pipeline's pose buffer: `planar` (x, y, yaw) at z 0,
  //! with roll and pitch as an IMU gives them (robot_localization fusing one, not in two_d_mode)
  //! where the ground is not level (slopes or roughness), so a sensor tilted with the body is
  //! placed tilted. On level ground the pose is planar (yaw only), exactly as it always was.
  msgs::Pose withAttitude(const msgs::Pose2D& planar) const;

  //! Localisation error of the estimate against ground truth `truth` (base_link in the world ≡
  //! map frame): translation [m] and |yaw| [rad].
  double translationError(const msgs::Pose2D& truth) const;
  double yawError(const msgs::Pose2D& truth) const;
  //! Where a cell of a costmap in `frame` (odom or map) really is: the world ← frame transform
  //! implied by the estimate and the truth at this instant. None when perfect (the identity).
  std::optional<msgs::Pose2D> worldFromEstimated(const msgs::Pose2D& truth, bool map_frame) const;

  //! Corrections the localiser applied (0 when perfect).
  std::uint64_t corrections() const { return localiser_ ? localiser_->corrections() : 0; }

 private:
  const sim::Simulator& sim_;
  sim::LocalisationMode mode_;
  bool level_ = true;  // no slope, no roughness: roll = pitch = 0
  std::optional<sim::Localisation> localiser_;
  msgs::Pose2D odom_pose_;
  msgs::Pose2D map_to_odom_;
  msgs::Twist velocity_;
  msgs::Time odom_stamp_;
  perception::PoseBuffer map_to_odom_history_;
};

}  // namespace ob::runner
