// gtests of the differential-drive core against analytic answers.
#include <gtest/gtest.h>

#include <cmath>

#include "convoy_sim/diff_drive.h"

using convoy_sim::DiffDrive;
using convoy_sim::DiffDriveParams;
using convoy_sim::Pose2D;

namespace
{
constexpr double kPoseTol = 1e-9;  // m / rad: exact integration, only rounding left

DiffDriveParams kinematic()
{
  DiffDriveParams p;
  p.max_accel_mps2 = 0.0;  // unlimited
  p.max_yaw_accel_dps2 = 0.0;
  return p;
}

// Drives with the command refreshed every `period` s (so the watchdog never fires) until t_end.
void drive(DiffDrive& d, double t_end, double v, double w, double period = 0.1)
{
  for (double t = d.time(); t < t_end - 1e-12; t = std::min(t + period, t_end))
    d.setCommand(t, v, w);
  d.advance(t_end);
}
}  // namespace

TEST(DiffDrive, StraightLineUnlimitedAccel)
{
  DiffDrive d(kinematic(), Pose2D{ 1.0, 2.0, M_PI / 6 });
  d.start(0.0);
  drive(d, 4.0, 0.5, 0.0);
  EXPECT_NEAR(d.truePose().x, 1.0 + 2.0 * std::cos(M_PI / 6), kPoseTol);
  EXPECT_NEAR(d.truePose().y, 2.0 + 2.0 * std::sin(M_PI / 6), kPoseTol);
  EXPECT_NEAR(d.truePose().yaw, M_PI / 6, kPoseTol);
  EXPECT_NEAR(d.odomPose().x, 2.0, kPoseTol) << "odometry starts at the origin of its own frame";
  EXPECT_NEAR(d.odomPose().y, 0.0, kPoseTol);
}

TEST(DiffDrive, StraightLineWithAccelerationRamp)
{
  DiffDriveParams p;  // 0.3 m/s^2
  DiffDrive d(p);
  d.start(0.0);
  drive(d, 4.0, 0.6, 0.0);
  // 2 s ramp covers 0.5*0.3*4 = 0.6 m, then 2 s at 0.6 m/s
  EXPECT_NEAR(d.truePose().x, 0.6 + 1.2, 1e-9);
  EXPECT_NEAR(d.trueTwist().v, 0.6, 1e-12);
}

TEST(DiffDrive, CircleOfKnownRadius)
{
  const double v = 0.5, w = 0.25, radius = v / w;  // 2 m
  DiffDrive d(kinematic());
  d.start(0.0);
  const double lap = 2.0 * M_PI / w;
  double max_radius_error = 0.0;
  for (double t = 0.05; t <= lap + 1e-9; t += 0.05)
  {
    d.setCommand(t - 0.05, v, w);
    d.advance(t);
    // centre of a left turn from the origin heading +x is (0, R)
    max_radius_error = std::max(max_radius_error,
                                std::fabs(std::hypot(d.truePose().x, d.truePose().y - radius) - radius));
  }
  d.advance(lap);
  EXPECT_LT(max_radius_error, kPoseTol) << "truth path must be a circle of radius v/omega = " << radius;
  EXPECT_NEAR(d.truePose().x, 0.0, 1e-8) << "back at the start after one lap";
  EXPECT_NEAR(d.truePose().y, 0.0, 1e-8);
  EXPECT_NEAR(std::fabs(d.truePose().yaw), 0.0, 1e-8);
  // wheel rates: (v +- w b/2) / r
  EXPECT_NEAR(d.rightWheelRate(), (v + w * 0.165) / 0.0975, 1e-9);
  EXPECT_NEAR(d.leftWheelRate(), (v - w * 0.165) / 0.0975, 1e-9);
}

TEST(DiffDrive, WatchdogStopsAfterTimeout)
{
  DiffDrive d(kinematic());
  d.start(0.0);
  ASSERT_TRUE(d.setCommand(0.0, 0.4, 0.0));
  d.advance(0.19);
  EXPECT_NEAR(d.trueTwist().v, 0.4, 1e-12) << "still moving before the 0.2 s timeout";
  d.advance(5.0);
  EXPECT_EQ(d.trueTwist().v, 0.0);
  EXPECT_TRUE(d.watchdogExpired());
  EXPECT_NEAR(d.truePose().x, 0.4 * 0.2, 1e-12) << "stopped exactly 0.2 s after the command";
}

