// gtest of the PathPlanner core against analytic leader paths (issue 4 "Must show"): a straight
// line and the thesis's 2.75 m circle, noiseless and with 2.5 cm noise (fixed seed); forgetting;
// a stationary noisy leader; the initial fill of Eq 4.9-4.12; stale crumbs, time going backwards,
// non-finite and out-of-order crumbs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "convoy_planner/path_planner.h"

using convoy_planner::Crumb;
using convoy_planner::PathPlanner;
using convoy_planner::PlannerParams;
using Status = PathPlanner::Status;
using Result = PathPlanner::CrumbResult;

namespace
{
constexpr double kCycleDt = 1.0 / 30.0;  // planner rate 30 Hz
constexpr double kCrumbPeriod = 1.0;     // Table 6.1: 1 Hz breadcrumbs
constexpr double kRadius = 2.75;         // thesis circle, m

/// These runs judge the thesis's desired point (Sec 4.1.3, 4.2) itself, not its smoothed publication.
PlannerParams thesisPoint()
{
  PlannerParams p;
  p.smooth_desired = false;
  return p;
}

/// Closed loop with a perfect follower (it sits on the desired point every cycle): crumbs of the
/// leader's true position plus Gaussian noise at 1 Hz, planner cycles at 30 Hz.
struct LoopRun
{
  std::function<Eigen::Vector2d(double)> leader;           // true leader position at t
  std::function<double(const Eigen::Vector2d&)> off_path;  // distance of a point from the true path
  // true arc length from a point back on the path to the crumb's projection onto the true path
  std::function<double(const Eigen::Vector2d&, const Eigen::Vector2d&)> arc_behind;
  double noise = 0.0;
  double t_end = 60.0;
  double t_eval = 30.0;  // evaluate after the artificial crumbs are forgotten
  PlannerParams params = thesisPoint();

  // results
  double max_off = 0.0, rms_off = 0.0;          // desired point from the true path, m (after each crumb)
  double max_gap_err = 0.0, rms_gap_err = 0.0;  // |arc behind newest crumb - follow distance|, m
  double mean_speed = 0.0;                      // mean v_f over the evaluation cycles, m/s
  double max_buffer = 0.0;
  std::size_t accepted = 0;

  void go()
  {
    PathPlanner planner(params);
    planner.reset(0.0);
    std::mt19937 rng(42);
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::Vector2d follower(0.0, 0.0);
    double yaw = 0.0;
    double next_crumb = kCrumbPeriod;
    int n_eval = 0, n_speed = 0;
    double sum_off2 = 0.0, sum_gap2 = 0.0, sum_speed = 0.0;
    for (int k = 0;; ++k)
    {
      const double t = k * kCycleDt;
      if (t > t_end)
      {
        break;
      }
      if (t >= next_crumb - 1e-9)
      {
        next_crumb += kCrumbPeriod;
        const Eigen::Vector2d crumb = leader(t) + noise * Eigen::Vector2d(g(rng), g(rng));
        const auto rep = planner.addCrumb(t, crumb, follower, yaw);
        if (t >= t_eval && rep.result == Result::Accepted)
        {
          const Eigen::Vector2d d = planner.output().position;
          const double off = off_path(d);
          const double gap = arc_behind(crumb, d) - params.follow_distance_m;
          max_off = std::max(max_off, std::abs(off));
          max_gap_err = std::max(max_gap_err, std::abs(gap));
          sum_off2 += off * off;
          sum_gap2 += gap * gap;
          ++n_eval;
        }
      }
      const PathPlanner::Output out = planner.propagate(t);
      follower = out.position;
      yaw = out.path_angle;
      max_buffer = std::max<double>(max_buffer, out.crumbs_in_buffer);
      if (t >= t_eval)
      {
        sum_speed += out.filtered_speed;
        ++n_speed;
      }
    }
    rms_off = std::sqrt(sum_off2 / std::max(n_eval, 1));
    rms_gap_err = std::sqrt(sum_gap2 / std::max(n_eval, 1));
    mean_speed = sum_speed / std::max(n_speed, 1);
    accepted = planner.crumbsAccepted();
    std::printf(
        "  off path max %.2f rms %.2f mm | gap err max %.2f rms %.2f mm | mean speed %.4f m/s | "
        "buffer max %.0f | accepted %zu\n",
        1e3 * max_off, 1e3 * rms_off, 1e3 * max_gap_err, 1e3 * rms_gap_err, mean_speed, max_buffer, accepted);
  }
};

LoopRun straightLine(double speed, double noise)
{
  LoopRun r;
  r.leader = [speed](double t) { return Eigen::Vector2d(1.5 + speed * t, 0.0); };
  r.off_path = [](const Eigen::Vector2d& p) { return p.y(); };
  r.arc_behind = [](const Eigen::Vector2d& crumb, const Eigen::Vector2d& p) { return crumb.x() - p.x(); };
  r.noise = noise;
  return r;
}

// the leader starts at (1.5, 0) heading +x and turns left on the 2.75 m circle
LoopRun circle(double speed, double noise)
{
  LoopRun r;
  const Eigen::Vector2d centre(1.5, kRadius);
  r.leader = [speed, centre](double t) {
    const double phi = speed * t / kRadius;
    return Eigen::Vector2d(centre.x() + kRadius * std::sin(phi), centre.y() - kRadius * std::cos(phi));
  };
  r.off_path = [centre](const Eigen::Vector2d& p) { return (p - centre).norm() - kRadius; };
  r.arc_behind = [centre](const Eigen::Vector2d& crumb, const Eigen::Vector2d& p) {
    const Eigen::Vector2d q = p - centre, c = crumb - centre;
    const double phi_p = std::atan2(q.x(), -q.y());  // angle along the circle from the start
    const double phi_c = std::atan2(c.x(), -c.y());
    return kRadius * std::remainder(phi_c - phi_p, 2.0 * M_PI);
  };
  r.noise = noise;
  return r;
}
}  // namespace

TEST(PathPlanner, BodyToOdomIsEq41)
{
  const Eigen::Vector2d p = PathPlanner::bodyToOdom(Eigen::Vector2d(1.0, 2.0), M_PI / 2, Eigen::Vector2d(1.5, 0.2));
  // facing +y: body x forward -> odom +y, body y left -> odom -x
  EXPECT_NEAR(p.x(), 1.0 - 0.2, 1e-12);
  EXPECT_NEAR(p.y(), 2.0 + 1.5, 1e-12);
}

