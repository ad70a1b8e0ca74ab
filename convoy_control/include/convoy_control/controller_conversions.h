// Message -> core conversions of the controller's inputs: pure functions (message headers, no node
// handle, no clock), gtested (test/controller_conversions_test.cpp) and fuzzed
// (fuzz/fuzz_controller_conversions.cpp). The wrapper (controller_ros.cpp) only wires them.
#pragma once

#include <convoy_msgs/DesiredState.h>
#include <nav_msgs/Odometry.h>

#include <string>

#include "convoy_control/control_supervisor.h"
#include "convoy_control/sliding_mode_controller.h"

namespace convoy_control
{
/// A convoy_msgs/DesiredState as the controller's core takes it.
struct DesiredConversion
{
  /// Empty when every number is finite; else the first non-finite field's name (x, y,
  /// path_angle, speed, path_angle_rate) and nothing else below is filled in.
  std::string non_finite_field;
  DesiredPoint point;  ///< stamp_s: header.stamp, or now_s for a zero stamp
  /// The planner's status; a status byte above STATUS_LOST_STOPPED is IDLE (no path: hold still).
  PlannerStatus status = PlannerStatus::Idle;
  /// The planner has a path: any status byte but STATUS_IDLE (the plausibility gate's input).
  bool has_path = false;
  double leader_speed_mps = 0.0;   ///< msg.leader_speed, 0 when not finite
  double leader_accel_mps2 = 0.0;  ///< msg.leader_accel, 0 (not braking) when not finite
};

/// Converts a desired state; now_s (s) stands for a zero header stamp.
DesiredConversion fromMsg(const convoy_msgs::DesiredState& msg, double now_s);

/// The planner status a DesiredState status byte names (IDLE for a byte that names none).
PlannerStatus plannerStatusFromMsg(std::uint8_t status);

/// nav_msgs/Odometry's pose -> the core's planar pose (yaw of the quaternion, convoy_common).
/// False, *pose untouched, when x or y is not finite or the orientation is not a rotation
/// (a non-finite component or a norm below convoy_common::kMinQuaternionNorm).
bool fromMsg(const nav_msgs::Odometry& msg, Pose2D* pose);

}  // namespace convoy_control
