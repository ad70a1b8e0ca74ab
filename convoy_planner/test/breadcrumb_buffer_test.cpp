// gtest of the FIFO ring buffer and the forgetting rule of Sec 4.1.2 / Fig 4.3.
#include <gtest/gtest.h>

#include "convoy_planner/breadcrumb_buffer.h"

using convoy_planner::BreadcrumbBuffer;
using convoy_planner::Crumb;

namespace
{
Crumb at(double t, double x, double y = 0.0)
{
  Crumb c;
  c.t = t;
  c.p = Eigen::Vector2d(x, y);
  return c;
}
}  // namespace

TEST(BreadcrumbBuffer, FifoWrapsAndOverflowDropsOldest)
{
  BreadcrumbBuffer b(4);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_TRUE(b.push(at(i, i)));
  }
  EXPECT_EQ(b.size(), 4u);
  EXPECT_FALSE(b.push(at(4, 4))) << "full: overflow reported";
  EXPECT_EQ(b.size(), 4u);
  EXPECT_DOUBLE_EQ(b.oldest().t, 1.0);
  EXPECT_DOUBLE_EQ(b.newest().t, 4.0);
  EXPECT_EQ(b.oldestSlot(), 1u) << "the oldest index moved, nothing shifted";
  b.dropOldest(2);
  EXPECT_EQ(b.size(), 2u);
  EXPECT_EQ(b.oldestSlot(), 3u);
  EXPECT_TRUE(b.push(at(5, 5)));
  EXPECT_TRUE(b.push(at(6, 6)));  // wraps into slots 1 and 2
  for (std::size_t i = 0; i < b.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(b.at(i).t, 3.0 + i);
  }
  b.setCapacity(2);
  EXPECT_EQ(b.size(), 2u);
  EXPECT_DOUBLE_EQ(b.oldest().t, 5.0) << "capacity change keeps the newest";
}

TEST(BreadcrumbBuffer, ForgetsBeyondTheForgetDistanceBehindTheClosestCrumb)
{
  // crumbs every 0.1 m along x from 0 to 3; follower at x = 1.02 -> closest crumb x = 1.0;
  // d = 0.5: the first crumb farther than 0.5 behind it is x = 0.4 (0.6 away; 0.5 is not > 0.5
  // within round-off of 0.1 steps, so allow either 0.4 or 0.5 to be the first kept).
  BreadcrumbBuffer b(100);
  for (int i = 0; i <= 30; ++i)
  {
    b.push(at(i, 0.1 * i));
  }
  std::vector<Crumb> gone;
  const std::size_t k = b.forget(Eigen::Vector2d(1.02, 0.05), 0.5, 4, &gone);
  EXPECT_EQ(k, gone.size());
  EXPECT_GE(k, 4u);
  EXPECT_LE(k, 5u);
  const double oldest_x = b.oldest().p.x();
  EXPECT_LT(1.0 - oldest_x, 0.6 + 1e-9) << "keeps only what the forget distance allows";
  EXPECT_GT(1.0 - oldest_x, 0.5 - 1e-9);
  for (const Crumb& c : gone)
  {
    EXPECT_GT(1.0 - c.p.x(), 0.5) << "forgotten crumbs lie beyond d behind the closest crumb";
  }
  // again: nothing more to forget
  EXPECT_EQ(b.forget(Eigen::Vector2d(1.02, 0.05), 0.5, 4), 0u);
}

TEST(BreadcrumbBuffer, WalkingBackForgetsEvenCrumbsInsideTheDistance)
{
  // Fig 4.3: a crumb back inside d (the path loops) but older than the first one beyond d is forgotten
  BreadcrumbBuffer b(100);
  b.push(at(0, 0.9));  // old, close to the closest crumb again
  b.push(at(1, 0.0));  // beyond d
  b.push(at(2, 0.7));
  b.push(at(3, 1.0));  // closest to the follower
  b.push(at(4, 1.5));
  b.push(at(5, 2.0));
  const std::size_t k = b.forget(Eigen::Vector2d(1.0, 0.0), 0.5, 2);
  EXPECT_EQ(k, 1u);
  EXPECT_DOUBLE_EQ(b.oldest().t, 1.0);
}

TEST(BreadcrumbBuffer, ForgettingKeepsTheMinimumForAFit)
{
  BreadcrumbBuffer b(100);
  for (int i = 0; i < 10; ++i)
  {
    b.push(at(i, 1.0 * i));  // 1 m apart: everything before the closest is beyond d
  }
  b.forget(Eigen::Vector2d(9.0, 0.0), 0.5, 4);
  EXPECT_EQ(b.size(), 4u);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
