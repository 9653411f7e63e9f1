#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "navigation/behaviors.hpp"
#include "navigation/nav_checkers.hpp"
#include "navigation/nav_events.hpp"
#include "navigation/nav_interfaces.hpp"
#include "navigation/regulated_pure_pursuit.hpp"
#include "planner/global_planner.hpp"

namespace ob::navigation {

//! Rates, retries and the plugins' parameters of the default navigate_to_pose behaviour tree
//! (navigate_to_pose_w_replanning_and_recovery.xml) and of the servers it calls.
struct NavigatorConfig {
  double replan_frequency = 1.0;           // [Hz] RateController hz
  double controller_frequency = 20.0;      // [Hz] controller_server
  double behavior_cycle_frequency = 10.0;  // [Hz] behavior_server cycle_frequency
  int number_of_retries = 6;               // NavigateRecovery
  int compute_path_retries = 1;            // RecoveryNode around ComputePathToPose (clear global costmap)
  int follow_path_retries = 1;             // RecoveryNode around FollowPath (clear local costmap)
  double max_navigation_time = 0.0;        // [s] abort after this long; <= 0: never (Nav2 has no such limit)
  ProgressCheckerConfig progress_checker;
  GoalCheckerConfig goal_checker;
  RegulatedPurePursuitConfig controller;
  SpinConfig spin;
  WaitConfig wait;
  BackUpConfig backup;

  //! Reads what a Nav2 params file says about these: controller_server.ros__parameters
  //! (controller_frequency, progress_checker, general_goal_checker, FollowPath = RPP) and
  //! behavior_server.ros__parameters.cycle_frequency; absent sections keep the defaults. Only the
  //! keys named here are read; other Nav2 keys in those sections are left alone.
  static NavigatorConfig fromNav2Params(const YamlParams& root);
  void validate() const;
};

enum class NavState { kIdle, kNavigating, kSucceeded, kAborted };
const char* navStateName(NavState state);

//! Counts a report can use; every one of them is also in the event log.
struct NavigatorStats {
  int plans = 0;  // ComputePathToPose calls
  int plan_failures = 0;
  int global_clears = 0;  // clear_entirely_global_costmap calls (context + recovery)
  int local_clears = 0;
  int controller_failures = 0;  // FollowPath failures
  int recoveries = 0;           // recovery behaviours that succeeded (the outer RecoveryNode's count)
  int recovery_failures = 0;
  int clearing_recoveries = 0;  // by behaviour, started
  int spins = 0;
  int waits = 0;
  int backups = 0;
};

//! Nav2's default NavigateToPose behaviour tree as a deterministic state machine stepped by the
//! sim clock:
//!
//!   RecoveryNode(6)
//!     PipelineSequence
//!       RateController(1 Hz) > RecoveryNode(1)[ComputePathToPose | ClearGlobalCostmap]
//!       RecoveryNode(1)[FollowPath | ClearLocalCostmap]
//!     RoundRobin[clear both costmaps, Spin 1.57, Wait 5 s, BackUp 0.30 m @ 0.05 m/s]
//!
//! FollowPath is the controller server: progress checker, RPP, goal checker at
//! controller_frequency. A new path while following is a preempt (goal checker reset, progress
//! checker kept); restarting FollowPath after a failure resets the progress checker. Planning
//! takes no sim time; after a clear, the next planning or control step waits one tick, so the
//! runner's costmap update refills the cleared costmap first (Nav2's planner waits for a current
//! costmap). The navigator never touches the simulator: the runner updates both costmaps, then
//! calls step(now) at any rate of at least controller_frequency.
class Navigator {
 public:
  Navigator(NavigatorConfig config, planner::GlobalPlanner& planner, RobotInterface& robot,
            CostmapInterface& global_costmap, CostmapInterface& local_costmap);

  //! Starts NavigateToPose towards `goal` (global frame); resets counters, log and state.
  void setGoal(const msgs::Pose2D& goal, msgs::Time now);
  //! Advances to `now`: runs the tree's tick when one is due. Returns the state after it.
  NavState step(msgs::Time now);

  NavState state() const { return state_; }
  AbortReason abortReason() const { return abort_reason_; }
  //! The planner failure behind an abort with kPlannerFailed (else the last plan's status).
  planner::PlanStatus lastPlanStatus() const { return last_plan_status_; }
  const std::vector<NavEvent>& events() const { return events_; }
  const NavigatorStats& stats() const { return stats_; }
  //! The path the controller follows now (global frame).
  const planner::Path& currentPath() const { return path_; }
  const NavigatorConfig& config() const { return config_; }

 private:
  enum class Phase { kPipeline, kRecovering };

  void tick(msgs::Time now);
  void computePath(msgs::Time now);
  void startFollowPath(msgs::Time now);
  void followPath(msgs::Time now);
  void controllerFailed(AbortReason reason, const std::string& message, msgs::Time now);
  //! The PipelineSequence's halt: both branches back to their initial state.
  void haltPipeline();
  void pipelineFailed(AbortReason reason, msgs::Time now);
  void startRecovery(msgs::Time now);
  void stepRecovery(msgs::Time now);
  void recoveryDone(bool succeeded, const std::string& message, msgs::Time now);
  void abort(AbortReason reason, msgs::Time now);
  void log(NavEventType type, msgs::Time now, std::string detail = {});
  void stopRobot();

  NavigatorConfig config_;
  planner::GlobalPlanner& planner_;
  RobotInterface& robot_;
  CostmapInterface& global_;
  CostmapInterface& local_;
  RegulatedPurePursuit controller_;
  SimpleProgressChecker progress_checker_;
  SimpleGoalChecker goal_checker_;
  std::vector<std::unique_ptr<Behavior>> behaviors_;  // RoundRobin children 1..3 (0 is clearing)

  NavState state_ = NavState::kIdle;
  Phase phase_ = Phase::kPipeline;
  msgs::Pose2D goal_;
  msgs::Time start_time_;
  msgs::Time next_tick_;
  msgs::Time next_behavior_cycle_;
  msgs::Duration tick_period_;
  msgs::Duration behavior_period_;
  msgs::Duration replan_period_;

  // ComputePathToPose branch.
  bool rate_running_ = false;  // RateController between its first tick and a pipeline halt
  msgs::Time rate_start_;
  int plan_retries_ = 0;
  bool plan_retry_pending_ = false;
  // FollowPath branch.
  bool follow_active_ = false;
  bool follow_restart_pending_ = false;
  int follow_retries_ = 0;
  planner::Path path_;
  // Outer RecoveryNode and RoundRobin.
  int recovery_count_ = 0;
  int round_robin_index_ = 0;
  int round_robin_failures_ = 0;
  Behavior* active_behavior_ = nullptr;
  AbortReason last_failure_ = AbortReason::kNone;

  AbortReason abort_reason_ = AbortReason::kNone;
  planner::PlanStatus last_plan_status_ = planner::PlanStatus::kSuccess;
  std::vector<NavEvent> events_;
  NavigatorStats stats_;
};

}  // namespace ob::navigation
