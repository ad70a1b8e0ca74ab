// gtest of the spacing policy (issue 16): the desired gap of constant distance and time headway
// against their formulas, and the planner keeping that gap along the leader's path: a perfect
// follower on the published point, whose own speed feeds the time headway, settles h v farther
// behind a leader at constant speed than with constant distance and closes to d0 when the leader stops.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "convoy_planner/path_planner.h"
#include "convoy_planner/spacing_policy.h"

using convoy_planner::desiredGap;
using convoy_planner::parseSpacingPolicy;
using convoy_planner::PathPlanner;
using convoy_planner::PlannerParams;
using convoy_planner::SpacingPolicy;

namespace
{
constexpr double kCycleDt = 1.0 / 30.0;  // planner cycle and camera frame, s
constexpr double kCrumbPeriod = 1.0;     // Table 6.1: 1 Hz breadcrumbs, s
constexpr double kGapTolM = 0.01;        // the planner's gap against the policy's, m

TEST(SpacingPolicy, DesiredGapIsThePolicysFormula)
{
  EXPECT_DOUBLE_EQ(desiredGap(SpacingPolicy::ConstantDistance, 1.0, 2.0, 0.5), 1.0) << "constant: d0 whatever v";
  EXPECT_DOUBLE_EQ(desiredGap(SpacingPolicy::TimeHeadway, 1.0, 2.0, 0.5), 2.0) << "d0 + h v = 1 + 2 * 0.5";
  EXPECT_DOUBLE_EQ(desiredGap(SpacingPolicy::TimeHeadway, 0.8, 0.0, 0.5), 0.8) << "h = 0 is constant distance";
  EXPECT_DOUBLE_EQ(desiredGap(SpacingPolicy::TimeHeadway, 1.0, 2.0, -0.3), 1.0) << "reversing counts as standing";
  EXPECT_DOUBLE_EQ(desiredGap(SpacingPolicy::TimeHeadway, 1.0, 2.0, std::numeric_limits<double>::quiet_NaN()), 1.0)
      << "a non-finite speed never shortens the gap below d0";
}

TEST(SpacingPolicy, NamesParseAndBadOnesAreRefused)
{
  EXPECT_EQ(parseSpacingPolicy("constant_distance"), SpacingPolicy::ConstantDistance);
  EXPECT_EQ(parseSpacingPolicy("time_headway"), SpacingPolicy::TimeHeadway);
  EXPECT_STREQ(convoy_planner::spacingPolicyName(SpacingPolicy::TimeHeadway), "time_headway");
  try
  {
    parseSpacingPolicy("headway");
    FAIL() << "an unknown policy must throw";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("spacing"), std::string::npos) << e.what();
  }
  PlannerParams p;
  p.time_headway_s = -0.1;
  EXPECT_NE(p.validate().find("time_headway_s"), std::string::npos) << p.validate();
  p.time_headway_s = 11.0;
  EXPECT_NE(p.validate().find("time_headway_s"), std::string::npos) << p.validate();
}

/// Straight line along +x: the leader at `speed` from t_go, stopping at t_stop (braking at decel);
/// the planner sees its every-frame position and 1 Hz crumbs; a perfect follower sits on the
/// published point and reports the point's own speed as its odometry speed (or fed_speed).
struct LineRun
{
  PlannerParams params;
  double speed = 0.2, t_go = 5.0, t_stop = 1e9, decel = 0.25, t_end = 60.0;
  double fed_speed = std::numeric_limits<double>::quiet_NaN();  // feed this instead of the point's speed

  double leaderX(double t) const
  {
    if (t < t_go)
      return 1.5;
    const double cruise = std::min(t, t_stop) - t_go;
    double x = 1.5 + speed * cruise;
    if (t > t_stop)
    {
      const double tb = std::min(t - t_stop, speed / decel);
      x += speed * tb - 0.5 * decel * tb * tb;
    }
    return x;
  }

  // results: mean gap leader - desired over [t_from, t_to] and the last one
  double mean_gap = 0.0, final_gap = 0.0, final_follow = 0.0;
  void go(double t_from, double t_to)
  {
    PathPlanner planner(params);
    planner.reset(0.0);
    Eigen::Vector2d follower(0.0, 0.0);
    double next_crumb = kCrumbPeriod, sum = 0.0;
    int n = 0;
    for (int k = 0; k * kCycleDt <= t_end; ++k)
    {
      const double t = k * kCycleDt;
      const Eigen::Vector2d leader(leaderX(t), 0.0);
      if (t >= next_crumb - 1e-9)
      {
        next_crumb += kCrumbPeriod;
        planner.addCrumb(t, leader, follower, 0.0);
      }
      planner.observeLeader(t, leader);
      const PathPlanner::Output out = planner.propagate(t);
      follower = out.position;
      planner.observeFollowerSpeed(std::isfinite(fed_speed) ? fed_speed : out.speed);
      const double gap = leader.x() - out.position.x();
      if (t >= t_from && t <= t_to)
      {
        sum += gap;
        ++n;
      }
      final_gap = gap;
      final_follow = planner.followDistance();
    }
    mean_gap = sum / std::max(n, 1);
    std::printf("  %s h %.2f s: mean gap %.4f m, final gap %.4f m (policy %.4f m)\n",
                convoy_planner::spacingPolicyName(params.spacing), params.time_headway_s, mean_gap, final_gap,
                final_follow);
  }
};