TEST(DiffDrive, WatchdogWithDecelerationRamp)
{
  DiffDriveParams p;
  DiffDrive d(p);
  d.start(0.0);
  drive(d, 2.0, 0.3, 0.0, 0.05);  // at 0.3 m/s after 1 s; last command at t = 1.95
  const double x0 = d.truePose().x;
  d.advance(10.0);
  // 0.2 s at 0.3 m/s, then decelerating at 0.3 m/s^2: 0.3^2 / (2 * 0.3) = 0.15 m
  EXPECT_NEAR(d.truePose().x - x0, 0.3 * (1.95 + 0.2 - 2.0) + 0.15, 1e-9);
}

TEST(DiffDrive, SpeedAndAccelerationLimits)
{
  DiffDriveParams p;
  DiffDrive d(p);
  d.start(0.0);
  d.setCommand(0.0, 5.0, 10.0);
  d.advance(0.1);
  EXPECT_NEAR(d.trueTwist().v, 0.3 * 0.1, 1e-12) << "acceleration limit 0.3 m/s^2";
  EXPECT_NEAR(d.trueTwist().omega, 100.0 * M_PI / 180.0 * 0.1, 1e-12) << "yaw acceleration limit 100 deg/s^2";
  drive(d, 10.0, 5.0, 10.0);
  EXPECT_NEAR(d.trueTwist().v, 1.2, 1e-12) << "speed limit 1.2 m/s";
  EXPECT_NEAR(d.trueTwist().omega, 300.0 * M_PI / 180.0, 1e-12) << "yaw rate limit 300 deg/s";
  drive(d, 20.0, -5.0, -10.0);
  EXPECT_NEAR(d.trueTwist().v, -1.2, 1e-12);
  EXPECT_NEAR(d.trueTwist().omega, -300.0 * M_PI / 180.0, 1e-12);
}

TEST(DiffDrive, CommandsBeyondTheLimitsAreCountedAndTheLimitsHold)
{
  DiffDriveParams p;
  DiffDrive d(p);
  d.start(0.0);
  EXPECT_TRUE(d.setCommand(0.0, p.max_speed_mps, -p.maxYawRate()));
  EXPECT_EQ(d.clippedCommands(), 0u) << "at the limits is within them";
  EXPECT_TRUE(d.setCommand(0.0, 100.0, 0.0));  // issue 14: 100 m/s reached the base without a word
  EXPECT_TRUE(d.setCommand(0.0, 0.0, -2.0 * p.maxYawRate()));
  EXPECT_EQ(d.clippedCommands(), 2u);
  EXPECT_TRUE(d.setCommand(0.0, 100.0, 0.0));
  drive(d, 20.0, 100.0, 0.0);
  EXPECT_NEAR(d.trueTwist().v, p.max_speed_mps, 1e-12) << "the speed limit holds";
  EXPECT_GT(d.clippedCommands(), 3u);
  EXPECT_FALSE(d.setCommand(20.0, std::nan(""), 0.0));
}

TEST(DiffDrive, NonFiniteCommandsRejected)
{
  DiffDrive d(kinematic());
  d.start(0.0);
  ASSERT_TRUE(d.setCommand(0.0, 0.2, 0.0));
  EXPECT_FALSE(d.setCommand(0.1, std::nan(""), 0.0));
  EXPECT_FALSE(d.setCommand(0.15, 0.1, INFINITY));
  d.advance(1.0);
  EXPECT_NEAR(d.truePose().x, 0.2 * 0.2, 1e-12) << "rejected commands neither move the base nor feed the watchdog";
  EXPECT_TRUE(std::isfinite(d.truePose().yaw));
  EXPECT_FALSE(d.advance(0.5)) << "time going backwards is refused";
  EXPECT_FALSE(d.setCommand(0.5, 0.1, 0.0));
  EXPECT_NEAR(d.time(), 1.0, 1e-12);
}

TEST(DiffDrive, NoEncoderErrorOdometryEqualsTruthInStartFrame)
{
  DiffDriveParams p;
  const Pose2D start{ -1.0, 0.5, 1.0 };
  DiffDrive d(p, start);
  d.start(0.0);
  drive(d, 10.0, 0.4, 0.3);
  drive(d, 20.0, 0.2, -0.6);
  const double c = std::cos(start.yaw), s = std::sin(start.yaw);
  const double dx = d.truePose().x - start.x, dy = d.truePose().y - start.y;
  EXPECT_NEAR(d.odomPose().x, c * dx + s * dy, 1e-9);
  EXPECT_NEAR(d.odomPose().y, -s * dx + c * dy, 1e-9);
  EXPECT_NEAR(convoy_sim::wrapAngle(d.odomPose().yaw - (d.truePose().yaw - start.yaw)), 0.0, 1e-9);
}

