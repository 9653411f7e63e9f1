#include "runner/robot_frames.hpp"

#include <algorithm>
#include <cmath>

#include "msgs/pose2d.hpp"
#include "sim/simulator.hpp"

namespace ob::runner {

RobotFrames::RobotFrames(const sim::LocalisationConfig& config, const sim::Simulator& sim, std::uint64_t seed,
                         double history)
    : sim_(sim), mode_(config.mode), map_to_odom_history_(history, msgs::frames::kMap, msgs::frames::kOdom) {
  const sim::GroundConfig& g = sim.worldConfig().ground;
  level_ = g.slope_x == 0.0 && g.slope_y == 0.0 && g.roughness.std == 0.0;
  const msgs::Pose2D truth = sim.robot().pose();
  if (config.mode == sim::LocalisationMode::kPerfect) {
    odom_pose_ = truth;
    return;
  }
  const msgs::Odometry odom = sim.robot().odometry(sim.now());
  odom_pose_ = msgs::toPose2D(odom.pose);
  velocity_ = odom.twist;
  odom_stamp_ = sim.now();
  localiser_.emplace(config, sim.scene(), seed, truth, odom_pose_);
  map_to_odom_ = localiser_->mapToOdom();
  map_to_odom_history_.insert(sim.now(), msgs::toPose(map_to_odom_));
}

void RobotFrames::step(msgs::Time now, const std::vector<msgs::Odometry>& odometry) {
  if (perfect()) {
    odom_pose_ = sim_.robot().pose();
    velocity_.linear.x = sim_.robot().linearVelocity();
    velocity_.angular.z = sim_.robot().angularVelocity();
    odom_stamp_ = now;
    return;
  }
  for (const msgs::Odometry& o : odometry) {
    if (o.header.stamp < odom_stamp_) continue;  // an older message than one already applied
    odom_pose_ = msgs::toPose2D(o.pose);
    velocity_ = o.twist;
    odom_stamp_ = o.header.stamp;
  }
  // The localiser measures at `now` and reads odom → base_link at that instant (TF at its stamp).
  const msgs::Odometry at_now = sim_.robot().odometry(now);
  localiser_->update(now, sim_.robot().pose(), msgs::toPose2D(at_now.pose));
  map_to_odom_ = localiser_->mapToOdom();
  map_to_odom_history_.insert(now, msgs::toPose(map_to_odom_));
}

std::optional<msgs::Pose2D> RobotFrames::mapToOdomAt(msgs::Time stamp) const {
  if (perfect()) return msgs::Pose2D{};
  if (!map_to_odom_history_.canLookup(stamp)) return std::nullopt;
  return msgs::toPose2D(map_to_odom_history_.lookup(stamp));
}

msgs::Pose RobotFrames::withAttitude(const msgs::Pose2D& planar) const {
  msgs::Pose out = msgs::toPose(planar);
  if (level_) return out;
  const Eigen::Matrix3d r = sim_.robot().pose3d().linear();  // the body on its wheel contacts
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0)), roll = std::atan2(r(2, 1), r(2, 2));
  out.orientation = msgs::Quaternion::fromRPY(roll, pitch, planar.theta);
  return out;
}

double RobotFrames::translationError(const msgs::Pose2D& truth) const {
  if (perfect()) return 0.0;
  const msgs::Pose2D est = mapPose();
  return std::hypot(est.x - truth.x, est.y - truth.y);
}

double RobotFrames::yawError(const msgs::Pose2D& truth) const {
  if (perfect()) return 0.0;
  return std::abs(msgs::normalizeAngle(mapPose().theta - truth.theta));
}

std::optional<msgs::Pose2D> RobotFrames::worldFromEstimated(const msgs::Pose2D& truth, bool map_frame) const {
  if (perfect()) return std::nullopt;
  return msgs::compose(truth, msgs::inverse(map_frame ? mapPose() : odom_pose_));
}

}  // namespace ob::runner