TEST(SpacingPolicy, TimeHeadwayKeepsDZeroPlusHvBehindAConstantSpeedLeader)
{
  for (const double h : { 0.5, 1.0, 2.0 })
  {
    LineRun headway;
    headway.params.spacing = SpacingPolicy::TimeHeadway;
    headway.params.time_headway_s = h;
    headway.go(30.0, 60.0);
    EXPECT_NEAR(headway.mean_gap, headway.params.follow_distance_m + h * headway.speed, kGapTolM)
        << "h = " << h << " s: the gap along the path is d0 + h v";
  }
  LineRun constant;
  constant.go(30.0, 60.0);
  EXPECT_NEAR(constant.mean_gap, constant.params.follow_distance_m, kGapTolM) << "constant distance: d0";
}

TEST(SpacingPolicy, OnOdometryTheGapFollowsTheReportedSpeed)
{
  // headway_on_odometry: v is what the odometry reports, here a constant 0.5 m/s whatever the point does
  LineRun r;
  r.params.spacing = SpacingPolicy::TimeHeadway;
  r.params.time_headway_s = 1.0;
  r.params.headway_on_odometry = true;
  r.fed_speed = 0.5;
  r.go(30.0, 60.0);
  EXPECT_NEAR(r.mean_gap, r.params.follow_distance_m + 1.0 * 0.5, kGapTolM) << "d0 + h v_odometry";
  LineRun desired = r;
  desired.params.headway_on_odometry = false;  // the published point's own speed (0.2 m/s) instead
  desired.go(30.0, 60.0);
  EXPECT_NEAR(desired.mean_gap, r.params.follow_distance_m + 1.0 * desired.speed, kGapTolM) << "d0 + h v_point";
}

TEST(SpacingPolicy, ConstantDistanceIgnoresTheFollowersSpeed)
{
  LineRun fed;
  fed.fed_speed = 5.0;  // whatever the odometry says
  fed.go(30.0, 60.0);
  LineRun plain;
  plain.go(30.0, 60.0);
  EXPECT_DOUBLE_EQ(fed.mean_gap, plain.mean_gap) << "constant distance must not depend on the follower's speed";
  EXPECT_DOUBLE_EQ(fed.final_follow, plain.params.follow_distance_m);
}

TEST(SpacingPolicy, TimeHeadwayClosesToDZeroWhenTheLeaderStops)
{
  LineRun r;
  r.params.spacing = SpacingPolicy::TimeHeadway;
  r.params.time_headway_s = 1.0;
  r.speed = 0.3;
  r.t_stop = 30.0;
  r.t_end = 70.0;
  r.go(60.0, 70.0);
  EXPECT_NEAR(r.final_gap, r.params.follow_distance_m, kGapTolM) << "at rest the headway term vanishes: gap d0";
  EXPECT_GE(r.final_gap, r.params.follow_distance_m - kGapTolM) << "never inside d0 at rest";
}

TEST(SpacingPolicy, ALargerHeadwayOpensTheGapWithoutAJumpOfThePoint)
{
  // the follower's speed steps from 0 to 0.2 m/s in one frame (h v = 0.2 m): the published point
  // must not jump back (the controller would see a step): it moves at most by its acceleration limit
  PlannerParams p;
  p.spacing = SpacingPolicy::TimeHeadway;
  p.time_headway_s = 1.0;
  p.headway_on_odometry = true;  // a step of the odometry speed
  PathPlanner planner(p);
  planner.reset(0.0);
  double next_crumb = kCrumbPeriod, x_prev = std::numeric_limits<double>::quiet_NaN(), max_step = 0.0;
  const double v = 0.2;
  for (int k = 0; k * kCycleDt <= 40.0; ++k)
  {
    const double t = k * kCycleDt;
    const Eigen::Vector2d leader(1.5 + v * t, 0.0);
    if (t >= next_crumb - 1e-9)
    {
      next_crumb += kCrumbPeriod;
      planner.addCrumb(t, leader, Eigen::Vector2d(leader.x() - 1.0, 0.0), 0.0);
    }
    planner.observeLeader(t, leader);
    planner.observeFollowerSpeed(t < 20.0 ? 0.0 : v);
    const PathPlanner::Output out = planner.propagate(t);
    if (t > 15.0 && std::isfinite(x_prev))
      max_step = std::max(max_step, std::abs(out.position.x() - x_prev));
    x_prev = out.position.x();
  }
  // the point moves at most (v + catch-up) per frame forwards and never jumps backwards
  EXPECT_LT(max_step, 0.5 * kCycleDt) << "largest step of the published point per frame";
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
