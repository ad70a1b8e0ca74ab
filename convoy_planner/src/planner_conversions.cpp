#include "convoy_planner/planner_conversions.h"

#include <convoy_common/angles.h>
#include <convoy_common/pose2d.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>

namespace convoy_planner
{
OdomCheck fromMsg(const nav_msgs::Odometry& msg, const std::string& odom_frame, Eigen::Vector2d* position, double* yaw)
{
  const auto& p = msg.pose.pose;
  double y = tf2::getYaw(p.orientation);
  // at pitch +-90 deg tf2::getYaw answers 2 atan2(qy, qx), in (-2 pi, 2 pi]: wrapped (found by
  // fuzz_planner_conversions); a yaw already in range is kept bit for bit
  if (std::abs(y) > M_PI)
    y = convoy_common::wrapAngle(y);
  if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(y))
    return OdomCheck::NonFinite;
  if (!msg.header.frame_id.empty() && msg.header.frame_id != odom_frame)
    return OdomCheck::WrongFrame;
  *position = Eigen::Vector2d(p.position.x, p.position.y);
  *yaw = y;
  return OdomCheck::Ok;
}

CrumbCheck checkCrumb(const convoy_msgs::Breadcrumb& msg)
{
  if (!msg.valid)
    return CrumbCheck::Lost;
  if (!std::isfinite(msg.position.x) || !std::isfinite(msg.position.y) || msg.header.stamp.isZero())
    return CrumbCheck::NonFiniteOrZeroStamp;
  if (msg.header.frame_id.empty())
    return CrumbCheck::NoFrame;
  return CrumbCheck::Ok;
}

geometry_msgs::Quaternion yawToQuaternionMsg(double yaw_rad)
{
  const convoy_common::Quaternion q = convoy_common::yawToQuaternion(yaw_rad);
  geometry_msgs::Quaternion m;
  m.x = q.x;
  m.y = q.y;
  m.z = q.z;
  m.w = q.w;
  return m;
}

}  // namespace convoy_planner
