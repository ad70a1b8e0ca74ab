// Angles, ROS-free: the one wrap used by every core (the planner's path angle, the controller's
// heading errors, the simulator's poses). Header-only; the wrap itself is the `angles` library's.
#pragma once

#include <angles/angles.h>

#include <cmath>

namespace convoy_common
{
/// Wraps an angle to (-pi, pi], rad (angles::normalize_angle). A non-finite angle is returned as
/// it is (NaN stays NaN, +-inf stays +-inf), so the caller's finiteness checks still see it.
inline double wrapAngle(double angle_rad)
{
  if (!std::isfinite(angle_rad))
    return angle_rad;
  return angles::normalize_angle(angle_rad);
}

}  // namespace convoy_common
