// Parameters of the follower's controller (thesis Ch. 5 and Table 6.1), defaults in one place.
// ROS-free. The ROS wrapper reads each field from the private namespace under the same name
// (vectors as 3-element lists) and refuses to start when validate() reports a problem.
#pragma once

#include <convoy_common/validation.h>

#include <Eigen/Dense>
#include <stdexcept>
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
  /// What the robot runs (the closed-loop comparison, docs/closed_loop.md); SLIDING_MODE is the thesis verbatim.
  ControlLaw law = ControlLaw::PATH_FRAME_SMC;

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
  double path_lambda_theta = 1.0;       ///< 1/s
  double path_k_theta = 0.5;            ///< rad/s
  double cross_track_gain = 3.0;        ///< heading offset per cross-track error at small errors, rad/m
  double max_heading_offset_rad = 0.2;  ///< bound of the cross-track heading offset (keeps the target in view), rad
  double offset_speed_scale_mps =
      0.02;  ///< heading offset fades in with |v| up to this speed, m/s (no turning on the spot)

  // --- pursuit (the baseline) ---
  double pursuit_distance_m = 1.0;  ///< range to the leader's plate it keeps, m (the follow distance), (0, 50]
  double pursuit_speed_gain = 0.8;  ///< v = gain * (range - distance), 1/s, (0, 100]
  double pursuit_turn_gain = 2.0;   ///< omega = gain * bearing, 1/s, (0, 100]

  // --- desired state handling ---
  bool extrapolate_desired =
      true;  ///< move the desired point by v_d * age along the path angle between planner updates
  double max_extrapolation_s = 0.5;  ///< never extrapolate further than this, s

  // --- base (Pioneer 3-DX) ---
  double wheel_radius_m = 0.0975;  ///< R, m
  double axle_track_m = 0.33;      ///< L, distance between the wheels, m

  // --- limits, all applied in one place (CommandLimiter) ---
  double max_speed_mps = 0.75;            ///< forward speed limit, m/s
  double max_reverse_speed_mps = 0.2;     ///< reverse speed limit (>= 0), m/s
  double max_turn_rate_radps = 1.0;       ///< |omega| limit, rad/s
  double max_accel_mps2 = 0.3;            ///< |dv/dt| limit, m/s^2 (the Pioneer 3-DX: ARIA TransAccel 300 mm/s^2)
  double max_angular_accel_radps2 = 1.7;  ///< |domega/dt| limit, rad/s^2 (just under ARIA RotAccel 100 deg/s^2)
  bool preserve_curvature = true;         ///< scale v and omega together when a speed limit clips

  // --- braking governor (braking_governor.h; the leader_position range of every frame) ---
  bool governor = false;              ///< cap the speed so the follower can always stop short of the vehicle ahead
  double governor_min_range_m = 0.8;  ///< range to the plate ahead to stand at, m
  double governor_leader_decel_mps2 = 1.0;  ///< worst braking assumed of the vehicle ahead, m/s^2
  double governor_latency_s = 0.1;          ///< frame to wheels, s
  double governor_stop_range_m = 1.0;       ///< range to the plate to stand at behind a leader seen braking, m (the
                                            ///< follow distance: follower.launch sets it to its follow_distance)

  /// The governor's parameters: these fields, with max_accel_mps2 as the follower's own braking.
  GovernorParams governorParams() const;

  /// Empty when every field is in range, else "name = value unit: allowed range unit" for each bad one,
  /// '; '-separated (convoy_common/validation.h).
  std::string validate() const;
  /// One line per parameter with units (echoed at start-up).
  std::string describe() const;

  /// Every parameter once: f(name, field, unit, range) for a number, f(name, field, unit) for a flag or a
  /// name; name is the ROS parameter and config/default.yaml key (vectors as name_x, name_y, name_theta,
  /// enumerations as their names: an unknown one throws std::invalid_argument). The one list the ROS
  /// wrapper reads, validate() checks and the consistency test compares with the YAML and the .cfg.
  template <typename F>
  void forEachParam(F&& f);
};

