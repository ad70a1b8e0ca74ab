// Parameters of the breadcrumb path planner core (thesis Ch. 4, Table 6.1 defaults).
#pragma once

#include <convoy_common/validation.h>

#include <string>

#include "convoy_planner/leader_track.h"
#include "convoy_planner/spacing_policy.h"

namespace convoy_planner
{
/// Every tunable of the core, with the thesis's defaults. Units are in the names where SI is
/// not obvious. validate() refuses values outside the ranges documented beside each field.
struct PlannerParams
{
  double follow_distance_m =
      1.0;  ///< l, arc length from the leader's point back to the desired point (Sec 4.1.3), (0, 50] m;
            ///< with time headway the standstill gap d0
  SpacingPolicy spacing = SpacingPolicy::ConstantDistance;  ///< constant distance (the thesis) or time headway:
      ///< gap = follow_distance_m + time_headway_s * the follower's speed (spacing_policy.h)
  double time_headway_s = 1.0;  ///< h of the time-headway policy, s, [0, 10] (unused with constant distance)
  double headway_speed_cutoff_hz =
      0.2;  ///< that speed is low-passed (first order, this cutoff) before it sets the gap,
            ///< (0, 100] Hz: unfiltered, a gap that grows with the speed pushes the cap back as
            ///< the point speeds up, and the point's speed oscillates at the cap (docs/spacing.md)
  bool headway_on_odometry = false;  ///< v of the time headway: false = the speed of the follower's own published
                                     ///< desired point (what it is commanded to drive, one cycle old); true = its
                                     ///< odometry speed (observeFollowerSpeed), which closes a derivative loop through
                                     ///< the latency and the base's lag and chatters (docs/spacing.md)
  double forget_distance_m =
      0.5;                 ///< d, crumbs farther than this behind the follower are forgotten (Sec 4.1.2), (0, 50] m
  double cutoff_hz = 0.2;  ///< low-pass cutoff of the desired speed (Eq 4.7, omega_c = 2 pi f), (0, 100] Hz
  double uniqueness_radius_m =
      0.05;               ///< r of Eq 4.8: a crumb this close to the last accepted one is not unique, [0, 5] m
  int capacity = 1000;    ///< ring-buffer capacity, crumbs (overflow drops the oldest), [16, 1000000]
  int initial_fill = 10;  ///< INITIAL_FILL: artificial crumbs laid at the first crumb (Sec 4.1.5), [1, 1000]
  double initial_time_min_s =
      10.0;  ///< lower clamp of t1 (first crumb time since start) for the fill times, (0, 3600] s
  double initial_time_max_s = 30.0;  ///< upper clamp of t1, [initial_time_min_s, 3600] s
  double speed_hold_s = 1.5;         ///< a non-unique crumb zeroes the speed input (Eq 4.8) only when no unique crumb
      ///< came for this long; 0 = the thesis (zero at once), [0, 3600] s. See docs/planner.md
  bool keep_follow_distance = true;  ///< the desired point never gets closer to the leader than the follow distance
      ///< (measured from the latest crumb, unique or not, plus v_f times the time since);
      ///< false = the thesis (it coasts on the decaying speed when the leader stops)
  bool smooth_desired = true;           ///< the published desired point moves continuously: projected onto each new
                                        ///< cubic, then advanced by v_f plus a bounded catch-up towards the thesis's
                                        ///< point (one follow distance behind the leader); false = the thesis's jumps
  double catchup_gain_per_s = 0.5;      ///< catch-up rate per m of arc between the two points, 1/s, [0, 100]
  double max_catchup_mps = 0.05;        ///< bound of the catch-up speed, m/s, [0, 10]
  double catchup_speed_fraction = 0.3;  ///< the bound grows with the speed: max(max_catchup_mps, this * v_f), [0, 10]
  double max_point_accel_mps2 = 0.25;   ///< the published point's speed changes at most this fast and it brakes to
                                        ///< meet the follow-distance cap at the cap's speed (a trajectory the base can
                                        ///< drive; keep it under the controller's limit); 0 = unlimited, [0, 100] m/s^2
  bool brake_for_leader = false;        ///< with keep_follow_distance: while the leader track shows the leader
                                        ///< braking, the published point also keeps the speed from which it can
                                        ///< stop (at max_point_accel_mps2) behind where the leader will stand, so it
                                        ///< brakes with the leader instead of running into the cap at its old speed
                                        ///< (issue 16's stops); false = only the cap (docs/spacing.md)
  bool restart_speed_after_stop = true;  ///< the first unique crumb after a stop (speed input zeroed by speed_hold_s)
                                         ///< measures Eq 4.6 from the last crumb received, when the leader still stood,
                                         ///< not from the last accepted one long before; false = the thesis
  double forget_search_arc_m = 4.0;      ///< the crumb closest to the follower is searched only this far back along the
      ///< crumbs (a path crossing itself, e.g. a full lap); 0 = all (the thesis), [0, 1000] m
  double max_crumb_gap_s =
      1.0;  ///< longer waits between accepted crumbs are cut to this in the fit's time, (0, 3600] s
  double stale_timeout_s = 3.0;  ///< no crumb for this long: status STALE, speed decays to 0, (0, 3600] s
  double closest_tau_max = 1.1;  ///< closest point to the newest crumb is searched in tau [0, this] (Sec 4.1.3), [1, 2]
  int closest_samples = 111;     ///< coarse samples of that search before the refinement, [8, 1000000]
  int min_fit_crumbs = 4;  ///< forgetting never leaves fewer crumbs than this (a cubic needs 4), [4, capacity / 2]
  bool chord_parametrization = true;  ///< the cubic's parameter tau runs with the distance along the crumbs (chord
                                      ///< length) instead of their time: a leader that speeds up or stops no
                                      ///< longer bends the fit (a cubic in time cannot follow a speed change and
                                      ///< swings across the path at a corner); false = the thesis (time)
  bool reproject_desired = false;     ///< on a new cubic: false (thesis) = desired point one follow distance behind the
                                      ///< leader's point; true = previous desired point projected onto the new cubic
  bool gate_leader = true;            ///< every breadcrumb and leader position must lie where the vehicle ahead can be
                                      ///< (LeaderTrack: its filtered position, speed and acceleration, the measurement
                                      ///< noise); refused ones are counted and not used; false = the thesis (all taken)
  double lost_max_time_s = 20.0;      ///< path memory on loss: with the target lost the desired point goes on along the
                                      ///< remembered cubic to one follow distance behind where the leader was last seen
  ///< (never past the newest crumb) and brakes to rest there; after this long lost it
  ///< brakes where it is; 0 = no memory (the loss is ignored here and the
  ///< controller stops on the tracker's word: the behaviour before issue 11), [0, 3600] s
  double lost_max_distance_m = 3.0;        ///< ... or after the point moved this far of arc since the loss, [0, 1000] m
  double lost_max_leader_speed_mps = 1.2;  ///< re-acquisition: a crumb or leader position after a loss must lie within
      ///< this speed times the time lost (plus the gate's 4 sigma) of where the leader was
      ///< last seen (where it can have driven meanwhile); else refused, (0, 100] m/s
  LeaderTrackParams
      leader;  ///< that filter and its gate (leader_sigma_m, leader_jerk_sigma_mps3, leader_gate_nis, leader_reinit_s, leader_late_s)

