#include "sim/robot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ob::sim {
namespace {

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double approach(double current, double target, double max_delta) {
  return current + std::clamp(target - current, -max_delta, max_delta);
}

}  // namespace

msgs::Pose2D integrateArc(const msgs::Pose2D& p, double v, double w, double dt) {
  msgs::Pose2D q = p;
  const double dth = w * dt;
  if (std::abs(dth) < 1e-9) {
    // Second-order term keeps tiny rotations consistent with the arc formula.
    q.x += v * dt * std::cos(p.theta + dth / 2);
    q.y += v * dt * std::sin(p.theta + dth / 2);
  } else {
    const double r = v / w;
    q.x += r * (std::sin(p.theta + dth) - std::sin(p.theta));
    q.y -= r * (std::cos(p.theta + dth) - std::cos(p.theta));
  }
  q.theta = wrapAngle(p.theta + dth);
  return q;
}

Robot::Robot(const RobotConfig& config, const Scene& scene, const CollisionWorld& world, std::uint64_t seed)
    : config_(config), scene_(scene), world_(world), rng_(makeRng(seed, "robot.odometry")) {
  pose_ = {config.start.x, config.start.y, config.start_yaw};
  for (const SceneObject& o : scene.objects()) {
    if (o.info.group != kGroupVegetation || o.info.bottom >= config.height || o.info.footprint.size() < 3)
      continue;
    Vegetation v{o.info.footprint, o.info.footprint.front(), o.info.footprint.front(), o.info.slowdown};
    for (const Vec2& p : v.outline) {
      v.min = {std::min(v.min.x, p.x), std::min(v.min.y, p.y)};
      v.max = {std::max(v.max.x, p.x), std::max(v.max.y, p.y)};
    }
    vegetation_.push_back(std::move(v));
  }
  if (config.odometry_drift) {
    std::normal_distribution<double> sv(1.0, config.odom_linear_scale_std),
        sw(1.0, config.odom_angular_scale_std);
    scale_v_ = config.odom_linear_scale_std > 0 ? sv(rng_) : 1.0;
    scale_w_ = config.odom_angular_scale_std > 0 ? sw(rng_) : 1.0;
  }
}

void Robot::setCommand(const msgs::Twist& cmd) {
  // std::clamp passes NaN through, and one NaN command makes every later pose NaN.
  if (!std::isfinite(cmd.linear.x) || !std::isfinite(cmd.angular.z))
    throw std::invalid_argument("Robot::setCommand: non-finite twist (linear.x " +
                                std::to_string(cmd.linear.x) + ", angular.z " +
                                std::to_string(cmd.angular.z) + ")");
  cmd_v_ = std::clamp(cmd.linear.x, -config_.max_linear_vel, config_.max_linear_vel);
  cmd_w_ = std::clamp(cmd.angular.z, -config_.max_angular_vel, config_.max_angular_vel);
}

void Robot::teleport(const msgs::Pose2D& pose) {
  pose_ = pose;
  v_ = w_ = 0.0;
  cmd_v_ = cmd_w_ = 0.0;
  blocked_ = false;
  touching_.clear();
  odom_pose_ = {};
  odom_v_ = odom_w_ = 0.0;
}

Eigen::Isometry3d Robot::pose3dAt(const msgs::Pose2D& p, const GroundPlane& g) {
  // Forward follows the ground along the heading; up is the plane normal.
  const Eigen::Vector3d up = g.normal();
  const Eigen::Vector3d fwd = Eigen::Vector3d(std::cos(p.theta), std::sin(p.theta),
                                              g.slope_x * std::cos(p.theta) + g.slope_y * std::sin(p.theta))
                                  .normalized();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = fwd;
  t.linear().col(1) = up.cross(fwd);
  t.linear().col(2) = up;
  t.translation() = Eigen::Vector3d(p.x, p.y, g.height(p.x, p.y));
  return t;
}

