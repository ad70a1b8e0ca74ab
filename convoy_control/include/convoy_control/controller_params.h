// Parameters of the follower's controller (thesis Ch. 5 and Table 6.1), defaults in one place.
// ROS-free. The ROS wrapper reads each field from the private namespace under the same name
// (vectors as 3-element lists) and refuses to start when validate() reports a problem.
#ifndef CONVOY_CONTROL_CONTROLLER_PARAMS_H
#define CONVOY_CONTROL_CONTROLLER_PARAMS_H

#include <Eigen/Dense>
#include <string>

#include "convoy_control/braking_governor.h"

namespace convoy_control
{
enum class ControlLaw
{
  SLIDING_MODE,    ///< the thesis's law, faithful (Eq 5.3-5.15)
  PATH_FRAME_SMC,  ///< sliding mode on along-track / heading error, cross-track through a bounded heading offset
  PURSUIT,         ///< baseline: steer at the leader's current relative position, no path (turtlebot_follower,
                   ///< the visp_ros Pioneer visual servo): what cuts corners
};

/// "sliding_mode" / "path_frame_smc" / "pursuit" <-> ControlLaw; parseLaw returns false on an unknown name.
bool parseLaw(const std::string& name, ControlLaw* law);
std::string lawName(ControlLaw law);

enum class HeadingRateSource
{
  FINITE_DIFFERENCE,  ///< Eq 5.14-5.15: finite difference of the path angle, Tustin low-pass
  PLANNER,            ///< DesiredState.path_angle_rate as published by the planner
};
bool parseHeadingRateSource(const std::string& name, HeadingRateSource* source);
std::string headingRateSourceName(HeadingRateSource source);

struct ControllerParams
{
  ControlLaw law = ControlLaw::SLIDING_MODE;

  // --- sliding mode (Table 6.1) ---
  Eigen::Vector3d lambda = Eigen::Vector3d(1.0, 1.0, 3.0);  ///< Lambda diag [x, y, theta], 1/s
  Eigen::Vector3d k = Eigen::Vector3d(0.1, 0.1, 3.0);       ///< K diag [m/s, m/s, rad/s]
  double epsilon = 0.2;                                     ///< boundary layer eps of Eq 5.9 (units of s)
  double cutoff_hz = 0.2;                                   ///< heading-rate low-pass cutoff (Eq 5.15), Hz
  HeadingRateSource heading_rate_source = HeadingRateSource::FINITE_DIFFERENCE;

  // --- anti-windup (the thesis's surfaces drift on the integral, Fig 6.12) ---
  bool anti_windup = true;  ///< clamp |Lambda_i * integral_i| and integrate only while unsaturated
  Eigen::Vector3d max_integral_term = Eigen::Vector3d(0.2, 0.2, 0.2);  ///< bound of Lambda*integral [m, m, rad]

  // --- path_frame_smc ---
  /// Heading loop of path_frame_smc: Lambda_theta and K_theta of its own. Table 6.1's (3, 3, eps 0.2) make
  /// an ~18 1/s heading loop that limit-cycles with a real base's turn acceleration limit and ~0.1 s of
  /// loop delay (docs/control.md, docs/closed_loop.md); 1 and 0.5 give ~3.5 1/s.
  double path_lambda_theta = 1.0;         ///< 1/s
  double path_k_theta = 0.5;              ///< rad/s
  double cross_track_gain = 3.0;          ///< heading offset per cross-track error at small errors, rad/m
  double max_heading_offset_rad = 0.2;    ///< bound of the cross-track heading offset (keeps the target in view), rad
  double offset_speed_scale_mps = 0.02;   ///< heading offset fades in with |v| up to this speed, m/s (no turning on the spot)

  // --- pursuit (the baseline) ---
  double pursuit_distance_m = 1.0;    ///< range to the leader's plate it keeps, m (the follow distance), (0, 50]
  double pursuit_speed_gain = 0.8;    ///< v = gain * (range - distance), 1/s, (0, 100]
  double pursuit_turn_gain = 2.0;     ///< omega = gain * bearing, 1/s, (0, 100]

  // --- desired state handling ---
  bool extrapolate_desired = true;  ///< move the desired point by v_d * age along the path angle between planner updates
  double max_extrapolation_s = 0.5; ///< never extrapolate further than this, s

  // --- base (Pioneer 3-DX) ---
  double wheel_radius_m = 0.0975;  ///< R, m
  double axle_track_m = 0.33;      ///< L, distance between the wheels, m

  // --- limits, all applied in one place (CommandLimiter) ---
  double max_speed_mps = 0.75;          ///< forward speed limit, m/s
  double max_reverse_speed_mps = 0.2;   ///< reverse speed limit (>= 0), m/s
  double max_turn_rate_radps = 1.0;     ///< |omega| limit, rad/s
  double max_accel_mps2 = 0.5;          ///< |dv/dt| limit, m/s^2
  double max_angular_accel_radps2 = 2.0;///< |domega/dt| limit, rad/s^2
  bool preserve_curvature = true;       ///< scale v and omega together when a speed limit clips

  // --- braking governor (braking_governor.h; the leader_position range of every frame) ---
  bool governor = false;                   ///< cap the speed so the follower can always stop short of the vehicle ahead
  double governor_min_range_m = 0.8;       ///< range to the plate ahead to stand at, m
  double governor_leader_decel_mps2 = 1.0; ///< worst braking assumed of the vehicle ahead, m/s^2
  double governor_latency_s = 0.1;         ///< frame to wheels, s
  double governor_stop_range_m = 1.0;      ///< range to the plate to stand at behind a leader seen braking, m (the
                                           ///< follow distance: follower.launch sets it to its follow_distance)

  /// The governor's parameters: these fields, with max_accel_mps2 as the follower's own braking.
  GovernorParams governorParams() const;

  /// Empty when every field is in range, else "name = value: allowed range" for each bad one, '; '-separated.
  std::string validate() const;
  /// One line per parameter with units (echoed at start-up).
  std::string describe() const;
};

}  // namespace convoy_control
#endif
