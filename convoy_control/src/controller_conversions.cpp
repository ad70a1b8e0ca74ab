#include "convoy_control/controller_conversions.h"

#include <convoy_common/pose2d.h>

#include <cmath>

namespace convoy_control
{
PlannerStatus plannerStatusFromMsg(std::uint8_t status)
{
  PlannerStatus s = PlannerStatus::Idle;
  convoy_common::plannerStatusFromByte(status, &s);
  return s;
}

DesiredConversion fromMsg(const convoy_msgs::DesiredState& msg, double now_s)
{
  DesiredConversion c;
  if (!std::isfinite(msg.x))
    c.non_finite_field = "x";
  else if (!std::isfinite(msg.y))
    c.non_finite_field = "y";
  else if (!std::isfinite(msg.path_angle))
    c.non_finite_field = "path_angle";
  else if (!std::isfinite(msg.speed))
    c.non_finite_field = "speed";
  else if (!std::isfinite(msg.path_angle_rate))
    c.non_finite_field = "path_angle_rate";
  if (!c.non_finite_field.empty())
    return c;
  c.point.stamp_s = msg.header.stamp.isZero() ? now_s : msg.header.stamp.toSec();
  c.point.x = msg.x;
  c.point.y = msg.y;
  c.point.path_angle = msg.path_angle;
  c.point.speed = msg.speed;
  c.point.path_angle_rate = msg.path_angle_rate;
  c.has_path = msg.status != convoy_msgs::DesiredState::STATUS_IDLE;
  c.status = plannerStatusFromMsg(msg.status);
  c.leader_speed_mps = std::isfinite(msg.leader_speed) ? msg.leader_speed : 0.0;
  c.leader_accel_mps2 = std::isfinite(msg.leader_accel) ? msg.leader_accel : 0.0;
  return c;
}

bool fromMsg(const nav_msgs::Odometry& msg, Pose2D* pose)
{
  const auto& p = msg.pose.pose;
  const auto& q = p.orientation;
  if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) ||
      !convoy_common::isUsableQuaternion(q.x, q.y, q.z, q.w))
    return false;
  *pose = Pose2D{ p.position.x, p.position.y, convoy_common::quaternionToYaw(q.x, q.y, q.z, q.w) };
  return true;
}

}  // namespace convoy_control
