// Plausibility gates of the controller's inputs (issue 14), ROS-free (std only).
//
// A finite input can still be absurd (a desired point 1e6 m away, 50 m/s, odometry stamped 30 s ago,
// a pose that jumped 5 m in one message). Each gate checks one stream against limits with units and
// returns a Verdict; the wrapper refuses what fails (counted, reported in diagnostics) and the
// follower brakes (brakeStep) instead of acting on it. Limits (docs/robustness.md):
//   desired state: |speed| <= max_desired_speed_mps; |path_angle_rate| <= max_desired_path_angle_rate_radps;
//     |path_angle| <= pi; the point within max_desired_distance_m of the follower; and, once the
//     planner has a path, within max_desired_speed_mps * elapsed + desired_jump_m of the last accepted
//     point (elapsed: stamp difference, s). The allowance grows with elapsed time, so a planner that
//     really moved its point (a reset) is accepted again after a while: refusal is never permanent.
//   odometry: a stamp at most max_odom_age_s old (and not newer than that: a clock that is off);
//     a position change of at most max_odom_speed_mps * elapsed + odom_jump_m and a yaw change of at
//     most max_odom_turn_rate_radps * elapsed + odom_yaw_jump_rad from the last accepted pose.
#pragma once

#include <cstdint>
#include <string>

#include <convoy_common/validation.h>

#include <limits>

#include "convoy_control/command_limiter.h"
#include "convoy_control/sliding_mode_controller.h"

namespace convoy_control
{
struct PlausibilityParams
{
  // desired state (convoy_msgs/DesiredState from the planner)
  double max_desired_distance_m = 5.0;  ///< desired point to follower, m (follow distance 1 m + the tracker's range)
  double max_desired_speed_mps = 2.0;   ///< |speed| of the desired point, m/s (the base's ARIA ceiling 2.2 m/s)
  double max_desired_path_angle_rate_radps = 5.0;  ///< |path_angle_rate|, rad/s (ARIA ceiling 500 deg/s = 8.7)
  double desired_jump_m = 0.5;                     ///< jump of the point beyond max_desired_speed_mps * elapsed, m
  // odometry (nav_msgs/Odometry from the base)
  double max_odom_age_s = 0.5;             ///< |receive time - header.stamp|, s
  double max_odom_speed_mps = 2.5;         ///< position change per elapsed stamp time, m/s
  double odom_jump_m = 0.2;                ///< position change beyond max_odom_speed_mps * elapsed, m
  double max_odom_turn_rate_radps = 10.0;  ///< yaw change per elapsed stamp time, rad/s
  double odom_yaw_jump_rad = 0.3;          ///< yaw change beyond max_odom_turn_rate_radps * elapsed, rad

  /// "" when valid, else "name = value unit: allowed range unit" for every bad field, "; "-separated.
  std::string validate() const;

  /// Every parameter once, f(name, field, unit, range) (the controller's ROS names; as ControllerParams).
  template <typename F>
  void forEachParam(F&& f)
  {
    const convoy_common::Range positive = convoy_common::Range::open(0.0, std::numeric_limits<double>::infinity());
    f("max_desired_distance_m", max_desired_distance_m, "m", positive);
    f("max_desired_speed_mps", max_desired_speed_mps, "m/s", positive);
    f("max_desired_path_angle_rate_radps", max_desired_path_angle_rate_radps, "rad/s", positive);
    f("desired_jump_m", desired_jump_m, "m", positive);
    f("max_odom_age_s", max_odom_age_s, "s", positive);
    f("max_odom_speed_mps", max_odom_speed_mps, "m/s", positive);
    f("odom_jump_m", odom_jump_m, "m", positive);
    f("max_odom_turn_rate_radps", max_odom_turn_rate_radps, "rad/s", positive);
    f("odom_yaw_jump_rad", odom_yaw_jump_rad, "rad", positive);
  }
};

struct Verdict
{
  bool ok = true;
  std::string reason;  ///< when refused: the field, its value and the limit, with units
};

/// Gate of the desired states. Not thread-safe (the wrapper holds its state mutex).
class DesiredStateGate
{
public:
  explicit DesiredStateGate(const PlausibilityParams& params = PlausibilityParams()) : params_(params) {}

  /// @param d       a desired state (a non-finite stamp, x, y or path angle is refused too)
  /// @param has_path the planner has a path (status other than IDLE): the jump check applies from then on
  /// @param follower the follower's latest accepted pose, or nullptr when there is none yet
  /// Accepted states become the reference of the next jump check; refused ones are counted.
  Verdict check(const DesiredPoint& d, bool has_path, const Pose2D* follower);
  void reset() { have_last_ = false; }
  uint64_t refused() const { return refused_; }
  const PlausibilityParams& params() const { return params_; }

private:
  PlausibilityParams params_;
  bool have_last_ = false;
  DesiredPoint last_;
  uint64_t refused_ = 0;
};

/// Gate of the odometry. Not thread-safe.
class OdometryGate
{
public:
  explicit OdometryGate(const PlausibilityParams& params = PlausibilityParams()) : params_(params) {}

  /// @param stamp_s the message's header.stamp, s
  /// @param now_s   its receive time on the same clock, s; NaN: no stamp-age check (the wrapper's
  ///                input cycles age odometry by its stamp already)
  /// @param pose    the odometry pose (a non-finite one, or a non-finite stamp, is refused)
  Verdict check(double stamp_s, double now_s, const Pose2D& pose);
  void reset() { have_last_ = false; }
  uint64_t refused() const { return refused_; }

private:
  PlausibilityParams params_;
  bool have_last_ = false;
  double last_stamp_s_ = 0.0;
  Pose2D last_;
  uint64_t refused_ = 0;
};

/// One braking step: (v, omega) towards zero over dt_s at the deceleration limits of `limits`
/// (max_accel_mps2, max_angular_accel_radps2), both scaled by one factor so the follower stays on
/// its arc while it stops. Reaches exactly zero; non-finite input or dt gives zero.
void brakeStep(double* v_mps, double* omega_radps, double dt_s, const CommandLimits& limits);

}  // namespace convoy_control
