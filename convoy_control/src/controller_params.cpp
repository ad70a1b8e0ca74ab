#include "convoy_control/controller_params.h"

#include <cmath>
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

namespace
{
class Checker
{
public:
  void range(const std::string& name, double v, double lo, double hi, bool lo_open, const std::string& unit)
  {
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (ok)
      return;
    if (!out_.str().empty())
      out_ << "; ";
    out_ << name << " = " << v << ": allowed " << (lo_open ? "(" : "[") << lo << ", " << hi << "] " << unit;
  }
  void vec(const std::string& name, const Eigen::Vector3d& v, double lo, double hi, bool lo_open, const std::string& unit)
  {
    // named as the ROS parameters are (lambda_x, lambda_y, lambda_theta)
    static const char* const kAxis[3] = { "_x", "_y", "_theta" };
    for (int i = 0; i < 3; ++i)
      range(name + kAxis[i], v(i), lo, hi, lo_open, unit);
  }
  std::string str() const { return out_.str(); }

private:
  std::ostringstream out_;
};
}  // namespace

std::string ControllerParams::validate() const
{
  Checker c;
  c.vec("lambda", lambda, 0.0, 100.0, true, "1/s");
  c.vec("k", k, 0.0, 100.0, false, "(m/s, m/s, rad/s)");
  c.range("epsilon", epsilon, 0.0, 100.0, true, "(units of s)");
  c.range("cutoff_hz", cutoff_hz, 0.0, 100.0, true, "Hz");
  c.vec("max_integral_term", max_integral_term, 0.0, 100.0, false, "(m, m, rad)");
  c.range("path_lambda_theta", path_lambda_theta, 0.0, 100.0, false, "1/s");
  c.range("path_k_theta", path_k_theta, 0.0, 100.0, false, "rad/s");
  c.range("cross_track_gain", cross_track_gain, 0.0, 100.0, false, "rad/m");
  c.range("max_heading_offset_rad", max_heading_offset_rad, 0.0, 1.4, false, "rad");
  c.range("offset_speed_scale_mps", offset_speed_scale_mps, 0.0, 10.0, true, "m/s");
  c.range("pursuit_distance_m", pursuit_distance_m, 0.0, 50.0, true, "m");
  c.range("pursuit_speed_gain", pursuit_speed_gain, 0.0, 100.0, true, "1/s");
  c.range("pursuit_turn_gain", pursuit_turn_gain, 0.0, 100.0, true, "1/s");
  c.range("max_extrapolation_s", max_extrapolation_s, 0.0, 10.0, false, "s");
  c.range("wheel_radius_m", wheel_radius_m, 0.0, 10.0, true, "m");
  c.range("axle_track_m", axle_track_m, 0.0, 10.0, true, "m");
  c.range("max_speed_mps", max_speed_mps, 0.0, 10.0, true, "m/s");
  c.range("max_reverse_speed_mps", max_reverse_speed_mps, 0.0, 10.0, false, "m/s");
  c.range("governor_min_range_m", governor_min_range_m, 0.0, 100.0, false, "m");
  c.range("governor_leader_decel_mps2", governor_leader_decel_mps2, 0.0, 1e9, true, "m/s^2");
  c.range("governor_latency_s", governor_latency_s, 0.0, 5.0, false, "s");
  c.range("governor_stop_range_m", governor_stop_range_m, 0.0, 100.0, false, "m");
  c.range("max_turn_rate_radps", max_turn_rate_radps, 0.0, 20.0, true, "rad/s");
  c.range("max_accel_mps2", max_accel_mps2, 0.0, 100.0, true, "m/s^2");
  c.range("max_angular_accel_radps2", max_angular_accel_radps2, 0.0, 100.0, true, "rad/s^2");
  return c.str();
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
    << "anti_windup: " << (anti_windup ? "true" : "false") << ", max_integral_term: "
    << max_integral_term.transpose().format(f) << " (m, m, rad)\n"
    << "path_lambda_theta: " << path_lambda_theta << " 1/s, path_k_theta: " << path_k_theta << " rad/s, "
    << "cross_track_gain: " << cross_track_gain << " rad/m, max_heading_offset_rad: " << max_heading_offset_rad
    << " rad, offset_speed_scale_mps: " << offset_speed_scale_mps << " m/s\n"
    << "pursuit_distance_m: " << pursuit_distance_m << " m, pursuit_speed_gain: " << pursuit_speed_gain
    << " 1/s, pursuit_turn_gain: " << pursuit_turn_gain << " 1/s\n"
    << "extrapolate_desired: " << (extrapolate_desired ? "true" : "false") << " (max " << max_extrapolation_s
    << " s)\n"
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