template <typename F>
void ControllerParams::forEachParam(F&& f)
{
  using convoy_common::Range;
  static const char* const kAxis[3] = { "_x", "_y", "_theta" };
  auto vec = [&f](const std::string& name, Eigen::Vector3d& v, const char* const unit[3], const Range& r) {
    for (int i = 0; i < 3; ++i)
      f(name + kAxis[i], v(i), unit[i], r);
  };
  static const char* const kPerS[3] = { "1/s", "1/s", "1/s" };
  static const char* const kRates[3] = { "m/s", "m/s", "rad/s" };
  static const char* const kLengths[3] = { "m", "m", "rad" };

  std::string law_name = lawName(law);
  f("law", law_name, "");
  if (!parseLaw(law_name, &law))
    throw std::invalid_argument("law = '" + law_name + "': allowed one of sliding_mode | path_frame_smc | pursuit");
  vec("lambda", lambda, kPerS, Range::leftOpen(0.0, 100.0));
  vec("k", k, kRates, Range::closed(0.0, 100.0));
  f("epsilon", epsilon, "s", Range::leftOpen(0.0, 100.0));
  f("cutoff_hz", cutoff_hz, "Hz", Range::leftOpen(0.0, 100.0));
  std::string source_name = headingRateSourceName(heading_rate_source);
  f("heading_rate_source", source_name, "");
  if (!parseHeadingRateSource(source_name, &heading_rate_source))
    throw std::invalid_argument("heading_rate_source = '" + source_name +
                                "': allowed one of finite_difference | planner");
  f("anti_windup", anti_windup, "");
  vec("max_integral_term", max_integral_term, kLengths, Range::closed(0.0, 100.0));
  f("path_lambda_theta", path_lambda_theta, "1/s", Range::closed(0.0, 100.0));
  f("path_k_theta", path_k_theta, "rad/s", Range::closed(0.0, 100.0));
  f("cross_track_gain", cross_track_gain, "rad/m", Range::closed(0.0, 100.0));
  f("max_heading_offset_rad", max_heading_offset_rad, "rad", Range::closed(0.0, 1.4));
  f("offset_speed_scale_mps", offset_speed_scale_mps, "m/s", Range::leftOpen(0.0, 10.0));
  f("pursuit_distance_m", pursuit_distance_m, "m", Range::leftOpen(0.0, 50.0));
  f("pursuit_speed_gain", pursuit_speed_gain, "1/s", Range::leftOpen(0.0, 100.0));
  f("pursuit_turn_gain", pursuit_turn_gain, "1/s", Range::leftOpen(0.0, 100.0));
  f("extrapolate_desired", extrapolate_desired, "");
  f("max_extrapolation_s", max_extrapolation_s, "s", Range::closed(0.0, 10.0));
  f("wheel_radius_m", wheel_radius_m, "m", Range::leftOpen(0.0, 10.0));
  f("axle_track_m", axle_track_m, "m", Range::leftOpen(0.0, 10.0));
  f("max_speed_mps", max_speed_mps, "m/s", Range::leftOpen(0.0, 10.0));
  f("max_reverse_speed_mps", max_reverse_speed_mps, "m/s", Range::closed(0.0, 10.0));
  f("max_turn_rate_radps", max_turn_rate_radps, "rad/s", Range::leftOpen(0.0, 20.0));
  f("max_accel_mps2", max_accel_mps2, "m/s^2", Range::leftOpen(0.0, 100.0));
  f("max_angular_accel_radps2", max_angular_accel_radps2, "rad/s^2", Range::leftOpen(0.0, 100.0));
  f("preserve_curvature", preserve_curvature, "");
  f("governor", governor, "");
  f("governor_min_range_m", governor_min_range_m, "m", Range::closed(0.0, 100.0));
  f("governor_leader_decel_mps2", governor_leader_decel_mps2, "m/s^2", Range::leftOpen(0.0, 1e9));
  f("governor_latency_s", governor_latency_s, "s", Range::closed(0.0, 5.0));
  f("governor_stop_range_m", governor_stop_range_m, "m", Range::closed(0.0, 100.0));
}

}  // namespace convoy_control
