// libFuzzer harness: the breadcrumb path planner (path_planner.h) fed arbitrary streams of crumbs,
// follower poses, leader observations, cycles, resets and parameter changes, with times that go
// backwards, repeat, jump, are NaN / inf / huge, and positions that are NaN / inf / huge.
// Invariants (path_planner.h, planner_params.h), after every call:
//   - every output field is finite; filtered speed >= 0 and 0 while initializing; path angle in
//     [-pi, pi]; tau and the closest / follow / desired taus in [0, closest_tau_max];
//   - Idle publishes the zero point at speed 0; the buffer never exceeds its capacity and holds
//     the first crumb plus its fill once initialized; a valid cubic has finite coefficients;
//   - a NonFinite or OutOfOrder crumb leaves the state untouched (same output, same buffer);
//     a crumb with a non-finite field (or beyond kMaxAbsTimeS / kMaxAbsPositionM) is NonFinite, one
//     not newer than the last is OutOfOrder;
//   - a cycle before the previous one resets (time_reset) and a non-finite cycle time changes nothing;
//   - bodyToOdom keeps the body point's distance from the follower.
#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "convoy_fuzz.h"
#include "convoy_planner/path_planner.h"

using namespace convoy_planner;
using convoy_fuzz::pickDouble;
using convoy_fuzz::pickInRange;
using Output = PathPlanner::Output;

namespace
{
PlannerParams pickParams(FuzzedDataProvider& in)
{
  PlannerParams p;
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0)
    return p;  // the defaults
  p.follow_distance_m = pickInRange(in, 1e-6, 50.0);
  p.forget_distance_m = pickInRange(in, 1e-6, 50.0);
  p.cutoff_hz = pickInRange(in, 1e-6, 100.0);
  p.uniqueness_radius_m = pickInRange(in, 0.0, 5.0);
  p.capacity = in.ConsumeIntegralInRange<int>(0, 15) ? in.ConsumeIntegralInRange<int>(16, 200)
                                                     : in.ConsumeIntegralInRange<int>(16, 100000);
  p.initial_fill = in.ConsumeIntegralInRange<int>(1, in.ConsumeBool() ? 20 : 1000);
  p.initial_time_min_s = pickInRange(in, 1e-6, 3600.0);
  p.initial_time_max_s = pickInRange(in, p.initial_time_min_s, 3600.0);
  p.speed_hold_s = pickInRange(in, 0.0, 3600.0);
  p.keep_follow_distance = in.ConsumeBool();
  p.smooth_desired = in.ConsumeBool();
  p.catchup_gain_per_s = pickInRange(in, 0.0, 100.0);
  p.max_catchup_mps = pickInRange(in, 0.0, 10.0);
  p.catchup_speed_fraction = pickInRange(in, 0.0, 10.0);
  p.max_point_accel_mps2 = pickInRange(in, 0.0, 100.0);
  p.restart_speed_after_stop = in.ConsumeBool();
  p.forget_search_arc_m = pickInRange(in, 0.0, 1000.0);
  p.max_crumb_gap_s = pickInRange(in, 1e-6, 3600.0);
  p.stale_timeout_s = pickInRange(in, 1e-6, 3600.0);
  p.closest_tau_max = pickInRange(in, 1.0, 2.0);
  p.closest_samples = in.ConsumeIntegralInRange<int>(0, 15) ? in.ConsumeIntegralInRange<int>(8, 200)
                                                            : in.ConsumeIntegralInRange<int>(8, 20000);
  p.min_fit_crumbs = in.ConsumeIntegralInRange<int>(4, std::min(p.capacity / 2, 40));
  p.chord_parametrization = in.ConsumeBool();
  p.reproject_desired = in.ConsumeBool();
  return p;
}

bool sameOutput(const Output& a, const Output& b)
{
  return a.status == b.status && a.t == b.t && a.position == b.position && a.path_angle == b.path_angle &&
         a.speed == b.speed && a.filtered_speed == b.filtered_speed && a.path_angle_rate == b.path_angle_rate &&
         a.tau == b.tau && a.statistical_speed == b.statistical_speed && a.crumbs_in_buffer == b.crumbs_in_buffer &&
         a.crumbs_accepted == b.crumbs_accepted;
}