TEST(PathPlanner, InitialFillMatchesEq49To412)
{
  const double d = 0.5, t_first = 2.0, t1 = 2.0;
  const Eigen::Vector2d first(1.5, 0.3);
  const auto fill = PathPlanner::initialFill(t_first, first, Eigen::Vector2d::Zero(), 0.0, d, t1, 10);
  ASSERT_EQ(fill.size(), 10u);
  const double m = first.y() / first.x();               // Eq 4.9
  const double xs = -std::sqrt(d * d / (1.0 + m * m));  // Eq 4.12, sign opposite to x1
  const double ys = m * xs;                             // Eq 4.10
  EXPECT_NEAR(fill[0].p.x(), xs, 1e-12);
  EXPECT_NEAR(fill[0].p.y(), ys, 1e-12);
  EXPECT_NEAR(fill[0].p.norm(), d, 1e-12) << "Eq 4.11";
  // module time: first crumb at t1; the far crumb at -t1, evenly spaced towards t1
  const double origin = t_first - t1;
  EXPECT_NEAR(fill[0].t - origin, -t1, 1e-12);
  for (std::size_t k = 0; k < fill.size(); ++k)
  {
    EXPECT_TRUE(fill[k].artificial);
    const double f = k / 10.0;
    EXPECT_NEAR((fill[k].p - (Eigen::Vector2d(xs, ys) + f * (first - Eigen::Vector2d(xs, ys)))).norm(), 0.0, 1e-12);
    EXPECT_NEAR(fill[k].p.y() - m * fill[k].p.x(), 0.0, 1e-12) << "on y = m x (Eq 4.10)";
    EXPECT_NEAR(fill[k].t - origin, -t1 + 2.0 * t1 * f, 1e-12);
  }
  // a first crumb straight left (x1 = 0, infinite slope) still works
  const auto left = PathPlanner::initialFill(1.0, Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d::Zero(), 0.0, d, 1.0, 10);
  EXPECT_NEAR(left[0].p.y(), -d, 1e-12);
}

TEST(PathPlanner, FirstCrumbInitializesWithSpeedZero)
{
  PlannerParams p;
  p.initial_time_min_s = 1.0;  // let t1 be the 3 s since the start
  PathPlanner planner(p);
  planner.reset(0.0);
  EXPECT_EQ(planner.propagate(0.0).status, Status::Idle);
  const auto rep = planner.addCrumb(3.0, Eigen::Vector2d(1.5, 0.0), Eigen::Vector2d::Zero(), 0.0);
  EXPECT_EQ(rep.result, Result::Initialized);
  EXPECT_EQ(planner.buffer().size(), 11u) << "INITIAL_FILL 10 + the first crumb";
  const auto out = planner.propagate(3.1);
  EXPECT_EQ(out.status, Status::Initializing);
  EXPECT_DOUBLE_EQ(out.speed, 0.0);
  EXPECT_NEAR(out.position.x(), 0.5, 1e-6) << "one follow distance behind the crumb, on the line";
  EXPECT_NEAR(out.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(out.path_angle, 0.0, 1e-9);
  EXPECT_NEAR(planner.buffer().oldest().t, 3.0 - 2.0 * 3.0, 1e-12) << "t1 = 3 s since the start";
  // a second real crumb starts tracking
  planner.addCrumb(4.0, Eigen::Vector2d(1.7, 0.0), Eigen::Vector2d::Zero(), 0.0);
  EXPECT_EQ(planner.propagate(4.1).status, Status::Tracking);
  EXPECT_NEAR(planner.output().statistical_speed, 0.2, 1e-6);
}

TEST(PathPlanner, StraightLineNoiseless)
{
  LoopRun r = straightLine(0.2, 0.0);
  r.go();
  EXPECT_LT(r.max_off, 1e-3) << "desired point on the true path within 1 mm";
  EXPECT_LT(r.max_gap_err, 1e-3) << "one follow distance behind the newest crumb";
  EXPECT_NEAR(r.mean_speed, 0.2, 0.2 * 0.01) << "filtered speed converges to the true speed";
}

TEST(PathPlanner, CircleNoiseless)
{
  LoopRun r = circle(0.1, 0.0);
  r.t_end = 120.0;
  r.t_eval = 40.0;
  r.go();
  EXPECT_LT(r.max_off, 1e-3);
  EXPECT_LT(r.max_gap_err, 1e-2);
  EXPECT_NEAR(r.mean_speed, 0.1, 0.1 * 0.02);
}

// 2.5 cm noise per axis, 1 Hz crumbs: the fit averages ~25 crumbs at the thesis's ~5 cm/s
// (6 cm/s: just above the 5 cm uniqueness radius). The maximum off-path error is ~3 cm; the RMS
// is what meets 1 cm. Uniqueness drops crumbs whose noisy step is under 5 cm, and each drop sets
// the speed input to 0 (Sec 4.1.4): the filtered speed then runs ~15 % low at this speed.
TEST(PathPlanner, StraightLineNoisy)
{
  LoopRun r = straightLine(0.06, 0.025);
  r.t_end = 400.0;
  r.t_eval = 60.0;
  r.go();
  EXPECT_LT(r.rms_off, 1e-2) << "desired point on the true path";
  EXPECT_LT(r.rms_gap_err, 1e-2) << "one follow distance behind the newest crumb";
  EXPECT_LT(r.max_gap_err, 2e-2);
  EXPECT_NEAR(r.mean_speed, 0.06, 0.06 * 0.2);
}

TEST(PathPlanner, CircleNoisy)
{
  LoopRun r = circle(0.06, 0.025);
  r.t_end = 400.0;
  r.t_eval = 60.0;
  r.go();
  EXPECT_LT(r.rms_off, 1e-2);
  EXPECT_LT(r.rms_gap_err, 1e-2);
  EXPECT_LT(r.max_gap_err, 2e-2);
  EXPECT_NEAR(r.mean_speed, 0.06, 0.06 * 0.2);
}

TEST(PathPlanner, CircleNoisyFasterSpeedConverges)
{
  LoopRun r = circle(0.1, 0.025);
  r.t_end = 300.0;
  r.t_eval = 40.0;
  r.go();
  EXPECT_NEAR(r.mean_speed, 0.1, 0.1 * 0.05) << "few uniqueness drops at 10 cm/s: speed within 5 %";
  EXPECT_LT(r.rms_off, 1.2e-2);
  EXPECT_LT(r.rms_gap_err, 1e-2);
}

// The thesis's own case: 5 cm/s with 1 Hz crumbs puts every step right at the 5 cm radius. Zeroing
// the speed input on each dropped crumb (speed_hold_s = 0, the thesis) halves the filtered speed;
// holding it for one dropped crumb (the default) keeps it within 10 %.
TEST(PathPlanner, SpeedAtTheUniquenessRadiusIsHeldThroughDroppedCrumbs)
{
  LoopRun held = circle(0.05, 0.01);
  held.t_end = 300.0;
  held.t_eval = 60.0;
  held.go();
  EXPECT_NEAR(held.mean_speed, 0.05, 0.05 * 0.1) << "speed held through single non-unique crumbs";

  LoopRun thesis = circle(0.05, 0.01);
  thesis.t_end = 300.0;
  thesis.t_eval = 60.0;
  thesis.params.speed_hold_s = 0.0;
  thesis.params.restart_speed_after_stop = false;
  thesis.go();
  EXPECT_LT(thesis.mean_speed, 0.05 * 0.8) << "the thesis's rule runs low at the radius";
  EXPECT_LT(held.rms_gap_err, 1e-2);
}

// Thesis Sec 6.1: the target moves 1 m and stops. The thesis's propagation coasts on the decaying
// filtered speed and parks the desired point too close to the leader; keep_follow_distance holds it
// one follow distance behind the (noisy, non-unique) crumbs of the stationary leader.
double finalGapAfterStop(bool keep)
{
  PlannerParams p;
  p.keep_follow_distance = keep;
  PathPlanner planner(p);
  planner.reset(0.0);
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 0.005);
  auto leader = [](double t) { return Eigen::Vector2d(1.5 + 0.1 * std::clamp(t - 10.0, 0.0, 10.0), 0.0); };
  Eigen::Vector2d follower(0.0, 0.0);
  double next_crumb = kCrumbPeriod;
  for (int k = 0; k * kCycleDt <= 60.0; ++k)
  {
    const double t = k * kCycleDt;
    if (t >= next_crumb - 1e-9)
    {
      next_crumb += kCrumbPeriod;
      planner.addCrumb(t, leader(t) + Eigen::Vector2d(g(rng), g(rng)), follower, 0.0);
    }
    follower = planner.propagate(t).position;
  }
  return (leader(60.0) - follower).norm() - p.follow_distance_m;
}

