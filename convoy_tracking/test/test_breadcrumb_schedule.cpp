// BreadcrumbSchedule: the first state at or after each grid point k / rate becomes a breadcrumb.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "convoy_tracking/breadcrumb_schedule.h"

using convoy_tracking::BreadcrumbSchedule;

namespace
{
constexpr std::int64_t kS = 1000000000LL;

/// Stamps (ns) of the frames of a camera at `hz` for `seconds`, and which of them were crumbs.
std::vector<std::int64_t> crumbsOf(BreadcrumbSchedule& s, double hz, double seconds)
{
  std::vector<std::int64_t> out;
  for (int k = 0; k <= static_cast<int>(seconds * hz); ++k)
  {
    const auto t = static_cast<std::int64_t>(std::llround(k * 1e9 / hz));
    if (s.due(t))
      out.push_back(t);
  }
  return out;
}
}  // namespace

TEST(BreadcrumbSchedule, OneCrumbPerSecondOnThe30HzFrameGrid)
{
  BreadcrumbSchedule s(1.0);
  const auto crumbs = crumbsOf(s, 30.0, 5.0);
  ASSERT_EQ(crumbs, (std::vector<std::int64_t>{ 1 * kS, 2 * kS, 3 * kS, 4 * kS, 5 * kS }))
      << "frame 30 k is exactly k s: each is the crumb of second k, none at t = 0";
}

TEST(BreadcrumbSchedule, FramesOffTheGridGiveTheFirstFrameAfterEachPoint)
{
  BreadcrumbSchedule s(1.0);
  // a 7 Hz camera: frames at k / 7 s; crumbs at the first frame at or after 1 s, 2 s, ...
  const auto crumbs = crumbsOf(s, 7.0, 3.0);
  ASSERT_EQ(crumbs.size(), 3u);
  EXPECT_EQ(crumbs[0], std::llround(7 * 1e9 / 7.0));
  EXPECT_EQ(crumbs[1], std::llround(14 * 1e9 / 7.0));
  EXPECT_EQ(crumbs[2], std::llround(21 * 1e9 / 7.0));
}

TEST(BreadcrumbSchedule, AGapInTheFramesGivesOneCrumbNotABurst)
{
  BreadcrumbSchedule s(1.0);
  EXPECT_TRUE(s.due(1 * kS));
  EXPECT_TRUE(s.due(5 * kS + 10)) << "the first frame after a 4 s silence is a crumb";
  EXPECT_FALSE(s.due(5 * kS + 20)) << "... and only that one: the next waits for 6 s";
  EXPECT_EQ(s.nextNs(), 6 * kS);
}

TEST(BreadcrumbSchedule, TimeGoingBackwardsRestartsTheGrid)
{
  BreadcrumbSchedule s(2.0);
  EXPECT_TRUE(s.due(10 * kS));
  EXPECT_FALSE(s.due(10 * kS + 1));
  // a bag replayed from the start: the grid restarts at the earlier stamp
  EXPECT_FALSE(s.due(kS / 4)) << "0.25 s is not a grid point of 2 Hz";
  EXPECT_TRUE(s.due(kS / 2));
}

TEST(BreadcrumbSchedule, ChangingTheRateKeepsGoingFromTheLastStamp)
{
  BreadcrumbSchedule s(1.0);
  EXPECT_TRUE(s.due(1 * kS));
  s.setRate(4.0);
  EXPECT_EQ(s.nextNs(), kS + kS / 4);
  EXPECT_FALSE(s.due(kS + kS / 8));
  EXPECT_TRUE(s.due(kS + kS / 4));
}

TEST(BreadcrumbSchedule, InvalidRatesAreRefused)
{
  EXPECT_THROW(BreadcrumbSchedule{ 0.0 }, std::invalid_argument);
  EXPECT_THROW(BreadcrumbSchedule{ -1.0 }, std::invalid_argument);
  EXPECT_THROW(BreadcrumbSchedule{ std::nan("") }, std::invalid_argument);
  BreadcrumbSchedule s(1.0);
  EXPECT_THROW(s.setRate(HUGE_VAL), std::invalid_argument);
  EXPECT_EQ(s.periodNs(), kS) << "a refused rate leaves the schedule as it was";
}

TEST(BreadcrumbSchedule, NegativeStampsAreNeverCrumbs)
{
  BreadcrumbSchedule s(1.0);
  EXPECT_FALSE(s.due(-5));
  EXPECT_TRUE(s.due(kS));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
