// Message -> core conversions of the planner's inputs and outputs: pure functions (message
// headers and tf2's header-only yaw, no node handle, no clock), gtested
// (test/planner_conversions_test.cpp) and fuzzed (fuzz/fuzz_planner_conversions.cpp).
#pragma once

#include <convoy_msgs/Breadcrumb.h>
#include <geometry_msgs/Quaternion.h>
#include <nav_msgs/Odometry.h>

#include <Eigen/Core>

#include <string>

namespace convoy_planner
{
/// What an Odometry message is to the planner.
enum class OdomCheck
{
  Ok,
  NonFinite,   ///< position x, y or the yaw (tf2::getYaw) not finite: ignored
  WrongFrame,  ///< header.frame_id set and not ~odom_frame: ignored
};

/// The follower's planar pose from odometry: *position (m) and *yaw (rad, (-pi, pi]; tf2::getYaw,
/// wrapped when it is not: at pitch +-90 deg), written only when Ok.
/// An empty header.frame_id is taken to be odom_frame.
OdomCheck fromMsg(const nav_msgs::Odometry& msg, const std::string& odom_frame, Eigen::Vector2d* position, double* yaw);

/// What a Breadcrumb (or a leader position, the same message) is to the planner.
enum class CrumbCheck
{
  Ok,                    ///< a measurement to transform into odom
  Lost,                  ///< valid = false: no measurement (target lost or not confirmed): path memory
  NonFiniteOrZeroStamp,  ///< valid but a non-finite position.x/y or a zero stamp: rejected
  NoFrame,               ///< valid but header.frame_id empty (no tf can place it): rejected
};

/// Checked in this order: Lost, NonFiniteOrZeroStamp, NoFrame.
CrumbCheck checkCrumb(const convoy_msgs::Breadcrumb& msg);

/// The rotation about z by yaw (rad) as a message (convoy_common::yawToQuaternion).
geometry_msgs::Quaternion yawToQuaternionMsg(double yaw_rad);

}  // namespace convoy_planner