TEST(PathPlanner, StopKeepsTheFollowDistance)
{
  const double kept = finalGapAfterStop(true);
  const double thesis = finalGapAfterStop(false);
  std::printf("  gap error after the stop: keep_follow_distance %.1f mm, without (thesis coasting) %.1f mm\n",
              1e3 * kept, 1e3 * thesis);
  EXPECT_LT(std::abs(kept), 0.015) << "one follow distance behind the stopped leader";
  EXPECT_LT(thesis, -0.03) << "the thesis's coasting parks the desired point closer (this test can tell them apart)";
}

// smooth_desired: the published point never jumps at a crumb (the thesis's jumps are the controller's
// largest errors in the closed loop) and still converges one follow distance behind the leader.
TEST(PathPlanner, SmoothDesiredIsContinuousAndConverges)
{
  for (bool smooth : { false, true })
  {
    PlannerParams p;
    p.smooth_desired = smooth;
    PathPlanner planner(p);
    planner.reset(0.0);
    std::mt19937 rng(11);
    std::normal_distribution<double> g(0.0, 0.005);
    const Eigen::Vector2d centre(1.5, kRadius);
    auto leader = [&](double t) {
      const double phi = 0.05 * std::max(0.0, t - 5.0) / kRadius;
      return Eigen::Vector2d(centre.x() + kRadius * std::sin(phi), centre.y() - kRadius * std::cos(phi));
    };
    Eigen::Vector2d follower(0.0, 0.0), prev(0.0, 0.0);
    double next_crumb = kCrumbPeriod, max_step = 0.0, sum_gap = 0.0;
    int n = 0;
    for (int k = 0; k * kCycleDt <= 120.0; ++k)
    {
      const double t = k * kCycleDt;
      if (t >= next_crumb - 1e-9)
      {
        next_crumb += kCrumbPeriod;
        planner.addCrumb(t, leader(t) + Eigen::Vector2d(g(rng), g(rng)), follower, 0.0);
      }
      const PathPlanner::Output out = planner.propagate(t);
      if (t > 30.0)
      {
        max_step = std::max(max_step, (out.position - prev).norm());
        // the true arc from the desired point to the leader, minus the follow distance
        const Eigen::Vector2d q = out.position - centre, c = leader(t) - centre;
        sum_gap += kRadius * std::remainder(std::atan2(c.x(), -c.y()) - std::atan2(q.x(), -q.y()), 2.0 * M_PI) - 1.0;
        ++n;
      }
      prev = out.position;
      follower = out.position;
    }
    const double mean_gap = sum_gap / n;
    std::printf("  smooth_desired %d: largest step per cycle %.1f mm, mean gap error %.1f mm\n", smooth, 1e3 * max_step,
                1e3 * mean_gap);
    if (smooth)
    {
      EXPECT_LT(max_step, 0.05 * kCycleDt + 0.002) << "no jumps: at most v dt plus the bounded catch-up";
      EXPECT_LT(std::abs(mean_gap), 0.01) << "one follow distance behind the leader on average";
    }
    else
    {
      EXPECT_GT(max_step, 0.01) << "the thesis's point jumps at crumbs (the test tells the two apart)";
    }
  }
}

// Two laps of the 2.75 m circle: the path crosses itself, and the search for the crumb closest to
// the follower (bounded by forget_search_arc_m) must not pick an old crumb of the previous lap.
TEST(PathPlanner, FullLapsKeepTheBufferLocal)
{
  LoopRun laps = circle(0.3, 0.0);
  laps.t_end = 130.0;
  laps.t_eval = 70.0;
  laps.go();
  EXPECT_LT(laps.max_buffer, 20.0) << "only the local crumbs";
  EXPECT_LT(laps.max_off, 5e-3) << "desired point on the circle in the second lap";
}

TEST(PathPlanner, UniquenessHoldThenZero)
{
  PathPlanner planner;  // speed_hold_s 1.5 s
  planner.reset(0.0);
  const Eigen::Vector2d f(0.0, 0.0);
  planner.addCrumb(1.0, Eigen::Vector2d(1.5, 0.0), f, 0.0);
  planner.addCrumb(2.0, Eigen::Vector2d(1.6, 0.0), f, 0.0);
  const double v = planner.output().statistical_speed;
  EXPECT_GT(v, 0.05);
  EXPECT_EQ(planner.addCrumb(3.0, Eigen::Vector2d(1.62, 0.0), f, 0.0).result, Result::NotUnique);
  EXPECT_DOUBLE_EQ(planner.output().statistical_speed, v) << "1 s since the last unique crumb: held";
  EXPECT_EQ(planner.addCrumb(4.0, Eigen::Vector2d(1.63, 0.0), f, 0.0).result, Result::NotUnique);
  EXPECT_DOUBLE_EQ(planner.output().statistical_speed, 0.0) << "2 s > 1.5 s: the leader stands still";
}

TEST(PathPlanner, StationaryNoisyLeaderGivesZeroSpeedAndBoundedBuffer)
{
  PlannerParams p;
  p.capacity = 64;
  PathPlanner planner(p);
  planner.reset(0.0);
  std::mt19937 rng(42);
  // noise with the uniqueness radius at 3 sigma of a crumb-to-crumb step (Sec 4.1.4)
  const double sigma = p.uniqueness_radius_m / 3.0 / std::sqrt(2.0);
  std::normal_distribution<double> g(0.0, sigma);
  const Eigen::Vector2d leader(1.5, 0.0);
  Eigen::Vector2d follower(0.0, 0.0);
  const Eigen::Vector2d start_desired(0.5, 0.0);
  double max_speed = 0.0, max_drift = 0.0, sum_speed = 0.0;
  std::size_t max_buffer = 0;
  double next = 1.0;
  for (int k = 0; k < 30 * 1200; ++k)  // 20 minutes
  {
    const double t = k * kCycleDt;
    if (t >= next - 1e-9)
    {
      next += 1.0;
      planner.addCrumb(t, leader + Eigen::Vector2d(g(rng), g(rng)), follower, 0.0);
    }
    const auto out = planner.propagate(t);
    follower = out.position;
    max_speed = std::max(max_speed, out.filtered_speed);
    sum_speed += out.filtered_speed;
    if (out.status != Status::Idle)
    {
      max_drift = std::max(max_drift, (out.position - start_desired).norm());
    }
    max_buffer = std::max(max_buffer, out.crumbs_in_buffer);
  }
  const double mean_speed = sum_speed / (30 * 1200);
  std::printf("  stationary: max speed %.4f m/s, mean %.5f m/s, max drift %.1f mm, max buffer %zu, accepted %zu\n",
              max_speed, mean_speed, 1e3 * max_drift, max_buffer, planner.crumbsAccepted());
  EXPECT_LT(mean_speed, 1e-3) << "no creep: the speed stays at 0 but for blips";
  // a rare accepted noisy crumb gives a small blip only: with restart_speed_after_stop it is measured
  // over one crumb period (the radius plus noise per second, then low-passed), not over the whole wait
  EXPECT_LT(max_speed, 0.075);
  EXPECT_LT(max_drift, 0.2) << "the desired point stays put within the noise the fit sees";
  EXPECT_LE(max_buffer, 64u) << "bounded by the capacity";
  EXPECT_LT(planner.crumbsAccepted(), 1200u / 5) << "most crumbs are not unique";
}

