// VehiclePlant: commands take effect at their apply time, in order, whatever order they arrive in.
#include <gtest/gtest.h>

#include <cmath>

#include "convoy_sim/vehicle_plant.h"

using convoy_sim::DiffDriveParams;
using convoy_sim::Pose2D;
using convoy_sim::VehiclePlant;

namespace
{
DiffDriveParams kinematic()
{
  DiffDriveParams p;
  p.max_accel_mps2 = 0.0;  // unlimited: speed switches exactly at the apply time
  p.max_yaw_accel_dps2 = 0.0;
  p.cmd_timeout_s = 10.0;
  return p;
}
constexpr double kTol = 1e-9;  // m
}  // namespace

TEST(VehiclePlant, CommandTakesEffectAtItsApplyTime)
{
  VehiclePlant p("f", kinematic(), Pose2D{ 0.0, 0.0, 0.0 });
  ASSERT_TRUE(p.command(0.05, 1.0, 0.0));  // computed from a frame at 0, applied 50 ms later
  p.advanceTo(0.05);
  EXPECT_NEAR(p.base().truePose().x, 0.0, kTol) << "the base moved before the command's apply time";
  p.advanceTo(0.15);
  EXPECT_NEAR(p.base().truePose().x, 0.1, kTol) << "1 m/s for the 0.1 s after the apply time";
  EXPECT_DOUBLE_EQ(p.executing().v, 1.0);
}

TEST(VehiclePlant, QueuedCommandsApplyInTimeOrderEvenIfTheyArriveOutOfOrder)
{
  VehiclePlant p("f", kinematic(), Pose2D{});
  ASSERT_TRUE(p.command(0.2, 0.0, 0.0));
  ASSERT_TRUE(p.command(0.1, 1.0, 0.0));  // arrives second, applies first
  EXPECT_EQ(p.pending(), 2u);
  p.advanceTo(0.3);
  EXPECT_NEAR(p.base().truePose().x, 0.1, kTol) << "1 m/s from 0.1 s to 0.2 s, then stopped";
  EXPECT_EQ(p.pending(), 0u);
}

TEST(VehiclePlant, ALaterCommandForTheSameInstantReplacesTheEarlierOne)
{
  VehiclePlant p("f", kinematic(), Pose2D{});
  ASSERT_TRUE(p.command(0.1, 1.0, 0.0));
  ASSERT_TRUE(p.command(0.1, 0.5, 0.0));
  EXPECT_EQ(p.pending(), 1u);
  p.advanceTo(0.3);
  EXPECT_NEAR(p.base().truePose().x, 0.1, kTol) << "0.5 m/s for 0.2 s";
}

TEST(VehiclePlant, ACommandDueInThePastAppliesNow)
{
  VehiclePlant p("f", kinematic(), Pose2D{});
  p.advanceTo(1.0);
  ASSERT_TRUE(p.command(0.5, 1.0, 0.0));  // late: never rewrites what already happened
  p.advanceTo(1.5);
  EXPECT_NEAR(p.base().truePose().x, 0.5, kTol);
}

TEST(VehiclePlant, NonFiniteCommandsAreRefused)
{
  VehiclePlant p("f", kinematic(), Pose2D{});
  EXPECT_FALSE(p.command(0.1, NAN, 0.0));
  EXPECT_FALSE(p.command(0.1, 0.0, INFINITY));
  EXPECT_FALSE(p.command(NAN, 0.0, 0.0));
  EXPECT_EQ(p.pending(), 0u);
  p.advanceTo(1.0);
  EXPECT_NEAR(p.base().truePose().x, 0.0, kTol);
}

TEST(VehiclePlant, WatchdogStopsTheBaseWhenCommandsStop)
{
  DiffDriveParams d = kinematic();
  d.cmd_timeout_s = 0.2;
  VehiclePlant p("f", d, Pose2D{});
  ASSERT_TRUE(p.command(0.0, 1.0, 0.0));
  p.advanceTo(1.0);
  EXPECT_NEAR(p.base().truePose().x, 0.2, 1e-6) << "moves for the watchdog's 0.2 s only";
  EXPECT_DOUBLE_EQ(p.executing().v, 0.0);
}

TEST(VehiclePlant, SameInputsGiveTheSamePathBitForBit)
{
  auto run = [] {
    DiffDriveParams d;  // with acceleration limits and slip noise
    d.slip_noise = 0.01;
    d.seed = 42;
    VehiclePlant p("f", d, Pose2D{ 1.0, 2.0, 0.3 });
    for (int k = 0; k < 300; ++k)
    {
      p.command(k / 30.0 + 0.05, 0.3 + 0.1 * std::sin(k * 0.1), 0.2 * std::cos(k * 0.05));
      p.advanceTo((k + 1) / 30.0);
    }
    return p.base().truePose();
  };
  const Pose2D a = run(), b = run();
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.yaw, b.yaw);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
