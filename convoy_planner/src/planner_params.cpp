#include "convoy_planner/planner_params.h"

#include <cmath>
#include <sstream>

namespace convoy_planner
{
double PlannerParams::cutoffRadPerSec() const
{
  return 2.0 * M_PI * cutoff_hz;
}

std::string PlannerParams::validate() const
{
  PlannerParams copy = *this;  // forEachParam takes fields by reference
  convoy_common::ParamErrors errors;
  copy.forEachParam(errors);
  return errors.str();
}

std::string PlannerParams::describe() const
{
  std::ostringstream s;
  s << "follow_distance " << follow_distance_m << " m, spacing " << spacingPolicyName(spacing);
  if (spacing == SpacingPolicy::TimeHeadway)
    s << " (headway " << time_headway_s << " s on the " << (headway_on_odometry ? "odometry" : "desired point's")
      << " speed, low-passed at " << headway_speed_cutoff_hz << " Hz)";
  s << ", forget_distance " << forget_distance_m << " m, cutoff " << cutoff_hz << " Hz, uniqueness_radius "
    << uniqueness_radius_m << " m, capacity " << capacity << " crumbs, initial_fill " << initial_fill
    << ", initial_time [" << initial_time_min_s << ", " << initial_time_max_s << "] s, smooth_desired "
    << (smooth_desired ? "true" : "false") << " (catch-up " << catchup_gain_per_s << " 1/s, max " << max_catchup_mps
    << " m/s or " << catchup_speed_fraction << " v_f, point accel " << max_point_accel_mps2
    << " m/s^2), brake_for_leader " << (brake_for_leader ? "true" : "false") << ", restart_speed_after_stop "
    << (restart_speed_after_stop ? "true" : "false") << ", keep_follow_distance "
    << (keep_follow_distance ? "true" : "false") << ", forget_search_arc " << forget_search_arc_m << " m, speed_hold "
    << speed_hold_s << " s, max_crumb_gap " << max_crumb_gap_s << " s, stale_timeout " << stale_timeout_s
    << " s, closest_tau_max " << closest_tau_max << ", chord_parametrization "
    << (chord_parametrization ? "true" : "false") << ", closest_samples " << closest_samples << ", min_fit_crumbs "
    << min_fit_crumbs << ", reproject_desired " << (reproject_desired ? "true" : "false") << ", gate_leader "
    << (gate_leader ? "true" : "false") << " (sigma " << leader.sigma_m << " m, jerk " << leader.jerk_sigma_mps3
    << " m/s^3, NIS gate " << leader.gate_nis << ", reinit " << leader.reinit_s << " s), lost: memory "
    << lost_max_time_s << " s / " << lost_max_distance_m << " m, re-acquisition within " << lost_max_leader_speed_mps
    << " m/s of the last seen position";
  return s.str();
}

}  // namespace convoy_planner