TEST(PathPlanner, ForgettingKeepsOnlyWhatTheForgetDistanceAllows)
{
  LoopRun r = straightLine(0.1, 0.0);
  r.params.forget_distance_m = 0.5;
  r.go();
  // window: from forget distance behind the follower (one follow distance behind the leader) to the
  // leader: 1.5 m at 10 cm per crumb -> 16 crumbs (+1 for the crumb just beyond d that stays)
  EXPECT_LE(r.max_buffer, 17.0);
  EXPECT_GE(r.max_buffer, 15.0);
  LoopRun wide = straightLine(0.1, 0.0);
  wide.params.forget_distance_m = 1.5;
  wide.go();
  EXPECT_GE(wide.max_buffer, 25.0) << "a longer forget distance keeps more";
  EXPECT_LE(wide.max_buffer, 27.0);
}

TEST(PathPlanner, UniquenessOutOfOrderAndNonFinite)
{
  PlannerParams thesis;
  thesis.speed_hold_s = 0.0;  // the thesis: a non-unique crumb zeroes the speed input at once
  PathPlanner planner(thesis);
  planner.reset(0.0);
  const Eigen::Vector2d f(0.0, 0.0);
  EXPECT_EQ(planner.addCrumb(1.0, Eigen::Vector2d(1.5, 0.0), f, 0.0).result, Result::Initialized);
  EXPECT_EQ(planner.addCrumb(2.0, Eigen::Vector2d(1.7, 0.0), f, 0.0).result, Result::Accepted);
  EXPECT_GT(planner.output().statistical_speed, 0.1);
  EXPECT_EQ(planner.addCrumb(3.0, Eigen::Vector2d(1.73, 0.02), f, 0.0).result, Result::NotUnique);
  EXPECT_DOUBLE_EQ(planner.output().statistical_speed, 0.0) << "Eq 4.8: not unique -> speed input 0";
  EXPECT_EQ(planner.crumbsAccepted(), 2u);
  EXPECT_EQ(planner.addCrumb(2.5, Eigen::Vector2d(2.5, 0.0), f, 0.0).result, Result::OutOfOrder);
  EXPECT_EQ(planner.addCrumb(4.0, Eigen::Vector2d(std::nan(""), 0.0), f, 0.0).result, Result::NonFinite);
  EXPECT_EQ(planner.addCrumb(std::nan(""), Eigen::Vector2d(2.0, 0.0), f, 0.0).result, Result::NonFinite);
  EXPECT_EQ(planner.crumbsAccepted(), 2u);
  EXPECT_EQ(planner.buffer().size(), 12u);
}

TEST(PathPlanner, StaleCrumbsDecaySpeedToZero)
{
  PlannerParams p = thesisPoint();
  p.stale_timeout_s = 2.0;
  PathPlanner planner(p);
  planner.reset(0.0);
  double t = 0.0;
  for (int i = 1; i <= 20; ++i)
  {
    planner.addCrumb(i, Eigen::Vector2d(1.5 + 0.2 * i, 0.0), planner.output().position, 0.0);
    for (; t < i + 1.0 - 1e-9; t += kCycleDt)
    {
      planner.propagate(t);
    }
  }
  EXPECT_EQ(planner.output().status, Status::Tracking);
  EXPECT_GT(planner.output().speed, 0.15);
  // no more crumbs
  for (; t < 20.0 + p.stale_timeout_s - 0.1; t += kCycleDt)
  {
    planner.propagate(t);
  }
  EXPECT_EQ(planner.output().status, Status::Tracking) << "not yet stale";
  for (; t < 20.0 + p.stale_timeout_s + 10.0; t += kCycleDt)
  {
    planner.propagate(t);
  }
  EXPECT_EQ(planner.output().status, Status::Stale);
  EXPECT_LT(planner.output().speed, 1e-3) << "decayed through the low-pass";
  const double tau_before = planner.output().tau;
  planner.propagate(t + 1.0);
  EXPECT_NEAR(planner.output().tau, tau_before, 1e-4) << "the desired point comes to rest";
  // a new crumb resumes tracking
  planner.addCrumb(t + 1.5, Eigen::Vector2d(6.0, 0.0), planner.output().position, 0.0);
  EXPECT_EQ(planner.propagate(t + 1.6).status, Status::Tracking);
}

TEST(PathPlanner, TimeGoingBackwardsResets)
{
  PathPlanner planner;
  planner.reset(0.0);
  planner.addCrumb(1.0, Eigen::Vector2d(1.5, 0.0), Eigen::Vector2d::Zero(), 0.0);
  EXPECT_FALSE(planner.propagate(10.0).time_reset);
  const auto out = planner.propagate(5.0);
  EXPECT_TRUE(out.time_reset);
  EXPECT_EQ(out.status, Status::Idle);
  EXPECT_EQ(planner.buffer().size(), 0u);
  EXPECT_EQ(planner.addCrumb(5.5, Eigen::Vector2d(1.5, 0.0), Eigen::Vector2d::Zero(), 0.0).result, Result::Initialized);
}

TEST(PathPlanner, PropagationAdvancesVfDtOfArcLength)
{
  PathPlanner planner(thesisPoint());
  planner.reset(0.0);
  // a leader on a curve, so arc length is not chord length
  auto leader = [](double t) { return Eigen::Vector2d(1.5 + 0.2 * t, 0.3 * std::sin(0.2 * t)); };
  double t = 0.0;
  for (int i = 1; i <= 15; ++i)
  {
    planner.addCrumb(i, leader(i), planner.output().position, planner.output().path_angle);
    for (; t < i + 1.0 - 1e-9; t += kCycleDt)
    {
      planner.propagate(t);
    }
  }
  const double tau0 = planner.output().tau;
  const auto out = planner.propagate(t);  // one cycle after the last
  const double s = planner.path().arcLength(tau0, out.tau);
  EXPECT_NEAR(s, out.speed * kCycleDt, 1e-9) << "Eq 4.13 by quadrature";
  const double tau_step = planner.path().tauAtArcLengthStepping(tau0, out.speed * kCycleDt, 0.0, 1.1);
  EXPECT_LT((planner.path().position(tau_step) - out.position).norm(), 1e-3) << "same point as 1e-6 stepping";
  EXPECT_NEAR(out.path_angle,
              std::atan2(planner.path().derivative(out.tau).y(), planner.path().derivative(out.tau).x()), 1e-12);
}

