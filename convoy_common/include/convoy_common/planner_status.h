// The path planner's status as convoy_msgs/DesiredState carries it: the one definition the planner
// (which sets it) and the controller (which acts on it) share. ROS-free (std only); the mapping to
// the message's STATUS_* constants is checked in one place (convoy_control/test/controller_conversions_test.cpp).
#pragma once

#include <cstdint>

namespace convoy_common
{
/// Same values as convoy_msgs/DesiredState's STATUS_* constants.
enum class PlannerStatus : std::uint8_t
{
  Idle = 0,               ///< no crumb yet
  Initializing = 1,       ///< first crumb + artificial fill only: speed 0 (Sec 4.1.5)
  Tracking = 2,           ///< fitted on real crumbs
  Stale = 3,              ///< no crumb for longer than stale_timeout_s: speed decaying to 0
  LostFollowingPath = 4,  ///< target lost: the point goes on along the remembered cubic to the stop point
                          ///< (one follow distance behind where the leader was last seen, never past the
                          ///< newest crumb) and brakes to rest there
  LostStopped = 5         ///< target lost and the point at rest (stop point reached, or a memory limit hit)
};

/// The largest value: a status byte above it is not a status.
constexpr std::uint8_t kPlannerStatusMax = static_cast<std::uint8_t>(PlannerStatus::LostStopped);

/// The status a byte names; false (and *status untouched) for a byte above kPlannerStatusMax.
inline bool plannerStatusFromByte(std::uint8_t byte, PlannerStatus* status)
{
  if (byte > kPlannerStatusMax)
    return false;
  *status = static_cast<PlannerStatus>(byte);
  return true;
}

}  // namespace convoy_common
