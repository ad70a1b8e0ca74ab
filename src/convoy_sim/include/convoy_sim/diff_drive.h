// ROS-free kinematic simulation of a differential-drive base (Pioneer 3-DX class).
//
//   command (v, omega) --limit speed/accel--> wheel rates --exact arc--> true pose (world frame)
//                                              wheel rates --encoders (radius error, slip, ticks)-->
//                                              measured travel --exact arc--> odometry (odom frame)
//
// Odometry starts at (0, 0, 0) in its own frame (the base's start pose), like a robot whose
// odometry is reset at power-on; with no encoder error it equals the truth expressed in the
// start frame. A watchdog zeroes the command cmd_timeout_s after the last accepted one.
// Not thread-safe: the owner serialises calls.
#pragma once

#include <random>

#include <convoy_common/angles.h>
#include <convoy_common/unicycle.h>

#include "convoy_sim/diff_drive_params.h"
#include "convoy_sim/scenario.h"

namespace convoy_sim
{
/// Body velocity: forward speed v (m/s, base x) and yaw rate omega (rad/s, CCW).
struct BodyTwist
{
  double v = 0.0;
  double omega = 0.0;
};

/// Moves `pose` by an arc of length ds (m) turning by dtheta (rad), exactly (convoy_common).
using convoy_common::integrateArc;

/// Wraps an angle to (-pi, pi] (convoy_common).
using convoy_common::wrapAngle;

class DiffDrive
{
public:
  /// `start` is the true start pose in the world frame. Throws std::invalid_argument on bad params.
  explicit DiffDrive(const DiffDriveParams& params, const Pose2D& start = Pose2D());

  /// Sets the time origin (s) without moving. Must be called before the first command/advance.
  void start(double t);
  bool started() const { return started_; }
  /// Re-anchors the clock at t (s) keeping pose and velocity (used when time jumps backwards).
  void resetTime(double t);

  /// Integrates to t, then takes (v, omega) as the new command and restarts the watchdog.
  /// Returns false (and ignores the command, no watchdog refresh) if v or omega is not finite
  /// or t is before the current time. A command beyond max_speed_mps / max_yaw_rate_dps is counted
  /// (clippedCommands()); the motion is clipped to them (the base's limits hold).
  bool setCommand(double t, double v, double omega);
  /// Accepted commands whose v or omega was beyond the base's limits (clipped), since construction.
  unsigned long clippedCommands() const { return clipped_commands_; }
  /// Integrates to time t (s). Returns false (no change) if t is before the current time.
  bool advance(double t);

  /// Motors enabled (default). Disabled: the commanded speed is zero (the base brakes at its limits).
  void setEnabled(bool enabled) { enabled_ = enabled; }
  bool enabled() const { return enabled_; }

  double time() const { return t_; }
  const Pose2D& truePose() const { return truth_; }  ///< world frame
  BodyTwist trueTwist() const { return vel_; }       ///< actual body velocity
  const Pose2D& odomPose() const { return odom_; }   ///< odom frame (start = origin)
  BodyTwist odomTwist() const { return odom_vel_; }  ///< velocity estimated from the encoders
  BodyTwist command() const { return cmd_; }         ///< last accepted command (unlimited)
  bool watchdogExpired() const { return !has_cmd_ || t_ >= cmd_deadline_; }
  double rightWheelRate() const;  ///< true right wheel rate, rad/s
  double leftWheelRate() const;   ///< true left wheel rate, rad/s
  const DiffDriveParams& params() const { return params_; }

private:
  void substep(double h);
  double measuredTravel(double& wheel_angle, double dangle, double radius_error, double h);

  DiffDriveParams params_;
  bool started_ = false;
  bool enabled_ = true;
  double t_ = 0.0;
  Pose2D truth_;
  Pose2D odom_;
  BodyTwist vel_;  // current (limited) body velocity
  BodyTwist odom_vel_;
  BodyTwist cmd_;
  bool has_cmd_ = false;
  double cmd_deadline_ = 0.0;
  unsigned long clipped_commands_ = 0;
  double angle_right_ = 0.0;  // accumulated true wheel angles, rad (for tick quantisation)
  double angle_left_ = 0.0;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{ 0.0, 1.0 };
};

}  // namespace convoy_sim