TEST(PathPlanner, ReprojectOptionKeepsTheDesiredPointContinuous)
{
  PlannerParams p;
  p.reproject_desired = true;
  PathPlanner planner(p);
  planner.reset(0.0);
  double t = 0.0, max_jump = 0.0;
  Eigen::Vector2d prev = Eigen::Vector2d::Zero();
  bool have = false;
  for (int i = 1; i <= 40; ++i)
  {
    planner.addCrumb(i, Eigen::Vector2d(1.5 + 0.1 * i, 0.0), planner.output().position, 0.0);
    for (; t < i + 1.0 - 1e-9; t += kCycleDt)
    {
      const auto out = planner.propagate(t);
      if (have && i > 3)
      {
        max_jump = std::max(max_jump, (out.position - prev).norm());
      }
      prev = out.position;
      have = true;
    }
  }
  EXPECT_LT(max_jump, 0.2 * kCycleDt + 1e-3) << "no jump larger than one cycle's travel";
}

TEST(PathPlanner, ParamsValidateNamesTheParameter)
{
  PlannerParams p;
  EXPECT_EQ(p.validate(), "");
  p.cutoff_hz = 0.0;
  p.leader.sigma_m = -1.0;
  EXPECT_EQ(p.validate(), "cutoff_hz = 0 Hz: allowed (0, 100] Hz; leader_sigma_m = -1 m: allowed (0, 10] m")
      << "every error at once, each with its value, unit and range";
  EXPECT_THROW(PathPlanner{ p }, std::invalid_argument);
  PlannerParams q;
  q.follow_distance_m = std::nan("");
  EXPECT_NE(q.validate().find("follow_distance_m = nan m"), std::string::npos) << q.validate();
}

// ---- a leader that starts from rest, drives the 2.75 m circle at 0.5 m/s and may stop again ----
// (scenarios/circle_fast*.yaml without the camera): stands at (1.5, 0) until t_go, accelerates at
// 0.25 m/s^2 to 0.5 m/s on the circle, optionally brakes at 0.25 m/s^2 from t_stop. A perfect
// follower sits on the published point; crumbs at 1 Hz, noiseless.
struct StartStopRun
{
  PlannerParams params;
  double t_go = 3.0, t_stop = 1e9, t_end = 30.0;
  double v_max = 0.5, accel = 0.25;
  double crumb_period = kCrumbPeriod;
  bool observe_leader = false;  // observeLeader() every cycle (the tracker's every-frame position)

  // results
  double max_off = 0.0;             // published point from the true path (line behind the start + circle), m
  double max_jump = 0.0;            // largest move of the published point in one cycle, m
  double max_speed_mismatch = 0.0;  // |speed - distance moved / dt| over cycles without a crumb, m/s
  double max_accel = 0.0;           // |d speed / dt| over cycles without a crumb, m/s^2
  double t_speed_80 = -1.0;         // first time since t_go the filtered speed reaches 80 % of v_max, s
  double max_lag = 0.0;             // largest (leader arc - point arc - follow distance): too far behind, m
  double min_gap = 1e9;             // smallest (leader arc - point arc - follow distance): too close if < 0, m
  double final_gap = 0.0;           // the same at t_end, m

  double arcOfLeader(double t) const
  {
    const double tu = std::max(0.0, t - t_go);
    const double t_acc = v_max / accel;
    double s = tu < t_acc ? 0.5 * accel * tu * tu : 0.5 * v_max * t_acc + v_max * (tu - t_acc);
    if (t > t_stop)
    {
      const double tb = std::min(t - t_stop, v_max / accel);  // braking from v_max (t_stop after t_acc)
      s = arcOfLeader(t_stop) + v_max * tb - 0.5 * accel * tb * tb;
    }
    return s;
  }
  static Eigen::Vector2d onPath(double s)
  {
    if (s <= 0.0)
      return { 1.5 + s, 0.0 };
    const double phi = s / kRadius;
    return { 1.5 + kRadius * std::sin(phi), kRadius - kRadius * std::cos(phi) };
  }
  // (arc, distance from the path) of a point, the lap chosen nearest the arc `hint`
  static std::pair<double, double> project(const Eigen::Vector2d& p, double hint)
  {
    const Eigen::Vector2d c(1.5, kRadius);
    const Eigen::Vector2d q = p - c;
    double phi = std::atan2(q.x(), -q.y());
    phi += 2.0 * M_PI * std::round((hint / kRadius - phi) / (2.0 * M_PI));
    std::pair<double, double> on_circle{ kRadius * phi, std::abs(q.norm() - kRadius) };
    if (p.x() <= 1.5 && hint < kRadius * M_PI && std::abs(p.y()) < on_circle.second)
      return { p.x() - 1.5, std::abs(p.y()) };
    return on_circle;
  }

  void go()
  {
    max_off = max_jump = max_speed_mismatch = max_accel = max_lag = final_gap = 0.0;
    t_speed_80 = -1.0;
    min_gap = 1e9;
    PathPlanner planner(params);
    planner.reset(0.0);
    Eigen::Vector2d follower(0.0, 0.0), prev(0.0, 0.0);
    double yaw = 0.0, prev_speed = 0.0;
    bool have_prev = false;
    double next_crumb = crumb_period;
    for (int k = 0; k * kCycleDt <= t_end + 1e-9; ++k)
    {
      const double t = k * kCycleDt;
      bool crumb = false;
      if (t >= next_crumb - 1e-9)
      {
        next_crumb += crumb_period;
        planner.addCrumb(t, onPath(arcOfLeader(t)), follower, yaw);
        crumb = true;
      }
      if (observe_leader && !crumb)
        planner.observeLeader(t, onPath(arcOfLeader(t)));
      const PathPlanner::Output out = planner.propagate(t);
      if (out.status == Status::Idle)
        continue;
      follower = out.position;
      yaw = out.path_angle;
      const auto [arc, off] = project(out.position, arcOfLeader(t) - params.follow_distance_m);
      if (out.status == Status::Tracking)
      {
        max_off = std::max(max_off, off);
        const double gap = arcOfLeader(t) - arc - params.follow_distance_m;
        if (t > t_go)
        {
          max_lag = std::max(max_lag, gap);
          min_gap = std::min(min_gap, gap);
        }
        final_gap = gap;
      }
      if (have_prev)
      {
        const double moved = (out.position - prev).norm();
        max_jump = std::max(max_jump, moved);
        if (!crumb)
        {
          max_speed_mismatch = std::max(max_speed_mismatch, std::abs(std::abs(out.speed) - moved / kCycleDt));
          max_accel = std::max(max_accel, std::abs(out.speed - prev_speed) / kCycleDt);
        }
      }
      if (t_speed_80 < 0.0 && t > t_go && out.filtered_speed >= 0.8 * v_max)
        t_speed_80 = t - t_go;
      prev = out.position;
      prev_speed = out.speed;
      have_prev = true;
    }
    std::printf(
        "  off path max %.1f mm | jump max %.1f mm | speed vs motion %.4f m/s | accel max %.3f m/s^2 | "
        "80 %% speed after %.2f s | lag max %.0f mm | gap min %.0f mm, final %.0f mm\n",
        1e3 * max_off, 1e3 * max_jump, max_speed_mismatch, max_accel, t_speed_80, 1e3 * max_lag, 1e3 * min_gap,
        1e3 * final_gap);
  }
};

