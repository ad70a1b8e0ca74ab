// nav_msgs/Odometry of a planar vehicle, as every simulated base publishes it (the world's leader,
// base_sim, vehicle_sim): one filling, one covariance convention. Internal to convoy_sim.
#pragma once

#include <cmath>
#include <string>

#include <convoy_common/pose2d.h>
#include <geometry_msgs/Quaternion.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>

namespace convoy_sim
{
/// The rotation by yaw about +z (REP-103), as a message.
inline geometry_msgs::Quaternion yawQuaternion(double yaw)
{
  const convoy_common::Quaternion c = convoy_common::yawToQuaternion(yaw);
  geometry_msgs::Quaternion q;
  q.x = c.x;
  q.y = c.y;
  q.z = c.z;
  q.w = c.w;
  return q;
}

/// Header, pose (x, y, yaw) and body twist (v, omega); covariances untouched.
inline void fillOdometry(nav_msgs::Odometry& m, const ros::Time& stamp, const std::string& frame,
                         const std::string& child, double x, double y, double yaw, double v, double omega)
{
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.child_frame_id = child;
  m.pose.pose.position.x = x;
  m.pose.pose.position.y = y;
  m.pose.pose.orientation = yawQuaternion(yaw);
  m.twist.twist.linear.x = v;
  m.twist.twist.angular.z = omega;
}

/// Planar robot: x, y, yaw known; z, roll, pitch fixed (large variance = "not estimated"); the
/// twist's covariance the same.
inline void setPlanarCovariance(nav_msgs::Odometry& m)
{
  for (int i : { 0, 7 })
    m.pose.covariance[i] = 1e-4;
  for (int i : { 14, 21, 28 })
    m.pose.covariance[i] = 1e6;
  m.pose.covariance[35] = 1e-3;
  m.twist.covariance = m.pose.covariance;
}

}  // namespace convoy_sim
