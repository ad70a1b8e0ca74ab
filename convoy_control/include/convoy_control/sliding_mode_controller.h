// The follower's tracking controller (thesis Ch. 5), ROS-free (Eigen + std).
//
// Law "sliding_mode" (faithful, Eq 5.3-5.15, REP-103 form):
//   x~ = x - x_d (heading wrapped), I += x~ dt (Eq 5.12), s = x~ + Lambda I (Eq 5.3)
//   u_eq = B+ (xdot_d - Lambda x~) (Eq 5.6), u = u_eq - B+ K sat(s / eps) (Eq 5.9, per component)
//   xdot_d = (v_d cos th_p, v_d sin th_p, th_p_dot) (Eq 5.13), th_p_dot by finite difference of the
//   path angle and the Tustin low-pass of Eq 5.14-5.15; (v, omega) from the wheel rates (Eq 5.10).
//   B B+ projects onto (cos th, sin th, 0) and (0, 0, 1): the error across the heading is never
//   corrected, so x and heading compete (thesis Ch. 6-7).
//
// Law "path_frame_smc" (improved): the same integral sliding surfaces on the error in the desired
// point's path frame (along-track e_a, cross-track e_c, heading e_th = th - th_p).
//   speed:   v = (v_d - th_p_dot e_c - l1 e_a - k1 sat(s_a / eps)) / cos(e_th)  ->  e_a' = -l1 e_a - k1 sat
//   heading: the reference heading is th_p + delta, delta = -d_max tanh(k_c e_c / d_max) sigma(v),
//            sigma(v) = clamp(v / v_scale, -1, 1): a bounded heading offset steers the robot back
//            onto the path while it moves (e_c' = v sin(delta) < 0 for e_c > 0) and fades out when it
//            stands still, so it never turns on the spot towards a point beside it (the camera keeps
//            the target in view; |th - th_p| stays near d_max at most).
//            e_h = th - th_p - delta, s_h = e_h + l3 I_h, omega = th_p_dot + delta' - l3 e_h - k3 sat(s_h / eps)
//
// Law "pursuit" (a baseline, not a path follower): steer at the leader's current relative position
// (the tracker's every-frame measurement in base_link), v = k_v (range - d), omega = k_w bearing,
// never backwards; what turtlebot_follower and the visp_ros Pioneer visual servo do. It cuts corners.
//
// Both: integral anti-windup (clamp |Lambda_i I_i| <= max_integral_term_i and integrate only while
// the last command was not clipped by a limit), speed / turn-rate / acceleration limits
// (CommandLimiter), non-finite inputs rejected.
#pragma once

#include <convoy_common/pose2d.h>
#include <limits>
#include <Eigen/Dense>

#include "convoy_control/command_limiter.h"
#include "convoy_control/controller_params.h"
#include "convoy_control/diff_drive_kinematics.h"
#include "convoy_control/tustin_low_pass.h"

namespace convoy_control
{
/// The follower's pose in its odometry frame: x, y (m), yaw (rad, CCW from odom x).
using Pose2D = convoy_common::Pose2D;

/// One desired state from the planner (convoy_msgs/DesiredState), in the odometry frame.
struct DesiredPoint
{
  double stamp_s = 0.0;          ///< time the state holds for, s
  double x = 0.0;                ///< m
  double y = 0.0;                ///< m
  double path_angle = 0.0;       ///< theta_p, rad
  double speed = 0.0;            ///< v_d, m/s
  double path_angle_rate = 0.0;  ///< planner's d(theta_p)/dt, rad/s (used with heading_rate_source planner)
};

/// Everything ControllerState carries for one cycle. For path_frame_smc the integral and surface
/// vectors are [along-track, cross-track, heading] (the cross-track "surface" is e_c itself and
/// has no integral); error and desired_rate are always in the odometry frame.
struct ControlOutput
{
  Eigen::Vector3d error = Eigen::Vector3d::Zero();             ///< x~ = x - x_d: m, m, rad
  Eigen::Vector3d error_integral = Eigen::Vector3d::Zero();    ///< m s, m s, rad s
  Eigen::Vector3d sliding_surface = Eigen::Vector3d::Zero();   ///< m, m, rad
  Eigen::Vector3d desired_rate = Eigen::Vector3d::Zero();      ///< xdot_d: m/s, m/s, rad/s
  Eigen::Vector2d u_eq = Eigen::Vector2d::Zero();              ///< equivalent control, wheel rates [r, l], rad/s
  Eigen::Vector2d wheel_rates = Eigen::Vector2d::Zero();       ///< commanded wheel rates [r, l], rad/s
  Eigen::Vector2d desired_position = Eigen::Vector2d::Zero();  ///< the (extrapolated) desired point used, m
  double v = 0.0;                                              ///< m/s
  double omega = 0.0;                                          ///< rad/s
  bool saturated = false;
  bool valid = false;  ///< false: no desired state yet or a non-finite input; the command is zero
};

class SlidingModeController
{
public:
  /// @throws std::invalid_argument when params.validate() reports a problem.
  explicit SlidingModeController(const ControllerParams& params = ControllerParams());

  /// New parameters, keeping the state (a change of law resets the integrals).
  /// @throws std::invalid_argument when params.validate() reports a problem.
  void setParams(const ControllerParams& params);
  const ControllerParams& params() const { return params_; }

  /// Forget everything: integrals, heading-rate filter, last desired state, last command.
  void reset();

  /// Hands over a new desired state. Returns false (and ignores it) when a field is non-finite
  /// or its stamp is earlier than the previous one's (time went backwards: call reset()).
  /// A stamp equal to the previous one replaces the state without a finite-difference sample.
  bool setDesired(const DesiredPoint& desired);
  bool hasDesired() const { return have_desired_; }

  /// One control cycle at time t_s (the same clock as the desired stamps) with the follower's pose.
  /// A non-finite pose, or no desired state yet, gives a zero command with valid = false.
  /// speed_cap_mps: a forward speed limit for this cycle only (the braking governor), m/s.
  ControlOutput update(double t_s, const Pose2D& pose, double speed_cap_mps = std::numeric_limits<double>::infinity());

  /// One cycle of the pursuit law at t_s: `leader` the leader's plate in base_link (x forward, y
  /// left), m. Non-finite input gives a zero command with valid = false. Limits as for update().
  ControlOutput pursue(double t_s, const Eigen::Vector2d& leader);

  /// A stopped cycle (watchdog): zero command, integrators frozen, and the next command ramps up
  /// from zero under the acceleration limits.
  ControlOutput stop();

  /// The desired heading rate in use (filtered finite difference, or the planner's), rad/s.
  double desiredHeadingRate() const;

  const DiffDriveKinematics& kinematics() const { return kin_; }

private:
  void integrate(Eigen::Vector3d* integral, const Eigen::Vector3d& error, double dt) const;
  void slidingMode(const Pose2D& pose, const Eigen::Vector3d& xd, const Eigen::Vector3d& xdot_d, double dt,
                   ControlOutput* out);
  void pathFrame(const Pose2D& pose, const Eigen::Vector3d& xd, const Eigen::Vector3d& xdot_d, double dt,
                 ControlOutput* out);

  ControllerParams params_;
  DiffDriveKinematics kin_;
  CommandLimiter limiter_;
  TustinLowPass heading_rate_filter_;

  bool have_desired_ = false;
  DesiredPoint desired_;
  bool have_last_t_ = false;
  double last_t_ = 0.0;
  bool last_saturated_ = false;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
};

}  // namespace convoy_control
