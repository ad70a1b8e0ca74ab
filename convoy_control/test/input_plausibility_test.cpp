// gtest of the controller's input plausibility gates and the braking step (input_plausibility.h),
// against the limits' own algebra.
#include "convoy_control/input_plausibility.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace convoy_control;

namespace
{
constexpr double kTol = 1e-12;

DesiredPoint point(double t, double x, double y, double speed = 0.3)
{
  DesiredPoint d;
  d.stamp_s = t;
  d.x = x;
  d.y = y;
  d.speed = speed;
  return d;
}
}  // namespace

TEST(PlausibilityParams, DefaultsValidAndValidateNamesTheField)
{
  PlausibilityParams p;
  EXPECT_EQ(p.validate(), "");
  p.desired_jump_m = -1.0;
  p.max_odom_age_s = std::nan("");
  const std::string msg = p.validate();
  EXPECT_NE(msg.find("desired_jump_m = -1 m: allowed (0, inf) m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("max_odom_age_s = nan"), std::string::npos) << msg;
}

TEST(DesiredStateGate, TheIssuesAbsurdStateIsRefusedWithTheFieldNamed)
{
  // issue 14: x = 1e6, speed 50 m/s, path angle 3 rad
  DesiredStateGate gate;
  const Pose2D follower;
  DesiredPoint d = point(1.0, 1e6, 0.0, 50.0);
  d.path_angle = 3.0;
  Verdict v = gate.check(d, true, &follower);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.reason.find("speed = 50 m/s"), std::string::npos) << v.reason;
  d.speed = 0.3;
  v = gate.check(d, true, &follower);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.reason.find("distance of (x, y) from the follower = 1e+06 m"), std::string::npos) << v.reason;
  EXPECT_EQ(gate.refused(), 2u);
}

TEST(DesiredStateGate, LimitsAreInclusiveAtTheirValue)
{
  const PlausibilityParams p;
  DesiredStateGate gate(p);
  const Pose2D follower;
  EXPECT_TRUE(gate.check(point(0.0, p.max_desired_distance_m, 0.0, -p.max_desired_speed_mps), false, &follower).ok);
  EXPECT_FALSE(gate.check(point(0.0, p.max_desired_distance_m * (1 + 1e-9), 0.0), false, &follower).ok);
  EXPECT_FALSE(gate.check(point(0.0, 1.0, 0.0, p.max_desired_speed_mps * (1 + 1e-9)), false, &follower).ok);
  DesiredPoint d = point(0.0, 1.0, 0.0);
  d.path_angle_rate = -p.max_desired_path_angle_rate_radps;
  EXPECT_TRUE(gate.check(d, false, &follower).ok);
  d.path_angle_rate *= 1.0 + 1e-9;
  EXPECT_FALSE(gate.check(d, false, &follower).ok);
  d.path_angle_rate = 0.0;
  d.path_angle = -M_PI;
  EXPECT_TRUE(gate.check(d, false, &follower).ok);
  d.path_angle = 3.2;
  EXPECT_FALSE(gate.check(d, false, &follower).ok) << "an unwrapped path angle is not the planner's";
  EXPECT_TRUE(gate.check(point(0.0, 1e6, 0.0), false, nullptr).ok) << "no pose yet: no distance check";
  EXPECT_FALSE(gate.check(point(std::nan(""), 1.0, 0.0), false, &follower).ok) << "a NaN stamp";
  EXPECT_FALSE(gate.check(point(0.0, 1.0, 0.0, std::nan("")), false, &follower).ok) << "a NaN speed";
}

TEST(DesiredStateGate, JumpAllowanceGrowsWithElapsedTimeSoRefusalEnds)
{
  const PlausibilityParams p;
  DesiredStateGate gate(p);
  ASSERT_TRUE(gate.check(point(10.0, 0.0, 0.0), true, nullptr).ok);
  // 0.1 s later the point may have moved max_desired_speed * 0.1 + desired_jump = 0.7 m
  const double allowed = p.max_desired_speed_mps * 0.1 + p.desired_jump_m;
  EXPECT_TRUE(gate.check(point(10.1, 0.0, allowed * (1 - 1e-9)), true, nullptr).ok);
  // the reference moved with it; 3 m away 0.1 s later is refused ...
  const Verdict v = gate.check(point(10.2, 0.0, allowed + 3.0), true, nullptr);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.reason.find("jump of (x, y)"), std::string::npos) << v.reason;
  // ... and accepted once the elapsed time allows it (from the last accepted state at 10.1 s)
  const double t_ok = 10.1 + (3.0 - p.desired_jump_m) / p.max_desired_speed_mps + 1e-6;
  EXPECT_FALSE(gate.check(point(t_ok - 2e-6, 0.0, allowed + 3.0), true, nullptr).ok);
  EXPECT_TRUE(gate.check(point(t_ok, 0.0, allowed + 3.0), true, nullptr).ok);
  EXPECT_EQ(gate.refused(), 2u);
}

TEST(DesiredStateGate, NoJumpCheckBeforeThePlannerHasAPath)
{
  DesiredStateGate gate;
  ASSERT_TRUE(gate.check(point(0.0, 0.0, 0.0), false, nullptr).ok);  // IDLE: the point is a placeholder
  EXPECT_TRUE(gate.check(point(0.0, 4.0, 0.0), true, nullptr).ok) << "the first point of a path may be anywhere";
  EXPECT_FALSE(gate.check(point(0.0, 0.0, 0.0), true, nullptr).ok) << "from then on it moves continuously";
  gate.reset();
  EXPECT_TRUE(gate.check(point(0.0, 0.0, 0.0), true, nullptr).ok) << "reset forgets the reference";
}