  /// Angular cutoff omega_c, rad/s.
  double cutoffRadPerSec() const;

  /// Empty when every field is in range, else every bad one as "name = value unit: allowed range unit",
  /// '; '-separated (convoy_common/validation.h). PathPlanner refuses (throws) such parameters.
  std::string validate() const;

  /// One line listing every value with its unit (echoed at start-up).
  std::string describe() const;

  /// Every parameter once: f(name, field, unit, range) for a number, f(name, field, unit) for a flag or
  /// a name. name is the ROS parameter and config/default.yaml key; the spacing enumeration passes as its
  /// name (a std::string; an unknown one throws std::invalid_argument). The one list that the ROS wrapper
  /// reads (so every parameter is settable and an unknown key is known to be unknown), validate() checks,
  /// and the consistency test compares with config/default.yaml and cfg/Planner.cfg.
  template <typename F>
  void forEachParam(F&& f);
};

template <typename F>
void PlannerParams::forEachParam(F&& f)
{
  using convoy_common::Range;
  f("follow_distance_m", follow_distance_m, "m", Range::leftOpen(0.0, 50.0));
  std::string spacing_name = spacingPolicyName(spacing);
  f("spacing", spacing_name, "");
  spacing = parseSpacingPolicy(spacing_name);
  f("time_headway_s", time_headway_s, "s", Range::closed(0.0, 10.0));
  f("headway_on_odometry", headway_on_odometry, "");
  f("headway_speed_cutoff_hz", headway_speed_cutoff_hz, "Hz", Range::leftOpen(0.0, 100.0));
  f("forget_distance_m", forget_distance_m, "m", Range::leftOpen(0.0, 50.0));
  f("cutoff_hz", cutoff_hz, "Hz", Range::leftOpen(0.0, 100.0));
  f("uniqueness_radius_m", uniqueness_radius_m, "m", Range::closed(0.0, 5.0));
  f("capacity", capacity, "crumbs", Range::closed(16, 1000000));
  f("initial_fill", initial_fill, "crumbs", Range::closed(1, 1000));
  f("initial_time_min_s", initial_time_min_s, "s", Range::leftOpen(0.0, 3600.0));
  f("initial_time_max_s", initial_time_max_s, "s", Range::closed(initial_time_min_s, 3600.0));
  f("max_crumb_gap_s", max_crumb_gap_s, "s", Range::leftOpen(0.0, 3600.0));
  f("speed_hold_s", speed_hold_s, "s", Range::closed(0.0, 3600.0));
  f("keep_follow_distance", keep_follow_distance, "");
  f("smooth_desired", smooth_desired, "");
  f("forget_search_arc_m", forget_search_arc_m, "m", Range::closed(0.0, 1000.0));
  f("catchup_gain_per_s", catchup_gain_per_s, "1/s", Range::closed(0.0, 100.0));
  f("max_catchup_mps", max_catchup_mps, "m/s", Range::closed(0.0, 10.0));
  f("catchup_speed_fraction", catchup_speed_fraction, "", Range::closed(0.0, 10.0));
  f("max_point_accel_mps2", max_point_accel_mps2, "m/s^2", Range::closed(0.0, 100.0));
  f("restart_speed_after_stop", restart_speed_after_stop, "");
  f("brake_for_leader", brake_for_leader, "");
  f("stale_timeout_s", stale_timeout_s, "s", Range::leftOpen(0.0, 3600.0));
  f("closest_tau_max", closest_tau_max, "", Range::closed(1.0, 2.0));
  f("closest_samples", closest_samples, "", Range::closed(8, 1000000));
  f("min_fit_crumbs", min_fit_crumbs, "crumbs", Range::closed(4, capacity / 2));
  f("reproject_desired", reproject_desired, "");
  f("chord_parametrization", chord_parametrization, "");
  f("gate_leader", gate_leader, "");
  leader.forEachParam(f);
  f("lost_max_time_s", lost_max_time_s, "s", Range::closed(0.0, 3600.0));
  f("lost_max_distance_m", lost_max_distance_m, "m", Range::closed(0.0, 1000.0));
  f("lost_max_leader_speed_mps", lost_max_leader_speed_mps, "m/s", Range::leftOpen(0.0, 100.0));
}

}  // namespace convoy_planner