std::vector<Vec2> Robot::footprint() const {
  const double hx = config_.length / 2, hy = config_.width / 2;
  return {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
}

std::vector<Vec2> Robot::footprintAt(const msgs::Pose2D& pose) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::vector<Vec2> out;
  for (const Vec2& p : footprint()) out.push_back({pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y});
  return out;
}

double Robot::vegetationFactorAt(const msgs::Pose2D& pose) const {
  const std::vector<Vec2> fp = footprintAt(pose);
  Vec2 lo = fp.front(), hi = fp.front();
  for (const Vec2& p : fp) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  double factor = 1.0;
  for (const Vegetation& v : vegetation_) {
    if (v.slowdown >= factor || v.max.x < lo.x || v.min.x > hi.x || v.max.y < lo.y || v.min.y > hi.y)
      continue;
    if (polygonsIntersect(fp, v.outline)) factor = v.slowdown;
  }
  return factor;
}

std::vector<std::uint32_t> Robot::solidContactsAt(const msgs::Pose2D& pose) const {
  Eigen::Isometry3d box = pose3dAt(pose, scene_.ground());
  box.translation() += box.linear().col(2) * (config_.height / 2);
  return world_.boxContacts(box, Eigen::Vector3d(config_.length / 2, config_.width / 2, config_.height / 2),
                            kGroupSolid);
}

void Robot::step(msgs::Time stamp) {
  const double dt = config_.step;
  v_ = approach(v_, cmd_v_, config_.max_linear_accel * dt);
  w_ = approach(w_, cmd_w_, config_.max_angular_accel * dt);

  factor_ = (v_ != 0.0 || w_ != 0.0) ? vegetationFactorAt(pose_) : 1.0;
  const double v = v_ * factor_, w = w_ * factor_;
  blocked_ = false;
  if (v != 0.0 || w != 0.0) {
    const msgs::Pose2D next = integrateArc(pose_, v, w, dt);
    const std::vector<std::uint32_t> hits = solidContactsAt(next);
    if (hits.empty()) {
      pose_ = next;
      touching_.clear();
    } else {
      blocked_ = true;
      for (std::uint32_t id : hits) {
        if (std::binary_search(touching_.begin(), touching_.end(), id)) continue;
        const SceneObject* o = scene_.object(id);
        events_.push_back({stamp, id, o ? o->info.kind : ObjectKind::kRock, pose_});
        ++collision_count_;
      }
      touching_ = hits;
      v_ = w_ = 0.0;  // a collision stops the robot
    }
  }

  // Wheel odometry sees the motion that happened, through its own errors.
  const double av = blocked_ ? 0.0 : v, aw = blocked_ ? 0.0 : w;
  const double drag_slip = config_.odom_drag_slip * (1.0 - factor_);  // 0 outside vegetation
  odom_v_ = av * scale_v_ * (1.0 + drag_slip);
  odom_w_ = aw * scale_w_ * (1.0 + config_.odom_turn_slip + drag_slip);
  if (config_.odometry_drift && (av != 0.0 || aw != 0.0)) {
    std::normal_distribution<double> nv(0.0, std::max(config_.odom_linear_noise, 1e-12)),
        nw(0.0, std::max(config_.odom_angular_noise, 1e-12));
    odom_v_ += nv(rng_);
    odom_w_ += nw(rng_);
  }
  odom_pose_ = integrateArc(odom_pose_, odom_v_, odom_w_, dt);
}

msgs::Odometry Robot::odometry(msgs::Time stamp) const {
  msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = msgs::frames::kOdom;
  o.child_frame_id = msgs::frames::kBaseLink;
  o.pose.position = {odom_pose_.x, odom_pose_.y, 0.0};
  o.pose.orientation = msgs::Quaternion::fromYaw(odom_pose_.theta);
  o.twist.linear.x = odom_v_;
  o.twist.angular.z = odom_w_;
  return o;
}

std::vector<CollisionEvent> Robot::takeCollisionEvents() {
  std::vector<CollisionEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace ob::sim
