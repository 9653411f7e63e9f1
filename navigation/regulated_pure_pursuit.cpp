#include "navigation/regulated_pure_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "common/error.hpp"
#include "msgs/pose2d.hpp"
#include "planner/footprint_cost.hpp"

namespace ob::navigation {
namespace {

double distance(const msgs::Pose2D& a, const msgs::Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

//! `p` (global frame) in the frame of `robot`.
msgs::Pose2D toRobotFrame(const msgs::Pose2D& p, const msgs::Pose2D& robot) {
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  const double dx = p.x - robot.x, dy = p.y - robot.y;
  return {c * dx + s * dy, -s * dx + c * dy, planner::normalizeAngle(p.theta - robot.theta)};
}

//! Intersection of the segment p1-p2 with the circle of radius r about the origin, p1 inside and
//! p2 outside (RegulatedPurePursuitController::circleSegmentIntersection).
msgs::Pose2D circleSegmentIntersection(const msgs::Pose2D& p1, const msgs::Pose2D& p2, double r) {
  const double dx = p2.x - p1.x, dy = p2.y - p1.y;
  const double dr2 = dx * dx + dy * dy;
  const double d = p1.x * p2.y - p2.x * p1.y;
  const double dd = (p2.x * p2.x + p2.y * p2.y) - (p1.x * p1.x + p1.y * p1.y);
  const double sqrt_term = std::sqrt(std::max(0.0, r * r * dr2 - d * d));
  msgs::Pose2D p;
  p.x = (d * dy + std::copysign(1.0, dd) * dx * sqrt_term) / dr2;
  p.y = (-d * dx + std::copysign(1.0, dd) * dy * sqrt_term) / dr2;
  p.theta = p2.theta;
  return p;
}

//! calculateCurvature: curvature [1/m] of the arc from the robot through `carrot` (robot frame),
//! k = 2y / L^2; 0 when the carrot is on the robot.
double calculateCurvature(const msgs::Pose2D& carrot) {
  const double carrot_dist2 = carrot.x * carrot.x + carrot.y * carrot.y;
  return carrot_dist2 > 0.001 ? 2.0 * carrot.y / carrot_dist2 : 0.0;
}

// The regulation heuristics of Nav2's RPP (nav2_regulated_pure_pursuit_controller/
// regulation_functions.hpp, namespace heuristics), each the linear velocity [m/s] after one term.

//! heuristics::curvatureConstraint: slower on arcs tighter than min_radius [m].
double curvatureConstraint(double raw_linear_vel, double curvature, double min_radius) {
  double vel = raw_linear_vel;
  const double radius = std::abs(1.0 / curvature);
  if (radius < min_radius) vel *= 1.0 - (std::abs(radius - min_radius) / min_radius);
  return vel;
}

//! heuristics::costConstraint: slower near obstacles, the distance to the nearest one recovered
//! from the inflation cost at the robot (the local costmap's inflation decay).
double costConstraint(double raw_linear_vel, double pose_cost, const CostmapInterface& local,
                      const RegulatedPurePursuitConfig& config) {
  double vel = raw_linear_vel;
  if (pose_cost != costmap::NO_INFORMATION && pose_cost != costmap::FREE_SPACE) {
    const double min_distance_to_obstacle =
        (-1.0 / config.inflation_cost_scaling_factor) *
            std::log(pose_cost / (costmap::INSCRIBED_INFLATED_OBSTACLE - 1)) +
        local.inscribedRadius();
    if (min_distance_to_obstacle < config.cost_scaling_dist) {
      vel *= config.cost_scaling_gain * min_distance_to_obstacle / config.cost_scaling_dist;
    }
  }
  return vel;
}

//! heuristics::approachVelocityConstraint: within approach_velocity_scaling_dist [m] of the goal
//! (integrated along `path`, robot frame), scaled by the straight distance to the path's end, but
//! not below min_approach_velocity [m/s].
double approachVelocityConstraint(double constrained_linear_vel, const std::vector<msgs::Pose2D>& path,
                                  double min_approach_velocity, double approach_velocity_scaling_dist) {
  double vel = constrained_linear_vel;
  if (planner::pathLength(path) < approach_velocity_scaling_dist) {
    const double scaling = std::hypot(path.back().x, path.back().y) / approach_velocity_scaling_dist;
    double approach_vel = vel;
    if (approach_vel * scaling < min_approach_velocity) {
      approach_vel = min_approach_velocity;
    } else {
      approach_vel *= scaling;
    }
    vel = std::min(vel, approach_vel);
  }
  return vel;
}

ControlResult failure(ControlResult::Status status, std::string message) {
  ControlResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

RegulatedPurePursuitConfig RegulatedPurePursuitConfig::fromParams(const YamlParams& p) {
  RegulatedPurePursuitConfig c;
  p.markUsed("plugin");
  c.desired_linear_vel = p.getInRange("desired_linear_vel", c.desired_linear_vel, 0.0, 100.0);
  c.lookahead_dist = p.getInRange("lookahead_dist", c.lookahead_dist, 0.0, 100.0);
  c.min_lookahead_dist = p.getInRange("min_lookahead_dist", c.min_lookahead_dist, 0.0, 100.0);
  c.max_lookahead_dist = p.getInRange("max_lookahead_dist", c.max_lookahead_dist, 0.0, 100.0);
  c.lookahead_time = p.getInRange("lookahead_time", c.lookahead_time, 0.0, 100.0);
  c.use_velocity_scaled_lookahead_dist =
      p.get("use_velocity_scaled_lookahead_dist", c.use_velocity_scaled_lookahead_dist);
  c.rotate_to_heading_angular_vel =
      p.getInRange("rotate_to_heading_angular_vel", c.rotate_to_heading_angular_vel, 0.0, 100.0);
  c.min_approach_linear_velocity =
      p.getInRange("min_approach_linear_velocity", c.min_approach_linear_velocity, 0.0, 100.0);
  c.approach_velocity_scaling_dist =
      p.getInRange("approach_velocity_scaling_dist", c.approach_velocity_scaling_dist, 0.0, 1000.0);
  c.max_allowed_time_to_collision_up_to_carrot = p.getInRange(
      "max_allowed_time_to_collision_up_to_carrot", c.max_allowed_time_to_collision_up_to_carrot, 0.0, 100.0);
  c.use_collision_detection = p.get("use_collision_detection", c.use_collision_detection);
  c.use_regulated_linear_velocity_scaling =
      p.get("use_regulated_linear_velocity_scaling", c.use_regulated_linear_velocity_scaling);
  c.use_cost_regulated_linear_velocity_scaling =
      p.get("use_cost_regulated_linear_velocity_scaling", c.use_cost_regulated_linear_velocity_scaling);
  c.cost_scaling_dist = p.getInRange("cost_scaling_dist", c.cost_scaling_dist, 0.0, 100.0);
  c.cost_scaling_gain = p.getInRange("cost_scaling_gain", c.cost_scaling_gain, 0.0, 100.0);
  c.inflation_cost_scaling_factor =
      p.getInRange("inflation_cost_scaling_factor", c.inflation_cost_scaling_factor, 0.0, 1000.0);
  c.regulated_linear_scaling_min_radius =
      p.getInRange("regulated_linear_scaling_min_radius", c.regulated_linear_scaling_min_radius, 0.0, 100.0);
  c.regulated_linear_scaling_min_speed =
      p.getInRange("regulated_linear_scaling_min_speed", c.regulated_linear_scaling_min_speed, 0.0, 100.0);
  c.use_rotate_to_heading = p.get("use_rotate_to_heading", c.use_rotate_to_heading);
  c.rotate_to_heading_min_angle =
      p.getInRange("rotate_to_heading_min_angle", c.rotate_to_heading_min_angle, 0.0, 4.0);
  c.max_angular_accel = p.getInRange("max_angular_accel", c.max_angular_accel, 1e-6, 1000.0);
  c.max_robot_pose_search_dist = p.get("max_robot_pose_search_dist", c.max_robot_pose_search_dist);
  c.use_interpolation = p.get("use_interpolation", c.use_interpolation);
  if (p.get("allow_reversing", false)) p.fail("allow_reversing", "false (reversing is not implemented)");
  // Nav2's rule: misspellings of the keys above are errors; RPP's keys of later distributions warn.
  p.checkNav2Keys(
      {"allow_obstacle_checking_beyond_goal", "cancel_deceleration", "curvature_lookahead_dist",
       "interpolate_curvature_after_goal", "max_angular_decel", "max_angular_vel", "max_linear_accel",
       "max_linear_decel", "max_linear_vel", "min_angular_vel", "min_distance_to_obstacle", "min_linear_vel",
       "use_cancel_deceleration", "use_dynamic_window", "use_fixed_curvature_lookahead", "stateful"},
      {"transform_tolerance"});  // no tf here
  c.validate();
  return c;
}

void RegulatedPurePursuitConfig::validate() const {
  if (min_lookahead_dist > max_lookahead_dist) {
    throw UserError("controller: min_lookahead_dist: expected <= max_lookahead_dist");
  }
  if (!(desired_linear_vel > 0.0)) throw UserError("controller: desired_linear_vel: expected > 0");
}

RegulatedPurePursuit::RegulatedPurePursuit(RegulatedPurePursuitConfig config, double controller_frequency)
    : config_(config), control_duration_(1.0 / controller_frequency) {
  config_.validate();
  if (config_.inflation_cost_scaling_factor <= 0.0)
    config_.use_cost_regulated_linear_velocity_scaling = false;
}

void RegulatedPurePursuit::setPlan(const planner::Path& path) { global_plan_ = path; }

ControlResult RegulatedPurePursuit::computeVelocityCommands(const msgs::Pose2D& pose,
                                                            const msgs::Twist& speed,
                                                            const CostmapInterface& local_costmap,
                                                            double goal_xy_tolerance,
                                                            const msgs::Pose2D& costmap_in_plan_frame) {
  if (global_plan_.poses.empty())
    return failure(ControlResult::Status::kFailed, "Received plan with zero length");
  const std::vector<msgs::Pose2D> plan =
      transformGlobalPlan(msgs::compose(costmap_in_plan_frame, pose), local_costmap.costmap());
  if (plan.empty()) return failure(ControlResult::Status::kFailed, "Resulting plan has 0 poses in it.");

  const double lookahead_dist = getLookAheadDistance(speed);
  const msgs::Pose2D carrot = getLookAheadPoint(lookahead_dist, plan);
  const double curvature = calculateCurvature(carrot);
  double linear_vel = config_.desired_linear_vel;
  double angular_vel = 0.0;

  double angle_to_heading = 0.0;
  if (shouldRotateToGoalHeading(carrot, goal_xy_tolerance)) {
    rotateToHeading(linear_vel, angular_vel, plan.back().theta, speed);  // at the goal: turn to its heading
  } else if (shouldRotateToPath(carrot, angle_to_heading)) {
    rotateToHeading(linear_vel, angular_vel, angle_to_heading, speed);
  } else {
    const std::optional<double> pose_cost = costAtPose(pose.x, pose.y, local_costmap.costmap());
    if (!pose_cost) {
      return failure(ControlResult::Status::kFailed,
                     "Dimensions of the costmap are too small to encapsulate the robot footprint");
    }
    applyConstraints(curvature, *pose_cost, plan, local_costmap, linear_vel);
    angular_vel = linear_vel * curvature;
  }

  const double carrot_dist = std::hypot(carrot.x, carrot.y);
  if (config_.use_collision_detection &&
      isCollisionImminent(pose, linear_vel, angular_vel, carrot_dist, local_costmap)) {
    ControlResult r = failure(ControlResult::Status::kCollisionAhead,
                              "RegulatedPurePursuitController detected collision ahead!");
    r.carrot = carrot;
    return r;
  }
  ControlResult r;
  r.cmd.linear.x = linear_vel;
  r.cmd.angular.z = angular_vel;
  r.carrot = carrot;
  return r;
}

std::vector<msgs::Pose2D> RegulatedPurePursuit::transformGlobalPlan(const msgs::Pose2D& pose,
                                                                    const costmap::Costmap2D& costmap) {
  const double max_extent = std::max(costmap.getSizeInMetersX(), costmap.getSizeInMetersY()) / 2.0;
  const double search_dist =
      config_.max_robot_pose_search_dist < 0.0 ? max_extent : config_.max_robot_pose_search_dist;
  auto& poses = global_plan_.poses;
  std::size_t upper = poses.size();
  {
    double d = 0.0;
    for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
      d += distance(poses[i], poses[i + 1]);
      if (d > search_dist) {
        upper = i + 1;
        break;
      }
    }
  }
  std::size_t closest = 0;
  double closest_d = distance(poses[0], pose);
  for (std::size_t i = 1; i < upper; ++i) {
    const double d = distance(poses[i], pose);
    if (d < closest_d) {
      closest_d = d;
      closest = i;
    }
  }
  std::vector<msgs::Pose2D> plan;
  for (std::size_t i = closest; i < poses.size() && distance(poses[i], pose) <= max_extent; ++i) {
    plan.push_back(toRobotFrame(poses[i], pose));
  }
  poses.erase(poses.begin(), poses.begin() + static_cast<std::ptrdiff_t>(closest));
  return plan;
}

double RegulatedPurePursuit::getLookAheadDistance(const msgs::Twist& speed) const {
  double lookahead_dist = config_.lookahead_dist;
  if (config_.use_velocity_scaled_lookahead_dist) {
    lookahead_dist = std::clamp(std::abs(speed.linear.x) * config_.lookahead_time, config_.min_lookahead_dist,
                                config_.max_lookahead_dist);
  }
  return lookahead_dist;
}

msgs::Pose2D RegulatedPurePursuit::getLookAheadPoint(double lookahead_dist,
                                                     const std::vector<msgs::Pose2D>& plan) const {
  auto it = std::find_if(plan.begin(), plan.end(),
                         [&](const msgs::Pose2D& p) { return std::hypot(p.x, p.y) >= lookahead_dist; });
  if (it == plan.end()) return plan.back();
  if (config_.use_interpolation && it != plan.begin()) {
    return circleSegmentIntersection(*(it - 1), *it, lookahead_dist);
  }
  return *it;
}

bool RegulatedPurePursuit::shouldRotateToGoalHeading(const msgs::Pose2D& carrot,
                                                     double goal_xy_tolerance) const {
  return config_.use_rotate_to_heading && std::hypot(carrot.x, carrot.y) < goal_xy_tolerance;
}

bool RegulatedPurePursuit::shouldRotateToPath(const msgs::Pose2D& carrot, double& angle_to_path) const {
  angle_to_path = std::atan2(carrot.y, carrot.x);
  return config_.use_rotate_to_heading && std::abs(angle_to_path) > config_.rotate_to_heading_min_angle;
}

void RegulatedPurePursuit::rotateToHeading(double& linear_vel, double& angular_vel, double angle_to_path,
                                           const msgs::Twist& curr_speed) const {
  linear_vel = 0.0;
  const double sign = angle_to_path > 0.0 ? 1.0 : -1.0;
  angular_vel = sign * config_.rotate_to_heading_angular_vel;
  const double lo = curr_speed.angular.z - config_.max_angular_accel * control_duration_;
  const double hi = curr_speed.angular.z + config_.max_angular_accel * control_duration_;
  angular_vel = std::clamp(angular_vel, lo, hi);
  // Slow down so as not to overshoot the heading.
  const double max_vel_to_stop = std::sqrt(2.0 * config_.max_angular_accel * std::abs(angle_to_path));
  if (std::abs(angular_vel) > max_vel_to_stop) angular_vel = sign * max_vel_to_stop;
}

void RegulatedPurePursuit::applyConstraints(double curvature, double pose_cost,
                                            const std::vector<msgs::Pose2D>& path,
                                            const CostmapInterface& local, double& linear_vel) const {
  double curvature_vel = linear_vel, cost_vel = linear_vel;
  if (config_.use_regulated_linear_velocity_scaling) {
    curvature_vel = curvatureConstraint(linear_vel, curvature, config_.regulated_linear_scaling_min_radius);
  }
  if (config_.use_cost_regulated_linear_velocity_scaling) {
    cost_vel = costConstraint(linear_vel, pose_cost, local, config_);
  }
  // The lower of the two, but not below the minimum speed; then the approach to the goal.
  linear_vel = std::min(cost_vel, curvature_vel);
  linear_vel = std::max(linear_vel, config_.regulated_linear_scaling_min_speed);
  linear_vel = approachVelocityConstraint(linear_vel, path, config_.min_approach_linear_velocity,
                                          config_.approach_velocity_scaling_dist);
  linear_vel = std::clamp(std::abs(linear_vel), 0.0, config_.desired_linear_vel);
}

std::optional<double> RegulatedPurePursuit::costAtPose(double x, double y,
                                                       const costmap::Costmap2D& costmap) const {
  unsigned int mx = 0, my = 0;
  if (!costmap.worldToMap(x, y, mx, my)) return std::nullopt;
  return costmap.getCost(mx, my);
}

bool RegulatedPurePursuit::isCollisionImminent(const msgs::Pose2D& pose, double linear_vel,
                                               double angular_vel, double carrot_dist,
                                               const CostmapInterface& local) const {
  if (inCollision(pose.x, pose.y, pose.theta, local)) return true;
  const double res = local.costmap().getResolution();
  double projection_time = 0.0;
  if (std::abs(linear_vel) < 0.01 && std::abs(angular_vel) > 0.01) {
    // Rotating in place: the time for the footprint's farthest point to move one cell.
    projection_time = 2.0 * std::sin((res / 2.0) / local.circumscribedRadius()) / std::abs(angular_vel);
  } else if (std::abs(linear_vel) > 0.0) {
    projection_time = res / std::abs(linear_vel);
  } else {
    return false;  // standing still
  }
  msgs::Pose2D sim = pose;
  int i = 1;
  while (i * projection_time < config_.max_allowed_time_to_collision_up_to_carrot) {
    ++i;
    sim.x += projection_time * linear_vel * std::cos(sim.theta);
    sim.y += projection_time * linear_vel * std::sin(sim.theta);
    sim.theta += projection_time * angular_vel;
    if (std::hypot(sim.x - pose.x, sim.y - pose.y) > carrot_dist) break;
    if (inCollision(sim.x, sim.y, sim.theta, local)) return true;
  }
  return false;
}

bool RegulatedPurePursuit::inCollision(double x, double y, double theta,
                                       const CostmapInterface& local) const {
  const costmap::Costmap2D& costmap = local.costmap();
  unsigned int mx = 0, my = 0;
  if (!costmap.worldToMap(x, y, mx, my)) return false;  // beyond the local costmap: unknown, proceed
  const double cost = planner::footprintCostAtPose(costmap, x, y, theta, local.footprint());
  if (cost == costmap::NO_INFORMATION && local.isTrackingUnknown()) return false;
  return cost >= costmap::LETHAL_OBSTACLE;
}

}  // namespace ob::navigation
