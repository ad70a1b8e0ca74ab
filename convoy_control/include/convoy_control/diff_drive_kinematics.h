// Differential-drive kinematics of the follower (thesis Eq 5.1, 5.7, 5.10) in REP-103 form.
// ROS-free: Eigen and std only.
//
// The thesis measures heading from the body y axis (xdot = -v sin th). In REP-103 (x forward,
// theta from odom x, CCW) Eq 5.1 becomes
//     xdot = R/2 cos(th) (wr + wl),  ydot = R/2 sin(th) (wr + wl),  thdot = R/L (wr - wl)
// with R the wheel radius and L the axle track (distance between the wheels). The thesis's
// Eq 5.1 writes R/(2L) and its Eq 5.10 writes the turn rate as R/(2L)(wl - wr): both follow
// from its left-handed use of the heading and a half-track L; here the turn rate is CCW
// positive (cmd_vel.angular.z) and L is the full track, so a faster right wheel turns left.
#pragma once

#include <Eigen/Dense>

#include <convoy_common/angles.h>

namespace convoy_control
{
/// Wraps an angle to (-pi, pi], rad (the one of convoy_common).
using convoy_common::wrapAngle;

/// Per-component boundary-layer saturation of Eq 5.9: s/eps inside |s| <= eps, sign(s) outside.
/// @param eps boundary-layer width (> 0), in the units of s.
Eigen::Vector3d saturate(const Eigen::Vector3d& s, double eps);
double saturate(double s, double eps);

class DiffDriveKinematics
{
public:
  /// @param wheel_radius_m R (> 0), @param axle_track_m L (> 0).
  DiffDriveKinematics(double wheel_radius_m, double axle_track_m);

  /// Input matrix B(theta) of Eq 5.1 (REP-103 form): xdot = B u, u = [w_right, w_left] (rad/s).
  Eigen::Matrix<double, 3, 2> inputMatrix(double theta_rad) const;

  /// Moore-Penrose pseudo-inverse B+ of inputMatrix(theta) (2x3), computed with Eigen's
  /// complete orthogonal decomposition (not a closed form), as Eq 5.6 uses it.
  Eigen::Matrix<double, 2, 3> pseudoInverse(double theta_rad) const;

  /// Eq 5.10 in REP-103 form: wheel rates [wr, wl] (rad/s) -> [v (m/s), omega (rad/s, CCW)].
  Eigen::Vector2d wheelRatesToTwist(const Eigen::Vector2d& wheel_rates) const;
  /// The inverse of wheelRatesToTwist.
  Eigen::Vector2d twistToWheelRates(double v_mps, double omega_radps) const;

  double wheelRadius() const { return radius_; }
  double axleTrack() const { return track_; }

private:
  double radius_;
  double track_;
};

}  // namespace convoy_control
