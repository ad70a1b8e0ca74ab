#include "convoy_planner/planner_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace convoy_planner
{
namespace
{
void checkRange(const char* name, double value, double lo, double hi, bool lo_open)
{
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok)
  {
    std::ostringstream s;
    s << "parameter '" << name << "' = " << value << " is out of range " << (lo_open ? "(" : "[") << lo << ", " << hi
      << "]";
    throw std::invalid_argument(s.str());
  }
}
}  // namespace

double PlannerParams::cutoffRadPerSec() const
{
  return 2.0 * M_PI * cutoff_hz;
}

void PlannerParams::validate() const
{
  checkRange("follow_distance_m", follow_distance_m, 0.0, 50.0, true);
  checkRange("time_headway_s", time_headway_s, 0.0, 10.0, false);
  checkRange("headway_speed_cutoff_hz", headway_speed_cutoff_hz, 0.0, 100.0, true);
  checkRange("forget_distance_m", forget_distance_m, 0.0, 50.0, true);
  checkRange("cutoff_hz", cutoff_hz, 0.0, 100.0, true);
  checkRange("uniqueness_radius_m", uniqueness_radius_m, 0.0, 5.0, false);
  checkRange("capacity", capacity, 16, 1000000, false);
  checkRange("initial_fill", initial_fill, 1, 1000, false);
  checkRange("initial_time_min_s", initial_time_min_s, 0.0, 3600.0, true);
  checkRange("initial_time_max_s", initial_time_max_s, initial_time_min_s, 3600.0, false);
  checkRange("catchup_gain_per_s", catchup_gain_per_s, 0.0, 100.0, false);
  checkRange("max_catchup_mps", max_catchup_mps, 0.0, 10.0, false);
  checkRange("catchup_speed_fraction", catchup_speed_fraction, 0.0, 10.0, false);
  checkRange("max_point_accel_mps2", max_point_accel_mps2, 0.0, 100.0, false);
  checkRange("forget_search_arc_m", forget_search_arc_m, 0.0, 1000.0, false);
  checkRange("speed_hold_s", speed_hold_s, 0.0, 3600.0, false);
  checkRange("max_crumb_gap_s", max_crumb_gap_s, 0.0, 3600.0, true);
  checkRange("stale_timeout_s", stale_timeout_s, 0.0, 3600.0, true);
  checkRange("closest_tau_max", closest_tau_max, 1.0, 2.0, false);
  checkRange("closest_samples", closest_samples, 8, 1000000, false);
  checkRange("min_fit_crumbs", min_fit_crumbs, 4, capacity / 2, false);
  checkRange("lost_max_time_s", lost_max_time_s, 0.0, 3600.0, false);
  checkRange("lost_max_distance_m", lost_max_distance_m, 0.0, 1000.0, false);
  checkRange("lost_max_leader_speed_mps", lost_max_leader_speed_mps, 0.0, 100.0, true);
  leader.validate();
}

std::string PlannerParams::describe() const
{
  std::ostringstream s;
  s << "follow_distance " << follow_distance_m << " m, spacing " << spacingPolicyName(spacing);
  if (spacing == SpacingPolicy::TimeHeadway)
    s << " (headway " << time_headway_s << " s on the " << (headway_on_odometry ? "odometry" : "desired point's")
      << " speed, low-passed at " << headway_speed_cutoff_hz << " Hz)";
  s << ", forget_distance " << forget_distance_m << " m, cutoff "
    << cutoff_hz << " Hz, uniqueness_radius " << uniqueness_radius_m << " m, capacity " << capacity
    << " crumbs, initial_fill " << initial_fill << ", initial_time [" << initial_time_min_s << ", "
    << initial_time_max_s << "] s, smooth_desired " << (smooth_desired ? "true" : "false") << " (catch-up " << catchup_gain_per_s
    << " 1/s, max " << max_catchup_mps << " m/s or " << catchup_speed_fraction << " v_f, point accel " << max_point_accel_mps2
    << " m/s^2), brake_for_leader " << (brake_for_leader ? "true" : "false") << ", restart_speed_after_stop " << (restart_speed_after_stop ? "true" : "false") << ", keep_follow_distance " << (keep_follow_distance ? "true" : "false")
    << ", forget_search_arc " << forget_search_arc_m << " m, speed_hold " << speed_hold_s << " s, max_crumb_gap " << max_crumb_gap_s << " s, stale_timeout " << stale_timeout_s << " s, closest_tau_max " << closest_tau_max
    << ", chord_parametrization " << (chord_parametrization ? "true" : "false") << ", closest_samples " << closest_samples << ", min_fit_crumbs " << min_fit_crumbs << ", reproject_desired "
    << (reproject_desired ? "true" : "false") << ", gate_leader " << (gate_leader ? "true" : "false") << " (sigma "
    << leader.sigma_m << " m, jerk " << leader.jerk_sigma_mps3 << " m/s^3, NIS gate " << leader.gate_nis << ", reinit "
    << leader.reinit_s << " s), lost: memory " << lost_max_time_s << " s / " << lost_max_distance_m
    << " m, re-acquisition within " << lost_max_leader_speed_mps << " m/s of the last seen position";
  return s.str();
}

}  // namespace convoy_planner
