// Kinematic closed-loop evaluation of the controller without ROS: a unicycle (the follower)
// driven by SlidingModeController tracking an analytic desired trajectory (a straight line or a
// circle). Like the planner, the desired point first holds still for hold_s (INITIALIZING, speed
// 0, Sec 4.1.5) and then moves with the desired speed passed through the planner's 0.2 Hz Tustin
// low-pass (Eq 4.7), so it starts smoothly. Optionally with planner-like jitter (the desired point and path
// angle jump every jitter_period_s, as when the planner refits its cubic on a new breadcrumb).
// Used by the gtests and by the `convoy_control_bench` evaluation (`./convoy bench control`).
#pragma once

#include <string>
#include <vector>

#include "convoy_control/controller_params.h"

namespace convoy_control
{
struct SimScenario
{
  std::string name = "line";
  bool circle = false;       ///< false: straight line along +x; true: circle, CCW, starting at the origin heading +x
  double radius_m = 2.75;    ///< circle radius (thesis Sec 6.2), m
  double speed_mps = 0.05;   ///< desired speed, m/s
  double duration_s = 60.0;  ///< s
  double rate_hz = 30.0;     ///< controller (and planner) rate, Hz
  double hold_s = 10.0;      ///< the desired point holds still this long first, s
  double speed_filter_hz = 0.2;     ///< planner's speed low-pass (Eq 4.7); 0: speed steps at hold_s, Hz
  double along_offset_m = -0.5;     ///< initial follower position along the start tangent (negative: behind), m
  double lateral_offset_m = 0.0;    ///< initial follower position left of the start tangent, m
  double heading_offset_rad = 0.0;  ///< initial heading minus the path angle, rad
  double jitter_pos_m = 0.0;        ///< std dev of the desired point's jumps, m
  double jitter_angle_rad = 0.0;    ///< std dev of the path angle's jumps, rad
  double jitter_period_s = 1.0;     ///< the jumps change this often (breadcrumb rate), s
  unsigned seed = 1;                ///< fixed seed of the jitter
};

struct SimResult
{
  bool settled = false;              ///< the desired error fell below settle_threshold_m
  double settle_time_s = 0.0;        ///< first instant below the threshold, s
  double max_error_m = 0.0;          ///< max desired error from settling on (whole run if never settled), m
  double rms_error_m = 0.0;          ///< RMS desired error from settling on, m
  double final_error_m = 0.0;        ///< desired error at the end, m
  double max_cross_track_m = 0.0;    ///< max |cross-track error| from settling on, m
  double steady_max_error_m = 0.0;   ///< max desired error over the second half of the motion, m
  double steady_rms_error_m = 0.0;   ///< RMS desired error over the second half of the motion, m
  double max_heading_dev_rad = 0.0;  ///< max |theta - theta_p| over the whole run (target in view?), rad
  double max_speed_mps = 0.0;        ///< max |v| commanded, m/s
  double max_turn_rate_radps = 0.0;  ///< max |omega| commanded, rad/s
  std::vector<double> t, x, y, theta, xd, yd, v, omega;  ///< trace (filled when record is true)
};

/// Desired errors count from the first instant they are below this (DESIGN.md metric), m.
constexpr double kSettleThresholdM = 0.05;

SimResult runClosedLoop(const SimScenario& scenario, const ControllerParams& params, bool record = false);

/// The scenarios of `./convoy bench control` (thesis Ch. 6 at 5 cm/s and 0.5 m/s, line and circle,
/// from 0.5 m behind; the circle with a lateral offset; the circle with breadcrumb-like jitter).
std::vector<SimScenario> benchmarkScenarios();

}  // namespace convoy_control
