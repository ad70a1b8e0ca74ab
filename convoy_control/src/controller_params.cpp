#include "convoy_control/controller_params.h"

#include <sstream>

namespace convoy_control
{
bool parseLaw(const std::string& name, ControlLaw* law)
{
  if (name == "sliding_mode")
    *law = ControlLaw::SLIDING_MODE;
  else if (name == "path_frame_smc")
    *law = ControlLaw::PATH_FRAME_SMC;
  else if (name == "pursuit")
    *law = ControlLaw::PURSUIT;
  else
    return false;
  return true;
}

std::string lawName(ControlLaw law)
{
  switch (law)
  {
    case ControlLaw::SLIDING_MODE:
      return "sliding_mode";
    case ControlLaw::PATH_FRAME_SMC:
      return "path_frame_smc";
    case ControlLaw::PURSUIT:
      return "pursuit";
  }
  return "?";
}

bool parseHeadingRateSource(const std::string& name, HeadingRateSource* source)
{
  if (name == "finite_difference")
    *source = HeadingRateSource::FINITE_DIFFERENCE;
  else if (name == "planner")
    *source = HeadingRateSource::PLANNER;
  else
    return false;
  return true;
}

std::string headingRateSourceName(HeadingRateSource source)
{
  return source == HeadingRateSource::FINITE_DIFFERENCE ? "finite_difference" : "planner";
}

std::string ControllerParams::validate() const
{
  ControllerParams copy = *this;  // forEachParam takes fields by reference
  convoy_common::ParamErrors errors;
  copy.forEachParam(errors);
  return errors.str();
}

GovernorParams ControllerParams::governorParams() const
{
  GovernorParams g;
  g.min_range_m = governor_min_range_m;
  g.decel_mps2 = max_accel_mps2;
  g.leader_decel_mps2 = governor_leader_decel_mps2;
  g.latency_s = governor_latency_s;
  g.stop_range_m = governor_stop_range_m;
  return g;
}

std::string ControllerParams::describe() const
{
  std::ostringstream o;
  const Eigen::IOFormat f(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", ", ", "", "", "[", "]");
  o << "law: " << lawName(law) << "\n"
    << "lambda: " << lambda.transpose().format(f) << " 1/s\n"
    << "k: " << k.transpose().format(f) << " (m/s, m/s, rad/s)\n"
    << "epsilon: " << epsilon << "\n"
    << "cutoff_hz: " << cutoff_hz << " Hz\n"
    << "heading_rate_source: " << headingRateSourceName(heading_rate_source) << "\n"
    << "anti_windup: " << (anti_windup ? "true" : "false")
    << ", max_integral_term: " << max_integral_term.transpose().format(f) << " (m, m, rad)\n"
    << "path_lambda_theta: " << path_lambda_theta << " 1/s, path_k_theta: " << path_k_theta << " rad/s, "
    << "cross_track_gain: " << cross_track_gain << " rad/m, max_heading_offset_rad: " << max_heading_offset_rad
    << " rad, offset_speed_scale_mps: " << offset_speed_scale_mps << " m/s\n"
    << "pursuit_distance_m: " << pursuit_distance_m << " m, pursuit_speed_gain: " << pursuit_speed_gain
    << " 1/s, pursuit_turn_gain: " << pursuit_turn_gain << " 1/s\n"
    << "extrapolate_desired: " << (extrapolate_desired ? "true" : "false") << " (max " << max_extrapolation_s << " s)\n"
    << "wheel_radius_m: " << wheel_radius_m << " m, axle_track_m: " << axle_track_m << " m\n"
    << "max_speed_mps: " << max_speed_mps << " m/s, max_reverse_speed_mps: " << max_reverse_speed_mps
    << " m/s, max_turn_rate_radps: " << max_turn_rate_radps << " rad/s\n"
    << "max_accel_mps2: " << max_accel_mps2 << " m/s^2, max_angular_accel_radps2: " << max_angular_accel_radps2
    << " rad/s^2, preserve_curvature: " << (preserve_curvature ? "true" : "false") << "\n"
    << "governor: " << (governor ? "true" : "false") << " (min range " << governor_min_range_m << " m, leader decel "
    << governor_leader_decel_mps2 << " m/s^2, stop range " << governor_stop_range_m << " m, latency "
    << governor_latency_s << " s)";
  return o.str();
}

}  // namespace convoy_control