TEST(OdometryGate, OldAndFutureStampsAreRefused)
{
  const PlausibilityParams p;
  OdometryGate gate(p);
  const Pose2D pose;
  Verdict v = gate.check(100.0 - 30.0, 100.0, pose);  // issue 14: stamped 30 s in the past
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.reason.find("age of header.stamp = 30 s"), std::string::npos) << v.reason;
  EXPECT_FALSE(gate.check(100.0 + 2 * p.max_odom_age_s, 100.0, pose).ok) << "from the future";
  EXPECT_TRUE(gate.check(100.0 - p.max_odom_age_s, 100.0, pose).ok);
  EXPECT_TRUE(gate.check(50.0, std::nan(""), pose).ok) << "NaN now: no age check (input cycles)";
  EXPECT_FALSE(gate.check(std::nan(""), std::nan(""), pose).ok) << "a NaN stamp";
  EXPECT_FALSE(gate.check(50.0, std::nan(""), Pose2D{ 0.0, std::nan(""), 0.0 }).ok) << "a NaN pose";
  EXPECT_TRUE(gate.check(50.0, std::nan(""), pose).ok) << "a refused NaN is not the next reference";
  EXPECT_EQ(gate.refused(), 4u);
}

TEST(OdometryGate, JumpsInPositionAndYawAreRefusedUntilTimeAllowsThem)
{
  const PlausibilityParams p;
  OdometryGate gate(p);
  const double nan = std::nan("");
  ASSERT_TRUE(gate.check(1.0, nan, Pose2D{ 0.0, 0.0, 3.0 }).ok);
  // 0.1 s later: within max_odom_speed * 0.1 + odom_jump of the last pose
  const double allowed = p.max_odom_speed_mps * 0.1 + p.odom_jump_m;
  EXPECT_TRUE(gate.check(1.1, nan, Pose2D{ allowed * (1 - 1e-9), 0.0, 3.0 }).ok);
  Verdict v = gate.check(1.2, nan, Pose2D{ 5.0, 0.0, 3.0 });
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.reason.find("position jump"), std::string::npos) << v.reason;
  // the yaw across +-pi is a small turn, not a jump
  EXPECT_TRUE(gate.check(1.2, nan, Pose2D{ allowed, 0.0, -3.1 }).ok);
  v = gate.check(1.2, nan, Pose2D{ allowed, 0.0, -3.1 + p.odom_yaw_jump_rad * 1.5 });
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.reason.find("yaw jump"), std::string::npos) << v.reason;
  // a real reset of the base's odometry is accepted once enough time has passed
  const double t_ok = 1.2 + (5.0 - allowed - p.odom_jump_m) / p.max_odom_speed_mps + 1e-6;
  EXPECT_TRUE(gate.check(t_ok, nan, Pose2D{ 5.0, 0.0, -3.1 }).ok);
}

TEST(BrakeStep, DeceleratesAtTheLimitOfTheSlowerComponentAndKeepsTheArc)
{
  CommandLimits l;
  l.max_accel_mps2 = 0.3;
  l.max_angular_accel_radps2 = 1.7;
  double v = 0.6, w = 0.2, dt = 0.1;
  // v needs 2 s to stop at 0.3 m/s^2, omega 0.12 s: v sets the pace, omega follows on the arc
  brakeStep(&v, &w, dt, l);
  EXPECT_NEAR(v, 0.6 - 0.3 * dt, kTol);
  EXPECT_NEAR(w / v, 0.2 / 0.6, kTol) << "curvature kept";
  double v2 = 0.05, w2 = 1.0;
  brakeStep(&v2, &w2, dt, l);  // now omega takes longer (1.0 / 1.7 s)
  EXPECT_NEAR(w2, 1.0 - 1.7 * dt, kTol);
  EXPECT_NEAR(w2 / v2, 1.0 / 0.05, 1e-9);
  int steps = 0;
  while ((v != 0.0 || w != 0.0) && steps < 1000)
  {
    const double before = v;
    brakeStep(&v, &w, dt, l);
    EXPECT_LE(before - v, 0.3 * dt + kTol);
    ++steps;
  }
  EXPECT_EQ(v, 0.0);
  EXPECT_EQ(w, 0.0);
  EXPECT_GE(steps, 19) << "0.57 m/s at 0.3 m/s^2 in steps of 0.1 s: 1.9 s";
  EXPECT_LE(steps, 20) << "0.57 m/s at 0.3 m/s^2 in steps of 0.1 s: 1.9 s (+ one step of rounding)";
  double vn = std::nan(""), wn = 0.1;
  brakeStep(&vn, &wn, dt, l);
  EXPECT_EQ(vn, 0.0);
  EXPECT_EQ(wn, 0.0);
  double vr = -0.2, wr = 0.0;
  brakeStep(&vr, &wr, dt, l);
  EXPECT_NEAR(vr, -0.2 + 0.3 * dt, kTol) << "reverse brakes towards zero too";
  double vh = 0.4, wh = 0.0;
  brakeStep(&vh, &wh, 0.0, l);
  EXPECT_EQ(vh, 0.4) << "no elapsed time: no change";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
