#include "navigation/nav_events.hpp"

#include <nlohmann/json.hpp>

#include "common/json_text.hpp"

namespace ob::navigation {

const char* navEventTypeName(NavEventType type) {
  switch (type) {
    case NavEventType::kGoalAccepted:
      return "goal_accepted";
    case NavEventType::kPlanSucceeded:
      return "plan_succeeded";
    case NavEventType::kPlanFailed:
      return "plan_failed";
    case NavEventType::kClearGlobalCostmap:
      return "clear_global_costmap";
    case NavEventType::kClearLocalCostmap:
      return "clear_local_costmap";
    case NavEventType::kFollowPathStarted:
      return "follow_path_started";
    case NavEventType::kControllerFailed:
      return "controller_failed";
    case NavEventType::kRecoveryStarted:
      return "recovery_started";
    case NavEventType::kRecoverySucceeded:
      return "recovery_succeeded";
    case NavEventType::kRecoveryFailed:
      return "recovery_failed";
    case NavEventType::kGoalReached:
      return "goal_reached";
    case NavEventType::kAborted:
      return "aborted";
  }
  return "unknown";
}

const char* abortReasonName(AbortReason reason) {
  switch (reason) {
    case AbortReason::kNone:
      return "none";
    case AbortReason::kPlannerFailed:
      return "planner_failed";
    case AbortReason::kNoProgress:
      return "no_progress";
    case AbortReason::kCollisionAhead:
      return "collision_ahead";
    case AbortReason::kControllerFailed:
      return "controller_failed";
    case AbortReason::kRecoveriesFailed:
      return "recoveries_failed";
    case AbortReason::kTimeout:
      return "timeout";
  }
  return "unknown";
}

std::string navEventToJson(const NavEvent& e) {
  nlohmann::ordered_json j;
  j["t"] = static_cast<double>(e.stamp.ns) / 1e9;  // [s], sim clock
  j["event"] = navEventTypeName(e.type);
  if (!e.detail.empty()) j["detail"] = e.detail;
  if (e.type == NavEventType::kPlanSucceeded || e.type == NavEventType::kPlanFailed ||
      (e.type == NavEventType::kAborted && e.reason == AbortReason::kPlannerFailed)) {
    j["plan_status"] = planner::planStatusName(e.plan_status);
  }
  if (e.type == NavEventType::kPlanSucceeded) j["path_length"] = e.value;
  if (e.reason != AbortReason::kNone) j["reason"] = abortReasonName(e.reason);
  j["retry"] = e.retry;
  j["x"] = e.pose.x;
  j["y"] = e.pose.y;
  j["yaw"] = e.pose.theta;
  return dumpJson(j);
}

}  // namespace ob::navigation