/// The largest closest_tau_max of the parameters used so far: taus found under one are kept when
/// a parameter change lowers it (until the next crumb).
double g_tau_max = 1.1;
/// A parameter change since output() was last refreshed (by a cycle or a crumb that got through):
/// output() is the last cycle's state, so its buffer count may predate a lowered capacity.
bool g_output_predates_params = false;

void checkOutput(const Output& o, const PathPlanner& pl, const char* what)
{
  const PlannerParams& p = pl.params();
  const double tau_max = std::max(g_tau_max, p.closest_tau_max);
  FUZZ_CHECK(std::isfinite(o.t) && o.position.allFinite() && std::isfinite(o.path_angle) && std::isfinite(o.speed) &&
                 std::isfinite(o.filtered_speed) && std::isfinite(o.path_angle_rate) && std::isfinite(o.tau) &&
                 std::isfinite(o.statistical_speed),
             "%s: non-finite output: t %g position (%g, %g) angle %g speed %g v_f %g rate %g tau %g v_stat %g", what,
             o.t, o.position.x(), o.position.y(), o.path_angle, o.speed, o.filtered_speed, o.path_angle_rate, o.tau,
             o.statistical_speed);
  FUZZ_CHECK(o.filtered_speed >= 0.0, "%s: filtered speed %g", what, o.filtered_speed);
  FUZZ_CHECK(o.statistical_speed >= 0.0, "%s: statistical speed %g", what, o.statistical_speed);
  FUZZ_CHECK(std::fabs(o.path_angle) <= M_PI, "%s: path angle %g", what, o.path_angle);
  FUZZ_CHECK(o.tau >= 0.0 && o.tau <= tau_max, "%s: tau %g", what, o.tau);
  FUZZ_CHECK(pl.buffer().size() <= static_cast<std::size_t>(p.capacity), "%s: %zu crumbs, capacity %d", what,
             pl.buffer().size(), p.capacity);
  if (!g_output_predates_params)
    FUZZ_CHECK(pl.buffer().size() == o.crumbs_in_buffer, "%s: buffer size %zu vs output %zu", what, pl.buffer().size(),
               o.crumbs_in_buffer);
  FUZZ_CHECK(o.status == pl.status(), "%s: output status differs from the planner's", what);
  if (o.status == PathPlanner::Status::Idle)
    FUZZ_CHECK(o.speed == 0.0 && o.position.isZero(0.0), "%s: idle with speed %g", what, o.speed);
  else
    FUZZ_CHECK(pl.buffer().size() >= 1 && o.crumbs_accepted >= 1, "%s: %zu crumbs after initialization", what,
               pl.buffer().size());
  if (o.status == PathPlanner::Status::Initializing)
    FUZZ_CHECK(o.filtered_speed == 0.0, "%s: initializing with v_f %g", what, o.filtered_speed);
  for (double t : { pl.closestTau(), pl.followTau(), pl.desiredTau() })
    FUZZ_CHECK(std::isfinite(t) && t >= 0.0 && t <= tau_max, "%s: tau %g (closest %g follow %g desired %g)", what, t,
               pl.closestTau(), pl.followTau(), pl.desiredTau());
  if (pl.path().valid())
    FUZZ_CHECK(pl.path().coefficients().allFinite(), "%s: valid cubic with non-finite coefficients", what);
  FUZZ_CHECK(pl.forgotten().size() <= PathPlanner::kForgottenKept, "%s: %zu forgotten crumbs kept", what,
             pl.forgotten().size());
}

/// What the planner accepts as a time / position (path_planner.h: kMaxAbsTimeS, kMaxAbsPositionM).
bool usableTime(double t)
{
  return std::isfinite(t) && std::abs(t) <= PathPlanner::kMaxAbsTimeS;
}
bool usablePosition(const Eigen::Vector2d& p)
{
  return p.allFinite() && p.cwiseAbs().maxCoeff() <= PathPlanner::kMaxAbsPositionM;
}

