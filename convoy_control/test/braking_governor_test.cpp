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

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
