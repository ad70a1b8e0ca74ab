// Decides, once per control cycle, whether the controller may command motion (the watchdog).
// ROS-free: the wrapper hands it ages and statuses, it returns the ControllerState status.
//
// Policy (docs/control.md):
//   non-finite latest desired state or odometry     -> STOPPED_INVALID
//   snake_state seen once, then none for camera_timeout_s (the camera or the tracker went silent:
//     the last breadcrumbs describe a world that may have changed; the desired state then goes
//     stale too, and the camera is the cause to report) -> STOPPED_CAMERA
//   no desired state / odometry yet, or older than timeout_s -> STOPPED_STALE
//   tracker's latest SnakeState is LOST (however old: a tracker that went silent after a loss
//     has not found the target again): path memory (docs/control.md "Path memory on loss")
//       planner LOST_FOLLOWING_PATH (its point goes on along the remembered path to the stop
//       point, braking to rest there)               -> LOST_FOLLOWING_PATH, commanding
//       planner LOST_STOPPED (its point at rest)    -> LOST_STOPPED, zero command
//       any other planner status (it has not seen the loss, or remembers nothing) -> STOPPED_LOST
//   planner IDLE (no breadcrumb yet)                -> STOPPED_IDLE
//   planner INITIALIZING / TRACKING / STALE         -> RUNNING. During INITIALIZING the planner
//     holds speed 0 but the desired point is meaningful (1 m behind the first crumb on the
//     artificial line): the thesis drives onto it (Fig 6.1/6.3, the initial burst of speed), so
//     position is still corrected. STALE (no crumb for a while) has its speed decaying to 0 and
//     the controller holds the last desired point.
#pragma once

#include <convoy_common/planner_status.h>
#include <cstdint>

namespace convoy_control
{
/// Values equal to convoy_msgs/ControllerState's STATUS_* constants.
enum class ControlStatus : uint8_t
{
  RUNNING = 0,
  STOPPED_STALE = 1,
  STOPPED_LOST = 2,
  STOPPED_IDLE = 3,
  STOPPED_INVALID = 4,
  STOPPED_CAMERA = 5,
  LOST_FOLLOWING_PATH = 6,  ///< target lost, following the planner's remembered path: commanding
  LOST_STOPPED = 7,         ///< target lost, the planner's point at rest: zero command
};

/// Whether the status commands motion (RUNNING, LOST_FOLLOWING_PATH); every other one is a zero command.
bool commands(ControlStatus status);

/// The planner's status (convoy_msgs/DesiredState's STATUS_*): one definition, in convoy_common.
using PlannerStatus = convoy_common::PlannerStatus;

struct SupervisorInput
{
  bool have_desired = false;
  bool have_odom = false;
  double desired_age_s = 0.0;    ///< now - arrival of the latest desired state, s
  double odom_age_s = 0.0;       ///< now - arrival of the latest odometry, s
  bool desired_invalid = false;  ///< the latest desired state was rejected (non-finite)
  bool odom_invalid = false;     ///< the latest odometry was rejected (non-finite)
  PlannerStatus planner_status = PlannerStatus::Idle;
  bool have_snake = false;
  bool snake_lost = false;   ///< latest SnakeState.status is STATUS_LOST or STATUS_ACQUIRING
  double snake_age_s = 0.0;  ///< now - arrival of the latest SnakeState, s (with have_snake)
};

/// @param timeout_s watchdog timeout of desired state and odometry (> 0), s.
/// @param camera_timeout_s the same for snake_state, once one was seen (> 0), s.
ControlStatus supervise(const SupervisorInput& in, double timeout_s, double camera_timeout_s);

const char* statusName(ControlStatus status);

/// The watchdog of input cycles (`cycle: desired_state`, one cycle per desired state): with no cycle
/// for this long the wrapper runs one on its timer, and supervise() stops. A silent camera silences
/// the whole chain, so once a snake_state was seen (have_snake) the camera's timeout counts too: the
/// follower stops within camera_timeout_s, not timeout_s (found by the closed-loop camera fault).
double inputCycleWatchdogS(bool have_snake, double timeout_s, double camera_timeout_s);

}  // namespace convoy_control