/// Times: mostly forwards from the last one, sometimes backwards, repeated or anything.
double nextTime(FuzzedDataProvider& in, double* clock)
{
  const int kind = in.ConsumeIntegralInRange<int>(0, 15);
  double t;
  if (kind < 11)
    t = *clock + in.PickValueInArray({ 1.0 / 30.0, 0.1, 0.5, 1.0 }) * in.ConsumeIntegralInRange<int>(0, 4) +
        pickInRange(in, 0.0, 1e-3);
  else if (kind < 13)
    t = *clock - pickInRange(in, 0.0, 5.0);
  else
    t = pickDouble(in, -1e4, 1e4);
  if (std::isfinite(t))
    *clock = t;
  return t;
}

Eigen::Vector2d point(FuzzedDataProvider& in, const Eigen::Vector2d& near, double spread)
{
  if (in.ConsumeIntegralInRange<int>(0, 7))
    return near + Eigen::Vector2d(pickInRange(in, -spread, spread), pickInRange(in, -spread, spread));
  return Eigen::Vector2d(pickDouble(in, -100.0, 100.0), pickDouble(in, -100.0, 100.0));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  PathPlanner planner(pickParams(in));
  g_tau_max = planner.params().closest_tau_max;
  g_output_predates_params = false;
  double clock = pickDouble(in, -100.0, 100.0);
  if (!std::isfinite(clock))
    clock = 0.0;
  planner.reset(clock);
  // a leader walking a fuzzed path, the follower somewhere behind it
  Eigen::Vector2d leader(pickInRange(in, -5.0, 5.0), pickInRange(in, -5.0, 5.0));
  double heading = pickInRange(in, -M_PI, M_PI);
  Eigen::Vector2d follower = leader - Eigen::Vector2d(std::cos(heading), std::sin(heading)) * pickInRange(in, 0.0, 3.0);
  double last_rx = -std::numeric_limits<double>::infinity();  // time of the last crumb that got through
  bool idle = true;
  bool cycled = false;  // a cycle ran since the last reset(): a time before it resets the planner

  const int ops = in.ConsumeIntegralInRange<int>(1, 80);
  for (int op = 0; op < ops && in.remaining_bytes() > 0; ++op)
  {
    switch (in.ConsumeIntegralInRange<int>(0, 15))
    {
      case 0:
      case 1:
      case 2:
      case 3:
      case 4:
      {
        // a crumb of the leader, which moves on a little
        heading += pickInRange(in, -0.5, 0.5);
        leader += Eigen::Vector2d(std::cos(heading), std::sin(heading)) * pickInRange(in, 0.0, 0.6);
        const double t = nextTime(in, &clock);
        const Eigen::Vector2d crumb = point(in, leader, 0.05);
        follower = point(in, follower, 0.3);
        const double yaw = in.ConsumeIntegralInRange<int>(0, 7) ? pickInRange(in, -4.0, 4.0) : pickDouble(in, -4, 4);
        const Output before = planner.output();
        const std::size_t buffer_before = planner.buffer().size(), accepted_before = planner.crumbsAccepted();
        const PathPlanner::CrumbReport rep = planner.addCrumb(t, crumb, follower, yaw);
        const bool finite = usableTime(t) && usablePosition(crumb) && usablePosition(follower) && std::isfinite(yaw);
        if (!finite)
          FUZZ_CHECK(rep.result == PathPlanner::CrumbResult::NonFinite, "non-finite / out-of-range crumb not rejected");
        else if (!idle && !(t > last_rx))
          FUZZ_CHECK(rep.result == PathPlanner::CrumbResult::OutOfOrder, "crumb at %g after %g not out of order", t,
                     last_rx);
        if (rep.result == PathPlanner::CrumbResult::NonFinite || rep.result == PathPlanner::CrumbResult::OutOfOrder)
        {
          FUZZ_CHECK(sameOutput(before, planner.output()) && planner.buffer().size() == buffer_before &&
                         planner.crumbsAccepted() == accepted_before,
                     "rejected crumb changed the state");
        }
        else if (rep.result == PathPlanner::CrumbResult::Refused)
        {
          // the leader gate: not where the vehicle ahead can be. The path, the buffer and the time of
          // the last crumb stay as they were (only the refusal count moves)
          FUZZ_CHECK(planner.params().gate_leader, "a crumb refused with the leader gate off");
          FUZZ_CHECK(planner.buffer().size() == buffer_before && planner.crumbsAccepted() == accepted_before,
                     "a refused crumb changed the buffer");
          FUZZ_CHECK(planner.output().crumbs_refused == before.crumbs_refused + 1, "refusal not counted");
        }
        else
        {
          g_output_predates_params = false;
          last_rx = t;
          if (rep.result == PathPlanner::CrumbResult::Initialized)
          {
            FUZZ_CHECK(idle, "initialized twice");
            const std::size_t fill = std::min<std::size_t>(planner.params().initial_fill + 1,
                                                           planner.params().capacity);
            FUZZ_CHECK(planner.buffer().size() == fill, "%zu crumbs after the first, want %zu", planner.buffer().size(),
                       fill);
          }
          idle = false;
        }
        checkOutput(planner.output(), planner, "addCrumb");
        break;
      }
      case 5:
      case 6:
      case 7:
      case 8:
      case 9:
      case 10:
      {
        const double prev_cycle = planner.output().t;
        const bool had_cycle = cycled;
        const Output before = planner.output();
        const double t = nextTime(in, &clock);
        const Output o = planner.propagate(t);
        if (!usableTime(t))
        {
          FUZZ_CHECK(sameOutput(before, o) && !o.time_reset, "a non-finite cycle time changed the output");
        }
        else if (o.time_reset)
        {
          FUZZ_CHECK(had_cycle && t < prev_cycle && o.status == PathPlanner::Status::Idle,
                     "time reset at %g after %g with status %d", t, prev_cycle, static_cast<int>(o.status));
          idle = true;
          last_rx = -std::numeric_limits<double>::infinity();
        }
        if (usableTime(t))
        {
          g_output_predates_params = false;
          cycled = true;
          if (!o.time_reset && had_cycle)
            FUZZ_CHECK(t >= prev_cycle, "cycle at %g after %g without a time reset", t, prev_cycle);
        }
        FUZZ_CHECK(sameOutput(o, planner.output()), "propagate returned something else than output()");
        checkOutput(o, planner, "propagate");
        break;
      }
      case 11:
      case 12:
      {
        const double t = nextTime(in, &clock);
        const Eigen::Vector2d pos = point(in, leader, 0.1);
        const bool moved = planner.observeLeader(t, pos);
        if (!usableTime(t) || !usablePosition(pos))
          FUZZ_CHECK(!moved, "a non-finite leader observation moved the cap");
        checkOutput(planner.output(), planner, "observeLeader");
        break;
      }
      case 13:
      {
        const double t = nextTime(in, &clock);
        planner.reset(t);
        idle = true;
        cycled = false;
        g_output_predates_params = false;
        last_rx = -std::numeric_limits<double>::infinity();
        FUZZ_CHECK(planner.status() == PathPlanner::Status::Idle && planner.buffer().empty(), "reset left crumbs");
        break;
      }
      case 14:
      {
        const PlannerParams p = pickParams(in);
        g_tau_max = std::max(g_tau_max, planner.params().closest_tau_max);
        planner.setParams(p);  // valid parameters: must not throw
        g_output_predates_params = true;
        checkOutput(planner.output(), planner, "setParams");
        break;
      }
      case 15:
      {
        const Eigen::Vector2d f(pickInRange(in, -1e3, 1e3), pickInRange(in, -1e3, 1e3));
        const Eigen::Vector2d b(pickInRange(in, -10.0, 10.0), pickInRange(in, -10.0, 10.0));
        const double yaw = pickInRange(in, -10.0, 10.0);
        const Eigen::Vector2d o = PathPlanner::bodyToOdom(f, yaw, b);
        FUZZ_CHECK(o.allFinite() && std::fabs((o - f).norm() - b.norm()) <= 1e-9 * (1.0 + f.norm()),
                   "bodyToOdom moved the point's distance: %g vs %g", (o - f).norm(), b.norm());
        break;
      }
    }
  }
  return 0;
}