TEST(DiffDrive, WheelRadiusErrorGivesAnalyticCurvatureError)
{
  DiffDriveParams p = kinematic();
  p.wheel_radius_error_right = 0.01;  // odometry thinks the right wheel is 1 % bigger
  DiffDrive d(p);
  d.start(0.0);
  drive(d, 5.0, 0.2, 0.0);  // truth: 1 m straight
  ASSERT_NEAR(d.truePose().x, 1.0, 1e-12);
  ASSERT_NEAR(d.truePose().y, 0.0, 1e-12);
  // odometry: right travel 1.01 d, left d -> heading 0.01 d / b over 1.005 d of arc
  const double b = p.axle_track_m;
  const double heading = 0.01 / b;
  const double arc = 1.005;
  EXPECT_NEAR(d.odomPose().yaw, heading, 1e-9);
  EXPECT_NEAR(d.odomPose().x, arc / heading * std::sin(heading), 1e-9);
  EXPECT_NEAR(d.odomPose().y, arc / heading * (1.0 - std::cos(heading)), 1e-9);
  EXPECT_NEAR(d.odomTwist().omega * b / 0.01, d.trueTwist().v, 1e-9) << "odometric yaw rate 0.01 v / b";
}

TEST(DiffDrive, SlipNoiseIsSeededAndDrifts)
{
  DiffDriveParams p;
  p.slip_noise = 0.01;
  p.seed = 7;
  DiffDrive a(p), b(p);
  p.seed = 8;
  DiffDrive c(p);
  for (DiffDrive* d : { &a, &b, &c })
  {
    d->start(0.0);
    drive(*d, 30.0, 0.3, 0.1);
  }
  EXPECT_EQ(a.odomPose().x, b.odomPose().x) << "same seed, same odometry";
  EXPECT_EQ(a.odomPose().yaw, b.odomPose().yaw);
  EXPECT_NE(a.odomPose().x, c.odomPose().x) << "another seed, another odometry";
  EXPECT_EQ(a.truePose().x, c.truePose().x) << "slip noise affects odometry, not the truth";
  const double drift = std::hypot(a.odomPose().x - a.truePose().x, a.odomPose().y - a.truePose().y);
  EXPECT_GT(drift, 1e-4) << "odometry must drift from truth with slip noise";
  EXPECT_LT(drift, 0.5) << "but not absurdly for 1 % noise over 9 m";
}

TEST(DiffDrive, TickQuantisation)
{
  DiffDriveParams p = kinematic();
  p.encoder_ticks_per_m = 128000.0;  // ~128 ticks/mm
  DiffDrive d(p);
  d.start(0.0);
  drive(d, 5.0, 0.2, 0.0);
  EXPECT_NEAR(d.odomPose().x, 1.0, 1.0 / 128000.0 + 1e-9) << "quantised to one tick";
  p.encoder_ticks_per_m = 10.0;  // 10 cm ticks: 1 m -> 10 ticks exactly or 9
  DiffDrive coarse(p);
  coarse.start(0.0);
  drive(coarse, 4.75, 0.2, 0.0);  // 0.95 m
  EXPECT_NEAR(coarse.odomPose().x, 0.9, 1e-9);
}

TEST(DiffDrive, DisabledMotorsDoNotMove)
{
  DiffDrive d(kinematic());
  d.setEnabled(false);
  d.start(0.0);
  drive(d, 1.0, 0.5, 0.5);
  EXPECT_EQ(d.truePose().x, 0.0);
  d.setEnabled(true);
  drive(d, 2.0, 0.5, 0.0);
  EXPECT_NEAR(d.truePose().x, 0.5, 1e-12);
}

TEST(DiffDriveParams, ValidateNamesParameterAndRange)
{
  DiffDriveParams p;
  EXPECT_NO_THROW(p.validate());
  p.axle_track_m = -0.1;
  try
  {
    p.validate();
    FAIL() << "negative axle track accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("axle_track_m = -0.1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
  }
  p = DiffDriveParams();
  p.slip_noise = std::nan("");
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = DiffDriveParams();
  p.cmd_timeout_s = 0.0;
  EXPECT_THROW(DiffDrive d(p), std::invalid_argument);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