// chord_parametrization: the leader stood, then drives off round the corner. A cubic in time has
// the slow initial line and the fast arc at very different rates of tau and swings across the path
// (the follower once turned away from the leader and lost it at 0.5 m/s); in chord length it does not.
TEST(PathPlanner, ChordParametrizationHoldsTheCornerFromRest)
{
  StartStopRun chord;
  chord.go();
  StartStopRun time;
  time.params.chord_parametrization = false;
  time.go();
  EXPECT_LT(chord.max_off, 0.02) << "chord length: the published point stays on the leader's path";
  EXPECT_GT(time.max_off, 2.0 * chord.max_off) << "time (the thesis): the fit swings off the path";
}

// The published speed is the published point's own speed (the controller feeds it forward), and
// it changes no faster than max_point_accel_mps2, so the point is a trajectory the base can drive.
TEST(PathPlanner, PublishedSpeedIsThePointsOwnAndDrivable)
{
  StartStopRun run;
  run.go();
  EXPECT_LT(run.max_speed_mismatch, 2e-3) << "speed = distance moved per cycle";
  EXPECT_LE(run.max_accel, run.params.max_point_accel_mps2 + 1e-6);
  const double v_top = run.v_max * (1.0 + run.params.catchup_speed_fraction);  // v_f plus the catch-up
  EXPECT_LT(run.max_jump, v_top * kCycleDt + 2e-3) << "no jumps at the crumbs";
  EXPECT_LT(run.final_gap, 0.02) << "caught up to one follow distance behind the leader";
  EXPECT_GT(run.final_gap, -0.02);
}

// restart_speed_after_stop: after a standstill Eq 4.6 measures the first step over the whole wait
// (the last accepted crumb is from before it) and the speed estimate starts near 0.
TEST(PathPlanner, RestartAfterAStopMeasuresFromTheLastCrumb)
{
  StartStopRun restart;
  restart.t_go = 20.0;
  restart.t_end = 45.0;
  restart.go();
  StartStopRun thesis = restart;
  thesis.params.restart_speed_after_stop = false;
  thesis.go();
  EXPECT_LT(restart.max_lag, thesis.max_lag - 0.1) << "the point falls less far behind the starting leader";
}

// Braking from 0.5 m/s at 0.25 m/s^2: the cap of keep_follow_distance moves on at no more than the
// speed of the last crumb interval and is re-anchored by each crumb, so the published point stops
// one follow distance behind; how close it comes meanwhile is set by how late the crumbs tell of
// the braking (1 Hz: ~12 cm; 5 Hz: a few cm). The thesis coasts on the filtered speed.
TEST(PathPlanner, StopFromSpeedKeepsTheFollowDistance)
{
  StartStopRun run;
  run.t_stop = 15.0;
  run.t_end = 30.0;
  run.go();
  StartStopRun fast = run;
  fast.crumb_period = 0.2;
  fast.go();
  StartStopRun thesis = run;
  thesis.params.keep_follow_distance = false;
  thesis.params.smooth_desired = false;
  thesis.go();
  EXPECT_GT(run.min_gap, -0.15) << "1 Hz crumbs: the braking is seen up to a crumb interval late";
  EXPECT_GT(fast.min_gap, -0.05) << "5 Hz crumbs";
  EXPECT_LT(std::abs(run.final_gap), 0.03) << "parks one follow distance behind";
  EXPECT_LT(std::abs(fast.final_gap), 0.03);
  EXPECT_LT(thesis.min_gap, -0.4) << "the thesis coasts on the filtered speed (this test tells them apart)";
  // observeLeader: the cap follows where the leader is every cycle, crumbs still at 1 Hz
  StartStopRun observed = run;
  observed.observe_leader = true;
  observed.go();
  EXPECT_GT(observed.min_gap, -0.02) << "the braking is seen within a cycle";
  EXPECT_LT(std::abs(observed.final_gap), 0.03);
  EXPECT_LT(observed.max_speed_mismatch, 2e-3);
}

// observeLeader leaves a steadily driving leader's desired point alone (it re-anchors the cap where
// the crumbs would put it) and is refused without a fit of real crumbs or for bad input.
TEST(PathPlanner, ObserveLeaderKeepsSteadyFollowingAndRejectsBadInput)
{
  StartStopRun plain;
  plain.go();
  StartStopRun observed;
  observed.observe_leader = true;
  observed.go();
  EXPECT_LT(std::abs(observed.final_gap - plain.final_gap), 0.005);
  EXPECT_LT(observed.max_off, 0.01);
  PathPlanner planner;
  planner.reset(0.0);
  EXPECT_FALSE(planner.observeLeader(1.0, Eigen::Vector2d(1.0, 0.0))) << "idle: nothing to cap";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(planner.observeLeader(nan, Eigen::Vector2d(1.0, 0.0)));
  EXPECT_FALSE(planner.observeLeader(1.0, Eigen::Vector2d(nan, 0.0)));
}

TEST(PathPlanner, InputsBeyondAnyRealRangeAreRejectedLikeNonFinite)
{
  // found by fuzz_planner: a crumb 2e307 m away was accepted and gave an infinite speed and a NaN
  // path angle rate; such crumbs, positions and times are now refused like NaN
  PathPlanner planner;
  planner.reset(0.0);
  const Eigen::Vector2d f(0.0, 0.0);
  ASSERT_EQ(planner.addCrumb(1.0, Eigen::Vector2d(1.5, 0.0), f, 0.0).result, Result::Initialized);
  planner.propagate(1.5);
  const PathPlanner::Output before = planner.output();
  EXPECT_EQ(planner.addCrumb(2.0, Eigen::Vector2d(-2e307, -2e307), f, 0.0).result, Result::NonFinite);
  EXPECT_EQ(planner.addCrumb(2.0, Eigen::Vector2d(1.6, 0.0), Eigen::Vector2d(1e7, 0.0), 0.0).result, Result::NonFinite);
  EXPECT_EQ(planner.addCrumb(1e300, Eigen::Vector2d(1.6, 0.0), f, 0.0).result, Result::NonFinite);
  EXPECT_FALSE(planner.observeLeader(1e300, Eigen::Vector2d(1.6, 0.0)));
  const PathPlanner::Output after = planner.propagate(1e300);
  EXPECT_EQ(after.t, before.t) << "a cycle at 1e300 s changes nothing";
  EXPECT_FALSE(after.time_reset);
  EXPECT_EQ(planner.addCrumb(2.0, Eigen::Vector2d(1.6, 0.0), f, 0.0).result, Result::Accepted)
      << "the state is untouched: the next real crumb is taken";
  const PathPlanner::Output o = planner.propagate(2.1);
  EXPECT_TRUE(std::isfinite(o.speed) && std::isfinite(o.path_angle_rate) && o.position.allFinite());
}

