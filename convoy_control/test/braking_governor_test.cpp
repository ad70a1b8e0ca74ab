#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "convoy_control/braking_governor.h"

using convoy_control::GovernorParams;
using convoy_control::governedSpeed;

namespace
{
/// Distance covered from v until standing: v tau at constant speed, then braking at a.
double stoppingDistance(double v, const GovernorParams& p)
{
  return v * p.latency_s + v * v / (2.0 * p.decel_mps2);
}
}  // namespace

TEST(BrakingGovernor, StopsExactlyAtTheMinimumRangeBehindALeaderThatStopsDead)
{
  GovernorParams p;
  p.leader_decel_mps2 = std::numeric_limits<double>::infinity();
  for (double r : { 0.85, 1.0, 1.5, 3.0 })
  {
    const double v = governedSpeed(r, 0.4, p);
    EXPECT_NEAR(stoppingDistance(v, p), r - p.min_range_m, 1e-12) << r;
  }
}

TEST(BrakingGovernor, CreditsTheLeadersOwnStoppingDistance)
{
  GovernorParams p;
  const double r = 1.0, v_l = 0.4;
  const double v = governedSpeed(r, v_l, p);
  EXPECT_NEAR(stoppingDistance(v, p), r - p.min_range_m + v_l * v_l / (2.0 * p.leader_decel_mps2), 1e-12);
  EXPECT_GT(v, governedSpeed(r, 0.0, p));
  // the numbers of the defaults at the follow distance: 1 m behind a leader at 0.4 m/s
  EXPECT_NEAR(v, 0.3 * (std::sqrt(0.01 + 2.0 * 0.28 / 0.3) - 0.1), 1e-12);
}

TEST(BrakingGovernor, ZeroInsideTheMinimumRangeAndOnBadInput)
{
  GovernorParams p;
  EXPECT_EQ(governedSpeed(p.min_range_m, 0.0, p), 0.0);
  EXPECT_EQ(governedSpeed(0.3, 0.0, p), 0.0);
  EXPECT_EQ(governedSpeed(std::nan(""), 0.5, p), 0.0) << "no range: stop";
  EXPECT_EQ(governedSpeed(std::numeric_limits<double>::infinity(), 0.5, p), 0.0) << "no range: stop";
  // a leader speed that is NaN or negative earns no credit (never more than a standing leader)
  EXPECT_EQ(governedSpeed(1.2, std::nan(""), p), governedSpeed(1.2, 0.0, p));
  EXPECT_EQ(governedSpeed(1.2, -3.0, p), governedSpeed(1.2, 0.0, p));
  p.decel_mps2 = 0.0;
  EXPECT_EQ(governedSpeed(2.0, 0.0, p), 0.0) << "a base that cannot brake may not move";
}

TEST(BrakingGovernor, GrowsWithRangeAndShrinksWithLatency)
{
  GovernorParams p;
  double last = 0.0;
  for (double r = 0.8; r < 5.0; r += 0.1)
  {
    const double v = governedSpeed(r, 0.0, p);
    EXPECT_GE(v, last);
    last = v;
  }
  GovernorParams slow = p;
  slow.latency_s = 0.5;
  EXPECT_LT(governedSpeed(1.5, 0.0, slow), governedSpeed(1.5, 0.0, p));
}

TEST(BrakingLeader, StandsTheStopRangeBehindWhereTheBrakingLeaderWillStand)
{
  // a leader at v_l seen braking at b stands v_l^2 / (2 b) on: the follower's stopping distance at the
  // limit is exactly r - stop_range + v_l^2 / (2 b), whatever b (gentle or dead)
  GovernorParams p;
  for (double b : { 0.1, 0.25, 1.0, 20.0 })
    for (double r : { 1.05, 1.2, 2.0 })
    {
      const double v_l = 0.4;
      const double v = convoy_control::brakingLeaderSpeed(r, v_l, -b, p);
      EXPECT_NEAR(stoppingDistance(v, p), r - p.stop_range_m + v_l * v_l / (2.0 * b), 1e-12) << "b " << b << " r " << r;
    }
  // the numbers of the stop while catching up: range 1.075 m, leader 0.30 m/s braking at 0.25 m/s^2
  EXPECT_NEAR(convoy_control::brakingLeaderSpeed(1.075, 0.3, -0.25, p),
              0.3 * (std::sqrt(0.01 + 2.0 * (0.075 + 0.18) / 0.3) - 0.1), 1e-12);
  EXPECT_EQ(convoy_control::brakingLeaderSpeed(p.stop_range_m, 0.0, -0.25, p), 0.0) << "at the stop range: stand";
}

TEST(BrakingLeader, NoLimitUnlessTheLeaderIsSeenBraking)
{
  GovernorParams p;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(convoy_control::brakingLeaderSpeed(1.0, 0.4, 0.0, p), inf) << "cruising";
  EXPECT_EQ(convoy_control::brakingLeaderSpeed(1.0, 0.4, 0.2, p), inf) << "speeding up";
  EXPECT_EQ(convoy_control::brakingLeaderSpeed(1.0, 0.4, -0.9 * convoy_control::kMinLeaderBrakingMps2, p), inf)
      << "below the estimate's noise";
  EXPECT_EQ(convoy_control::brakingLeaderSpeed(1.0, 0.4, std::nan(""), p), inf) << "no estimate: the worst case alone";
  EXPECT_LT(convoy_control::brakingLeaderSpeed(1.0, 0.4, -convoy_control::kMinLeaderBrakingMps2, p), inf);
  EXPECT_EQ(convoy_control::brakingLeaderSpeed(std::nan(""), 0.4, -0.3, p), 0.0) << "no range while braking: stop";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
