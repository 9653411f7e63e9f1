#include "navigation/navigator.hpp"

#include "common/error.hpp"
#include "common/nav2_plugins.hpp"
#include "msgs/pose2d.hpp"

namespace ob::navigation {
namespace {

constexpr int kRoundRobinChildren = 4;  // clearing, spin, wait, backup

msgs::Duration period(double hz) { return msgs::Duration::fromSeconds(1.0 / hz); }

}  // namespace

const char* navStateName(NavState state) {
  switch (state) {
    case NavState::kIdle:
      return "idle";
    case NavState::kNavigating:
      return "navigating";
    case NavState::kSucceeded:
      return "succeeded";
    case NavState::kAborted:
      return "aborted";
  }
  return "unknown";
}

namespace {

// Nav2 Humble's controller_server defaults (controller_server.cpp): ids, and the type of each
// default id when its `plugin:` is not set.
const std::vector<std::string> kDefaultControllerIds = {"FollowPath"};
constexpr const char* kDefaultControllerType = "dwb_core::DWBLocalPlanner";
const std::vector<std::string> kDefaultGoalCheckerIds = {"goal_checker"};
const std::vector<std::string> kDefaultProgressCheckerIds = {"progress_checker"};
constexpr const char* kRppType = "nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController";
constexpr const char* kSimpleGoalCheckerType = "nav2_controller::SimpleGoalChecker";
constexpr const char* kSimpleProgressCheckerType = "nav2_controller::SimpleProgressChecker";

// Keys of controller_server that mean nothing without ROS (topics, QoS, scheduling).
const std::vector<std::string> kControllerNoEffect = {"use_sim_time", "speed_limit_topic", "odom_topic",
                                                      "use_realtime_priority", "introspection_mode"};
// controller_server keys of Humble and later that this project does not model.
const std::vector<std::string> kControllerUnmodelled = {"min_x_velocity_threshold",
                                                        "min_y_velocity_threshold",
                                                        "min_theta_velocity_threshold",
                                                        "failure_tolerance",
                                                        "publish_zero_velocity",
                                                        "costmap_update_timeout",
                                                        "odom_duration",
                                                        "path_handler_plugins",
                                                        "search_window",
                                                        "enable_stamped_cmd_vel",
                                                        "PathHandler"};
const std::vector<std::string> kBehaviorNoEffect = {
    "use_sim_time",         "costmap_topic",         "footprint_topic",        "local_costmap_topic",
    "global_costmap_topic", "local_footprint_topic", "global_footprint_topic", "global_frame",
    "local_frame",          "robot_base_frame",      "transform_tolerance"};
const std::vector<std::string> kBehaviorUnmodelled = {"behavior_plugins",
                                                      "simulate_ahead_time",
                                                      "max_rotational_vel",
                                                      "min_rotational_vel",
                                                      "rotational_acc_lim",
                                                      "enable_stamped_cmd_vel",
                                                      "spin",
                                                      "backup",
                                                      "drive_on_heading",
                                                      "wait",
                                                      "assisted_teleop"};

}  // namespace

NavigatorConfig NavigatorConfig::fromNav2Params(const YamlParams& root) {
  NavigatorConfig c;
  const YamlParams controller = root.child("controller_server").child("ros__parameters");
  c.controller_frequency = controller.getInRange("controller_frequency", c.controller_frequency, 1.0, 1000.0);

  // Humble's progress_checker_plugin (one id); Jazzy's progress_checker_plugins (a list).
  if (controller.has("progress_checker_plugin") && controller.has("progress_checker_plugins")) {
    controller.fail("progress_checker_plugins",
                    "either progress_checker_plugin (Humble) or progress_checker_plugins (Jazzy), not both");
  }
  const std::string progress_key =
      controller.has("progress_checker_plugins") ? "progress_checker_plugins" : "progress_checker_plugin";
  controller.markUsed("progress_checker_plugin");
  controller.markUsed("progress_checker_plugins");
  const auto progress_checkers =
      readNav2Plugins(controller, progress_key, kDefaultProgressCheckerIds, kSimpleProgressCheckerType);
  const Nav2Plugin& progress_plugin = theOnlyPlugin(
      controller, progress_key, progress_checkers,
      "the navigator's FollowPath requests name no progress checker, so Nav2 needs exactly one");
  requirePluginType(progress_plugin, {kSimpleProgressCheckerType});
  const YamlParams& progress = progress_plugin.params;
  progress.markUsed("plugin");
  c.progress_checker.required_movement_radius = progress.getInRange(
      "required_movement_radius", c.progress_checker.required_movement_radius, 0.0, 100.0);
  c.progress_checker.movement_time_allowance =
      progress.getInRange("movement_time_allowance", c.progress_checker.movement_time_allowance, 0.0, 1e6);
  progress.checkNav2Keys();

  const auto goal_checkers =
      readNav2Plugins(controller, "goal_checker_plugins", kDefaultGoalCheckerIds, kSimpleGoalCheckerType);
  const Nav2Plugin& goal_plugin =
      theOnlyPlugin(controller, "goal_checker_plugins", goal_checkers,
                    "the navigator's FollowPath requests name no goal checker, so Nav2 needs exactly one");
  requirePluginType(goal_plugin, {kSimpleGoalCheckerType});
  const YamlParams& goal = goal_plugin.params;
  goal.markUsed("plugin");
  c.goal_checker.xy_goal_tolerance =
      goal.getInRange("xy_goal_tolerance", c.goal_checker.xy_goal_tolerance, 0.0, 100.0);
  c.goal_checker.yaw_goal_tolerance =
      goal.getInRange("yaw_goal_tolerance", c.goal_checker.yaw_goal_tolerance, 0.0, 7.0);
  c.goal_checker.stateful = goal.get("stateful", c.goal_checker.stateful);
  goal.checkNav2Keys({"symmetric_yaw_tolerance", "path_length_tolerance", "xy_goal_tolerance_buffer"});

  const auto controllers =
      readNav2Plugins(controller, "controller_plugins", kDefaultControllerIds, kDefaultControllerType);
  const Nav2Plugin& follow =
      theOnlyPlugin(controller, "controller_plugins", controllers,
                    "the navigator's FollowPath requests name no controller, so Nav2 needs exactly one");
  requirePluginType(follow, {kRppType});
  c.controller = RegulatedPurePursuitConfig::fromParams(follow.params);
  controller.checkNav2Keys(kControllerUnmodelled, kControllerNoEffect);

  const YamlParams behavior = root.child("behavior_server").child("ros__parameters");
  c.behavior_cycle_frequency =
      behavior.getInRange("cycle_frequency", c.behavior_cycle_frequency, 1.0, 1000.0);
  behavior.checkNav2Keys(kBehaviorUnmodelled, kBehaviorNoEffect);
  c.validate();
  return c;
}

void NavigatorConfig::validate() const {
  if (!(replan_frequency > 0.0)) throw UserError("navigator: replan_frequency: expected > 0");
  if (!(controller_frequency > 0.0)) throw UserError("navigator: controller_frequency: expected > 0");
  if (!(behavior_cycle_frequency > 0.0)) throw UserError("navigator: behavior_cycle_frequency: expected > 0");
  if (number_of_retries < 0 || compute_path_retries < 0 || follow_path_retries < 0) {
    throw UserError("navigator: retries: expected >= 0");
  }
}

Navigator::Navigator(NavigatorConfig config, planner::GlobalPlanner& planner, RobotInterface& robot,
                     CostmapInterface& global_costmap, CostmapInterface& local_costmap)
    : config_(config),
      planner_(planner),
      robot_(robot),
      global_(global_costmap),
      local_(local_costmap),
      controller_(config.controller, config.controller_frequency),
      progress_checker_(config.progress_checker),
      goal_checker_(config.goal_checker) {
  config_.validate();
  behaviors_.push_back(std::make_unique<Spin>(config_.spin, config_.behavior_cycle_frequency));
  behaviors_.push_back(std::make_unique<Wait>(config_.wait));
  behaviors_.push_back(std::make_unique<BackUp>(config_.backup, config_.behavior_cycle_frequency));
  tick_period_ = period(config_.controller_frequency);
  behavior_period_ = period(config_.behavior_cycle_frequency);
  replan_period_ = period(config_.replan_frequency);
}

void Navigator::setGoal(const msgs::Pose2D& goal, msgs::Time now) {
  goal_ = goal;
  state_ = NavState::kNavigating;
  phase_ = Phase::kPipeline;
  start_time_ = now;
  next_tick_ = now;
  haltPipeline();
  path_ = {};
  recovery_count_ = 0;
  round_robin_index_ = 0;
  round_robin_failures_ = 0;
  active_behavior_ = nullptr;
  last_failure_ = AbortReason::kNone;
  abort_reason_ = AbortReason::kNone;
  last_plan_status_ = planner::PlanStatus::kSuccess;
  events_.clear();
  stats_ = {};
  log(NavEventType::kGoalAccepted, now);
}

NavState Navigator::step(msgs::Time now) {
  if (state_ != NavState::kNavigating || now < next_tick_) return state_;
  next_tick_ = next_tick_ + tick_period_;
  if (next_tick_ <= now) next_tick_ = now + tick_period_;  // the caller skipped ticks: do not catch up
  tick(now);
  return state_;
}

void Navigator::log(NavEventType type, msgs::Time now, std::string detail) {
  NavEvent e;
  e.stamp = now;
  e.type = type;
  e.detail = std::move(detail);
  e.retry = recovery_count_;
  e.pose = robot_.pose();
  events_.push_back(std::move(e));
}

void Navigator::stopRobot() { robot_.command(msgs::Twist{}); }

void Navigator::tick(msgs::Time now) {
  if (config_.max_navigation_time > 0.0 &&
      now - start_time_ >= msgs::Duration::fromSeconds(config_.max_navigation_time)) {
    abort(AbortReason::kTimeout, now);
    return;
  }
  if (phase_ == Phase::kRecovering) {
    stepRecovery(now);
    return;
  }
  // PipelineSequence, child 0: RateController > RecoveryNode(ComputePathToPose | ClearGlobalCostmap).
  // The RateController ticks its child on entry, while a retry is running, and once per period
  // after the last success.
  if (!rate_running_ || plan_retry_pending_ || now - rate_start_ >= replan_period_) {
    if (!rate_running_) {
      rate_running_ = true;
      rate_start_ = now;
    }
    computePath(now);
    if (state_ != NavState::kNavigating || phase_ != Phase::kPipeline) return;
  }
  // Child 1: RecoveryNode(FollowPath | ClearLocalCostmap), ticked once FollowPath has begun.
  if (follow_restart_pending_) {
    startFollowPath(now);
    return;  // the controller server's first cycle comes with the next tick
  }
  if (follow_active_) followPath(now);
}

void Navigator::computePath(msgs::Time now) {
  plan_retry_pending_ = false;
  const planner::PlanResult r = planner_.plan(global_.costmap(), robot_.pose(), goal_);
  ++stats_.plans;
  last_plan_status_ = r.status;
  if (r.hasPath()) {
    log(NavEventType::kPlanSucceeded, now);
    events_.back().plan_status = r.status;
    events_.back().value = r.length;
    plan_retries_ = 0;  // RecoveryNode halts itself on success
    rate_start_ = now;
    path_ = r.path;
    if (follow_active_) {
      controller_.setPlan(path_);  // preempt: new path, goal checker reset
      goal_checker_.reset();
    } else if (!follow_restart_pending_) {
      follow_restart_pending_ = true;  // FollowPath's first tick
    }
    return;
  }
  ++stats_.plan_failures;
  log(NavEventType::kPlanFailed, now, r.message);
  events_.back().plan_status = r.status;
  if (plan_retries_ < config_.compute_path_retries) {
    ++plan_retries_;
    global_.clearEntirely();
    ++stats_.global_clears;
    log(NavEventType::kClearGlobalCostmap, now, "ComputePathToPose");
    plan_retry_pending_ = true;  // replan on the next tick, on the refilled costmap
    return;
  }
  pipelineFailed(AbortReason::kPlannerFailed, now);
}

void Navigator::startFollowPath(msgs::Time now) {
  follow_restart_pending_ = false;
  follow_active_ = true;
  controller_.setPlan(path_);
  goal_checker_.reset();
  progress_checker_.reset();
  log(NavEventType::kFollowPathStarted, now);
}

void Navigator::followPath(msgs::Time now) {
  // The controller server works in the local costmap's frame (odom): the robot's pose there for
  // the progress and goal checkers and the collision checks; the controller takes the plan (map)
  // through map → odom, and the goal checker gets the plan's end transformed into odom.
  const msgs::Pose2D pose = robot_.localPose();
  const msgs::Pose2D local_in_global = robot_.localInGlobal();
  if (!progress_checker_.check(pose, now)) {
    controllerFailed(AbortReason::kNoProgress, "Failed to make progress", now);
    return;
  }
  const ControlResult r = controller_.computeVelocityCommands(
      pose, robot_.velocity(), local_, goal_checker_.config().xy_goal_tolerance, local_in_global);
  if (r.status == ControlResult::Status::kCollisionAhead) {
    controllerFailed(AbortReason::kCollisionAhead, r.message, now);
    return;
  }
  if (r.status == ControlResult::Status::kFailed) {
    controllerFailed(AbortReason::kControllerFailed, r.message, now);
    return;
  }
  robot_.command(r.cmd);
  if (!path_.empty() &&
      goal_checker_.isGoalReached(pose, msgs::compose(msgs::inverse(local_in_global), path_.poses.back()))) {
    stopRobot();
    state_ = NavState::kSucceeded;
    log(NavEventType::kGoalReached, now);
  }
}

void Navigator::controllerFailed(AbortReason reason, const std::string& message, msgs::Time now) {
  stopRobot();
  follow_active_ = false;
  ++stats_.controller_failures;
  log(NavEventType::kControllerFailed, now, message);
  events_.back().reason = reason;
  if (follow_retries_ < config_.follow_path_retries) {
    ++follow_retries_;
    local_.clearEntirely();
    ++stats_.local_clears;
    log(NavEventType::kClearLocalCostmap, now, "FollowPath");
    follow_restart_pending_ = true;
    return;
  }
  pipelineFailed(reason, now);
}

void Navigator::haltPipeline() {
  rate_running_ = false;
  plan_retries_ = 0;
  plan_retry_pending_ = false;
  follow_active_ = false;
  follow_restart_pending_ = false;
  follow_retries_ = 0;
}

void Navigator::pipelineFailed(AbortReason reason, msgs::Time now) {
  // PipelineSequence halts its children: the controller stops, both RecoveryNodes reset, the
  // RateController starts over (plans at once when the pipeline runs again).
  stopRobot();
  haltPipeline();
  last_failure_ = reason;
  if (recovery_count_ < config_.number_of_retries) {
    round_robin_failures_ = 0;
    startRecovery(now);
  } else {
    abort(reason, now);
  }
}

void Navigator::startRecovery(msgs::Time now) {
  static const char* const kNames[kRoundRobinChildren] = {"clear_costmaps", "spin", "wait", "backup"};
  log(NavEventType::kRecoveryStarted, now, kNames[round_robin_index_]);
  if (round_robin_index_ == 0) {
    // Sequence[ClearLocalCostmap-Subtree, ClearGlobalCostmap-Subtree]: done within the tick.
    ++stats_.clearing_recoveries;
    local_.clearEntirely();
    ++stats_.local_clears;
    log(NavEventType::kClearLocalCostmap, now, "RecoveryActions");
    global_.clearEntirely();
    ++stats_.global_clears;
    log(NavEventType::kClearGlobalCostmap, now, "RecoveryActions");
    recoveryDone(true, "", now);
    return;
  }
  active_behavior_ = behaviors_[round_robin_index_ - 1].get();
  if (round_robin_index_ == 1) ++stats_.spins;
  if (round_robin_index_ == 2) ++stats_.waits;
  if (round_robin_index_ == 3) ++stats_.backups;
  active_behavior_->start(robot_, now);
  phase_ = Phase::kRecovering;
  next_behavior_cycle_ = now;
  stepRecovery(now);
}

void Navigator::stepRecovery(msgs::Time now) {
  if (active_behavior_ == nullptr || now < next_behavior_cycle_) return;
  next_behavior_cycle_ = next_behavior_cycle_ + behavior_period_;
  const BehaviorStatus status = active_behavior_->update(robot_, local_, now);
  if (status == BehaviorStatus::kRunning) return;
  recoveryDone(status == BehaviorStatus::kSucceeded, active_behavior_->message(), now);
}

void Navigator::recoveryDone(bool succeeded, const std::string& message, msgs::Time now) {
  const std::string name = round_robin_index_ == 0 ? "clear_costmaps" : active_behavior_->name();
  active_behavior_ = nullptr;
  phase_ = Phase::kPipeline;
  round_robin_index_ = (round_robin_index_ + 1) % kRoundRobinChildren;
  if (succeeded) {
    ++recovery_count_;  // RecoveryNode: retry_count_++, then the pipeline again
    ++stats_.recoveries;
    round_robin_failures_ = 0;
    log(NavEventType::kRecoverySucceeded, now, name);
    return;
  }
  ++stats_.recovery_failures;
  log(NavEventType::kRecoveryFailed, now, name + ": " + message);
  // RoundRobin: a failed child passes the turn to the next one within the same tick; when all
  // have failed in a row the RoundRobin fails, and with it NavigateToPose.
  if (++round_robin_failures_ >= kRoundRobinChildren) {
    abort(AbortReason::kRecoveriesFailed, now);
    return;
  }
  startRecovery(now);
}

void Navigator::abort(AbortReason reason, msgs::Time now) {
  stopRobot();
  active_behavior_ = nullptr;
  state_ = NavState::kAborted;
  abort_reason_ = reason;
  log(NavEventType::kAborted, now,
      reason == AbortReason::kRecoveriesFailed ? abortReasonName(last_failure_) : "");
  events_.back().reason = reason;
  events_.back().plan_status = last_plan_status_;
}

}  // namespace ob::navigation