TEST(PathPlanner, CrumbsADenormalApartGiveAFiniteSpeed)
{
  // found by fuzz_planner: a crumb 7e-322 s after the previous one, 140 m away, gave v = inf.
  // The leader gate (the default) refuses such a crumb outright:
  {
    PathPlanner gated;
    gated.reset(-20.0);
    ASSERT_EQ(gated.addCrumb(0.0, Eigen::Vector2d(1.5, 0.0), Eigen::Vector2d(0.0, 0.0), 0.0).result,
              Result::Initialized);
    EXPECT_EQ(
        gated.addCrumb(7.2627649938663242e-322, Eigen::Vector2d(-100.0, -100.0), Eigen::Vector2d(0.0, 0.0), 0.0).result,
        Result::Refused);
  }
  // without it (gate_leader false) the crumb is accepted, and the statistical speed stays finite
  PlannerParams p;
  p.gate_leader = false;
  PathPlanner planner(p);
  planner.reset(-20.0);
  const Eigen::Vector2d f(0.0, 0.0);
  ASSERT_EQ(planner.addCrumb(0.0, Eigen::Vector2d(1.5, 0.0), f, 0.0).result, Result::Initialized);
  ASSERT_EQ(planner.addCrumb(7.2627649938663242e-322, Eigen::Vector2d(-100.0, -100.0), f, 0.0).result,
            Result::Accepted);
  EXPECT_TRUE(std::isfinite(planner.output().statistical_speed)) << planner.output().statistical_speed;
  const PathPlanner::Output o = planner.propagate(0.1);
  EXPECT_TRUE(std::isfinite(o.filtered_speed) && std::isfinite(o.speed) && std::isfinite(o.path_angle_rate));
}

