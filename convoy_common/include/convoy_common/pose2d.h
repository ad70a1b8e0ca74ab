// Planar poses and the yaw <-> quaternion conversions, ROS-free (std only): a pose in the odometry
// plane (REP-103: yaw from x, CCW) and the rotation about z that a geometry_msgs/Quaternion carries.
#pragma once

#include <cmath>

namespace convoy_common
{
/// A pose in the plane: position (m) and heading yaw (rad, from x, CCW).
struct Pose2D
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// A unit quaternion's components (w + xi + yj + zk), the layout of geometry_msgs/Quaternion.
struct Quaternion
{
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};

/// The rotation about z by yaw (rad): (0, 0, sin(yaw/2), cos(yaw/2)).
inline Quaternion yawToQuaternion(double yaw_rad)
{
  Quaternion q;
  q.z = std::sin(0.5 * yaw_rad);
  q.w = std::cos(0.5 * yaw_rad);
  return q;
}

/// The yaw (rad, (-pi, pi]) of a rotation given as quaternion components (ZYX Euler angles' yaw,
/// as tf2::getYaw): atan2(2(wz + xy), 1 - 2(y^2 + z^2)). Assumes a unit quaternion: see
/// isUsableQuaternion for the check of a message's.
inline double quaternionToYaw(double x, double y, double z, double w)
{
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

inline double quaternionToYaw(const Quaternion& q)
{
  return quaternionToYaw(q.x, q.y, q.z, q.w);
}

/// Minimum quaternion norm that still names a rotation (an all-zero quaternion does not).
constexpr double kMinQuaternionNorm = 1e-6;

/// True when every component is finite and the norm is at least kMinQuaternionNorm.
inline bool isUsableQuaternion(double x, double y, double z, double w)
{
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  return std::isfinite(n) && n >= kMinQuaternionNorm;
}

}  // namespace convoy_common
