#pragma once

#include <string>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/time.hpp"
#include "planner/global_planner.hpp"

namespace ob::navigation {

//! What the navigator did, in the order it did it. The runner writes these out as JSONL
//! (navEventToJson), one object per event.
enum class NavEventType {
  kGoalAccepted,
  kPlanSucceeded,       //!< value: path length [m]; plan_status Success or Approximate
  kPlanFailed,          //!< plan_status: the typed failure
  kClearGlobalCostmap,  //!< detail: "ComputePathToPose" (context) or "RecoveryActions"
  kClearLocalCostmap,   //!< detail: "FollowPath" (context) or "RecoveryActions"
  kFollowPathStarted,   //!< the controller got a new goal (progress checker reset)
  kControllerFailed,    //!< detail: the controller's message; abort_reason-like code in `reason`
  kRecoveryStarted,     //!< detail: behaviour name; retry: the outer RecoveryNode's count so far
  kRecoverySucceeded,
  kRecoveryFailed,  //!< detail: behaviour name + why
  kGoalReached,
  kAborted,  //!< reason: AbortReason name
};
const char* navEventTypeName(NavEventType type);

//! Why NavigateToPose was aborted.
enum class AbortReason {
  kNone,
  kPlannerFailed,     //!< ComputePathToPose failed (planner_status says how) when retries ran out
  kNoProgress,        //!< the progress checker ("Failed to make progress")
  kCollisionAhead,    //!< RPP's collision look-ahead
  kControllerFailed,  //!< other controller errors (plan pruned to nothing, off the costmap)
  kRecoveriesFailed,  //!< every recovery behaviour in the round robin failed
  kTimeout,           //!< the navigator's own max_navigation_time
};
const char* abortReasonName(AbortReason reason);

struct NavEvent {
  msgs::Time stamp;
  NavEventType type = NavEventType::kGoalAccepted;
  std::string detail;
  planner::PlanStatus plan_status =
      planner::PlanStatus::kSuccess;        // kPlanSucceeded / kPlanFailed / kAborted(planner)
  AbortReason reason = AbortReason::kNone;  // kControllerFailed / kAborted
  double value = 0.0;                       // kPlanSucceeded: path length [m]
  int retry = 0;                            // the outer RecoveryNode's count at the event
  msgs::Pose2D pose;                        // robot pose at the event, global frame
};

//! One line of JSON: {"t": seconds, "event": "...", ...} (fields that apply only).
std::string navEventToJson(const NavEvent& event);

}  // namespace ob::navigation