TEST(PathPlanner, PathAngleOfADegenerateFillIsWrapped)
{
  // found by fuzz_planner: a first crumb on the follower with a vanishing forget distance lays the
  // whole fill on one point; the path angle fell back to the follower's yaw unwrapped (7 rad)
  PlannerParams p;
  p.forget_distance_m = 1e-13;
  PathPlanner planner(p);
  planner.reset(0.0);
  const double yaw = 7.0;
  ASSERT_EQ(planner.addCrumb(1.0, Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(2.0, 1.0), yaw).result,
            Result::Initialized);
  const double angle = planner.output().path_angle;
  EXPECT_LE(std::abs(angle), M_PI) << angle;
  EXPECT_NEAR(std::cos(angle), std::cos(yaw), 1e-9);
  EXPECT_NEAR(std::sin(angle), std::sin(yaw), 1e-9);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// ---------------------------------------------------------------------------------------------
// Path memory on loss (markLost): a straight line, so the answers are analytic
// ---------------------------------------------------------------------------------------------
namespace
{
/// Leader on the x axis: stands at 1.5 m until 3 s, then 0.5 m/s^2 up to vmax. Perfect follower on
/// the published point, 1 Hz noiseless crumbs, 30 Hz cycles. Lost from t_lost (markLost every cycle,
/// no measurement) until t_back (crumbs again).
struct LossRun
{
  PlannerParams params;
  double t_lost = 8.3;
  double t_back = 1e9;
  double t_end = 20.0;
  double far_crumb_at = -1.0;  // a crumb 10 m off, offered once at this time while lost (identity)
  double vmax = 0.5;           // the leader's cruise speed, m/s

  // results
  double remaining_at_loss = 0.0;  // arc to the stop point when the loss began, m
  double speed_at_loss = 0.0;      // the point's speed then, m/s
  double x_at_loss = 0.0;
  double newest_crumb_x = 0.0;  // the last crumb before the loss
  double max_x_lost = -1e9;     // farthest the point got while lost
  double max_abs_y_lost = 0.0;
  double max_accel_lost = 0.0;   // |d speed / dt| while lost, m/s^2
  double max_accel_after = 0.0;  // the same in the 5 s after the re-acquisition
  double final_x = 0.0, final_speed = 0.0;
  Status status_lost_first = Status::Idle;  // the status in the first lost cycle
  Status status_before_back = Status::Idle;
  Status final_status = Status::Idle;
  Result far_result = Result::Accepted;
  double stopped_at = -1.0;  // first time LostStopped
  double max_time_seen_lost = 0.0;

  double leader(double t) const
  {
    if (t < 3.0)
      return 1.5;
    const double ta = t - 3.0, t_acc = vmax / 0.5;  // 0.5 m/s^2 up to vmax
    return ta < t_acc ? 1.5 + 0.25 * ta * ta : 1.5 + 0.25 * t_acc * t_acc + vmax * (ta - t_acc);
  }

  void go()
  {
    PathPlanner planner(params);
    planner.reset(0.0);
    Eigen::Vector2d follower(0.0, 0.0);
    double next_crumb = 0.0, prev_speed = 0.0;
    bool was_lost = false, far_done = false;
    for (int k = 0;; ++k)
    {
      const double t = k * kCycleDt;
      if (t > t_end)
        break;
      const bool lost = t >= t_lost && t < t_back;
      if (lost)
      {
        if (!was_lost)
        {
          remaining_at_loss = -1.0;  // filled after markLost below
        }
        planner.markLost(t);
        if (far_crumb_at > 0.0 && !far_done && t >= far_crumb_at)
        {
          far_done = true;
          far_result = planner.addCrumb(t, Eigen::Vector2d(leader(t) + 10.0, 0.0), follower, 0.0).result;
        }
      }
      else if (t >= next_crumb - 1e-9)
      {
        next_crumb = std::floor(t + 1e-9) + 1.0;
        planner.addCrumb(t, Eigen::Vector2d(leader(t), 0.0), follower, 0.0);
        if (t < t_lost)
          newest_crumb_x = leader(t);
      }
      const PathPlanner::Output out = planner.propagate(t);
      if (lost && !was_lost)
      {
        remaining_at_loss = planner.lostRemainingM();
        speed_at_loss = prev_speed;
        x_at_loss = follower.x();
        status_lost_first = out.status;
      }
      const double accel = k > 0 ? std::abs(out.speed - prev_speed) / kCycleDt : 0.0;
      if (lost)
      {
        max_x_lost = std::max(max_x_lost, out.position.x());
        max_abs_y_lost = std::max(max_abs_y_lost, std::abs(out.position.y()));
        max_accel_lost = std::max(max_accel_lost, accel);
        max_time_seen_lost = std::max(max_time_seen_lost, planner.lostElapsedS());
        if (out.status == Status::LostStopped && stopped_at < 0.0)
          stopped_at = t;
        status_before_back = out.status;
      }
      else if (t >= t_back && t < t_back + 5.0)
        max_accel_after = std::max(max_accel_after, accel);
      was_lost = lost;
      prev_speed = out.speed;
      follower = out.position;
      final_x = out.position.x();
      final_speed = out.speed;
      final_status = out.status;
    }
  }
};
// m/s^2 over the acceleration limit: the last cycle into rest (the point's speed is held over a cycle and
// the remaining arc is not a whole cycle's; measured 0.03 here, one cycle of ~8 mm/s)
constexpr double kAccelTol = 0.04;
}  // namespace

// Lost while the point lags the stop point (the leader sped up): it goes on along the remembered
// path, brakes, and comes to rest exactly one follow distance behind the newest crumb, never past it.
TEST(PathPlanner, LostFollowsTheRememberedPathToTheLastSeenPositionMinusTheFollowDistance)
{
  LossRun run;
  run.vmax = 0.2;
  run.t_lost = 12.3;
  run.params.catchup_gain_per_s = 0.0;  // the point lags the cap by the low-pass's lag, v tau = 0.2 m/s * 0.8 s
  run.go();
  const double stop_x = run.newest_crumb_x - run.params.follow_distance_m;  // analytic: a line, crumbs exact
  std::printf("  remaining at loss %.3f m, speed %.3f m/s, final x %.4f (stop %.4f), stopped at %.2f s\n",
              run.remaining_at_loss, run.speed_at_loss, run.final_x, stop_x, run.stopped_at);
  EXPECT_EQ(run.status_lost_first, Status::LostFollowingPath);
  EXPECT_GT(run.remaining_at_loss, 0.1) << "this case must have path left to follow";
  EXPECT_GT(run.remaining_at_loss, run.speed_at_loss * run.speed_at_loss / (2.0 * run.params.max_point_accel_mps2))
      << "... more than its braking distance";
  EXPECT_EQ(run.final_status, Status::LostStopped);
  EXPECT_NEAR(run.final_x, stop_x, 0.005) << "rests one follow distance behind the last seen position";
  EXPECT_LT(run.max_x_lost, stop_x + 0.005) << "never beyond the stop point (no extrapolation)";
  EXPECT_LT(run.max_abs_y_lost, 1e-6) << "stays on the remembered path";
  EXPECT_LE(run.max_accel_lost, run.params.max_point_accel_mps2 + kAccelTol) << "brakes within the limit";
  EXPECT_NEAR(run.final_speed, 0.0, 1e-9);
}

// Lost with the point already at the stop point and at speed: it brakes at max_point_accel_mps2, so it
// comes to rest v^2 / (2 a) beyond where it was (never past the newest crumb).
TEST(PathPlanner, LostAtSpeedBrakesWithinTheLimit)
{
  LossRun run;
  run.t_lost = 15.2;  // steady 0.5 m/s: the point rides the follow-distance cap
  run.go();
  const double a = run.params.max_point_accel_mps2;
  const double expect = run.x_at_loss + run.speed_at_loss * run.speed_at_loss / (2.0 * a);
  std::printf("  at loss x %.4f v %.3f -> final %.4f (braking %.4f), newest crumb %.4f\n", run.x_at_loss,
              run.speed_at_loss, run.final_x, expect, run.newest_crumb_x);
  EXPECT_GT(run.speed_at_loss, 0.4);
  EXPECT_NEAR(run.final_x, expect, 0.02) << "v^2/(2a) of braking (one cycle of rounding)";
  EXPECT_LT(run.max_x_lost, run.newest_crumb_x);
  EXPECT_LE(run.max_accel_lost, a + kAccelTol);
  EXPECT_EQ(run.final_status, Status::LostStopped);
}

// The memory limits: after lost_max_time_s (or lost_max_distance_m) the point brakes where it is.
TEST(PathPlanner, LostMemoryLimitsBrakeEarly)
{
  LossRun free_run;
  free_run.vmax = 0.2;
  free_run.t_lost = 12.3;
  free_run.params.catchup_gain_per_s = 0.0;  // as above: 0.2 m of path left at the loss
  free_run.go();
  LossRun timed = free_run;
  timed.params.lost_max_time_s = 0.2;
  timed.go();
  LossRun dist = free_run;
  dist.params.lost_max_distance_m = 0.02;
  dist.go();
  LossRun none = free_run;
  none.params.lost_max_time_s = 0.0;
  none.go();
  std::printf("  final x: free %.4f, 0.2 s %.4f (x at loss %.4f, v %.3f), 2 cm %.4f\n", free_run.final_x, timed.final_x,
              timed.x_at_loss, timed.speed_at_loss, dist.final_x);
  const double a = timed.params.max_point_accel_mps2;
  // from the position of the cycle before the loss: one cycle at speed, then 0.2 s (the limit is seen the
  // cycle after it passed: one more) or 2 cm, then braking
  const double v = timed.speed_at_loss, brake = v * v / (2.0 * a), cycle = v * kCycleDt;
  EXPECT_NEAR(timed.final_x, timed.x_at_loss + cycle + v * 0.2 + cycle + brake, 0.003);
  EXPECT_NEAR(dist.final_x, dist.x_at_loss + cycle + 0.02 + brake, 0.003);
  EXPECT_LT(timed.final_x, free_run.final_x - 0.02);
  EXPECT_LT(dist.final_x, free_run.final_x - 0.02);
  EXPECT_NE(none.status_lost_first, Status::LostFollowingPath) << "lost_max_time_s 0: no memory, the loss ignored";
  EXPECT_NE(none.status_before_back, Status::LostStopped);
  for (const LossRun* r : { &timed, &dist })
  {
    EXPECT_EQ(r->final_status, Status::LostStopped);
    EXPECT_LE(r->max_accel_lost, a + kAccelTol);
  }
  EXPECT_LE(timed.max_time_seen_lost, 20.0 + 1e-9);
}

// Re-acquired after 4 s: tracking again, the point's speed changes within the acceleration limit (no
// jump); a measurement 10 m off while lost is refused (the leader cannot be there) and the loss goes on.
TEST(PathPlanner, ReacquisitionResumesWithoutAJumpAndIsGatedByWhereTheLeaderCanBe)
{
  LossRun run;
  run.t_lost = 10.2;
  run.t_back = 14.2;
  run.far_crumb_at = 11.2;
  run.t_end = 40.0;
  run.go();
  std::printf("  before back %d, final %d, max accel after %.3f m/s^2, final x %.3f (leader %.3f)\n",
              static_cast<int>(run.status_before_back), static_cast<int>(run.final_status), run.max_accel_after,
              run.final_x, run.leader(run.t_end));
  EXPECT_EQ(run.far_result, Result::Refused);
  EXPECT_EQ(run.status_before_back, Status::LostStopped) << "the far crumb did not end the loss";
  EXPECT_EQ(run.final_status, Status::Tracking);
  EXPECT_LE(run.max_accel_after, run.params.max_point_accel_mps2 + kAccelTol) << "no jump in the desired speed";
  EXPECT_NEAR(run.leader(run.t_end) - run.final_x, run.params.follow_distance_m, 0.05)
      << "one follow distance behind again";
}

// The thesis's point (smooth_desired false) has no braking: it halts at the stop point, and what it
// publishes is its own speed (0 there), never beyond the newest crumb.
TEST(PathPlanner, LostWithTheThesisPointHaltsAtTheStopPoint)
{
  LossRun run;
  run.vmax = 0.2;
  run.t_lost = 12.3;
  run.params.smooth_desired = false;
  run.go();
  std::printf("  final x %.4f, newest crumb %.4f\n", run.final_x, run.newest_crumb_x);
  EXPECT_EQ(run.final_status, Status::LostStopped);
  EXPECT_EQ(run.final_speed, 0.0);
  EXPECT_LT(run.max_x_lost, run.newest_crumb_x);
  EXPECT_LT(run.max_abs_y_lost, 1e-6);
}

// Nothing to remember: lost while initializing (only the artificial fill) stops at once; idle ignores it.
TEST(PathPlanner, LostBeforeARealPathStopsAndIdleIgnoresIt)
{
  PathPlanner planner;
  planner.reset(0.0);
  planner.markLost(0.5);
  EXPECT_EQ(planner.status(), Status::Idle);
  EXPECT_FALSE(planner.lost());
  planner.addCrumb(1.0, Eigen::Vector2d(1.5, 0.0), Eigen::Vector2d::Zero(), 0.0);
  planner.propagate(1.0);
  planner.markLost(1.1);
  EXPECT_TRUE(planner.lost());
  const PathPlanner::Output out = planner.propagate(1.2);
  EXPECT_EQ(out.status, Status::LostStopped);
  EXPECT_EQ(out.speed, 0.0);
  planner.markLost(std::numeric_limits<double>::quiet_NaN());  // harmless
  EXPECT_TRUE(planner.lost());
}
