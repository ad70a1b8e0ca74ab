// Unicycle (differential-drive) pose integration, ROS-free (std only): the exact arc of a body
// moving ds along its heading while turning by dtheta.
#pragma once

#include "convoy_common/angles.h"
#include "convoy_common/pose2d.h"

#include <cmath>

namespace convoy_common
{
/// Moves `pose` by an arc of length ds (m) turning by dtheta (rad), exactly (a straight line when
/// dtheta = 0); the yaw is wrapped to (-pi, pi].
inline void integrateArc(Pose2D& pose, double ds, double dtheta)
{
  if (std::fabs(dtheta) < 1e-9)
  {
    // second-order series of the arc formula: exact to rounding for |dtheta| < 1e-9
    const double mid = pose.yaw + 0.5 * dtheta;
    pose.x += ds * std::cos(mid);
    pose.y += ds * std::sin(mid);
  }
  else
  {
    const double r = ds / dtheta;
    pose.x += r * (std::sin(pose.yaw + dtheta) - std::sin(pose.yaw));
    pose.y -= r * (std::cos(pose.yaw + dtheta) - std::cos(pose.yaw));
  }
  pose.yaw = wrapAngle(pose.yaw + dtheta);
}

}  // namespace convoy_common
