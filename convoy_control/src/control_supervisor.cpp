#include "convoy_control/control_supervisor.h"

#include <cmath>

namespace convoy_control
{
namespace
{
bool fresh(double age, double timeout)
{
  // an age below zero means the clock went backwards: not trustworthy either
  return std::isfinite(age) && age >= 0.0 && age <= timeout;
}
}  // namespace

ControlStatus supervise(const SupervisorInput& in, double timeout_s, double camera_timeout_s)
{
  if (in.desired_invalid || in.odom_invalid)
    return ControlStatus::STOPPED_INVALID;
  // a silent camera silences the chain behind it: the desired state goes stale too, and the camera
  // is what to report (an ERROR naming snake_state for as long as it lasts, not a stale WARN after
  // timeout_s: found by the closed-loop camera fault, faults.test)
  if (in.have_snake && !fresh(in.snake_age_s, camera_timeout_s))
    return ControlStatus::STOPPED_CAMERA;
  if (!in.have_desired || !in.have_odom || !fresh(in.desired_age_s, timeout_s) || !fresh(in.odom_age_s, timeout_s))
    return ControlStatus::STOPPED_STALE;
  if (in.have_snake && in.snake_lost)
  {
    if (in.planner_status == PlannerStatus::LostFollowingPath)
      return ControlStatus::LOST_FOLLOWING_PATH;
    if (in.planner_status == PlannerStatus::LostStopped)
      return ControlStatus::LOST_STOPPED;
    return ControlStatus::STOPPED_LOST;
  }
  if (in.planner_status == PlannerStatus::Idle)
    return ControlStatus::STOPPED_IDLE;
  return ControlStatus::RUNNING;
}

double inputCycleWatchdogS(bool have_snake, double timeout_s, double camera_timeout_s)
{
  return have_snake && camera_timeout_s < timeout_s ? camera_timeout_s : timeout_s;
}

bool commands(ControlStatus s)
{
  return s == ControlStatus::RUNNING || s == ControlStatus::LOST_FOLLOWING_PATH;
}

const char* statusName(ControlStatus s)
{
  switch (s)
  {
    case ControlStatus::RUNNING:
      return "running";
    case ControlStatus::STOPPED_STALE:
      return "stopped: desired state or odometry stale";
    case ControlStatus::STOPPED_LOST:
      return "stopped: target lost";
    case ControlStatus::STOPPED_IDLE:
      return "stopped: planner idle";
    case ControlStatus::STOPPED_INVALID:
      return "stopped: input refused (non-finite or implausible)";
    case ControlStatus::STOPPED_CAMERA:
      return "stopped: no snake_state (camera or tracker silent)";
    case ControlStatus::LOST_FOLLOWING_PATH:
      return "target lost: following the remembered path to the last seen position";
    case ControlStatus::LOST_STOPPED:
      return "target lost: stopped on the remembered path";
  }
  return "unknown";
}

}  // namespace convoy_control
