// The controller's message -> core conversions (controller_conversions.h) against hand-made messages.
#include "convoy_control/controller_conversions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace convoy_control;

namespace
{
const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

convoy_msgs::DesiredState desired()
{
  convoy_msgs::DesiredState m;
  m.header.stamp = ros::Time(12, 500000000);
  m.x = 1.5;
  m.y = -0.25;
  m.path_angle = 0.3;
  m.speed = 0.4;
  m.path_angle_rate = -0.05;
  m.leader_speed = 0.6;
  m.leader_accel = -0.25;
  m.status = convoy_msgs::DesiredState::STATUS_TRACKING;
  return m;
}

nav_msgs::Odometry odom(double x, double y, double qx, double qy, double qz, double qw)
{
  nav_msgs::Odometry m;
  m.pose.pose.position.x = x;
  m.pose.pose.position.y = y;
  m.pose.pose.orientation.x = qx;
  m.pose.pose.orientation.y = qy;
  m.pose.pose.orientation.z = qz;
  m.pose.pose.orientation.w = qw;
  return m;
}
}  // namespace

// The one place the message's STATUS_* constants and the shared enum are checked against each other.
TEST(ControllerConversions, StatusMappingIsTheMessagesConstants)
{
  using M = convoy_msgs::DesiredState;
  EXPECT_EQ(plannerStatusFromMsg(M::STATUS_IDLE), PlannerStatus::Idle);
  EXPECT_EQ(plannerStatusFromMsg(M::STATUS_INITIALIZING), PlannerStatus::Initializing);
  EXPECT_EQ(plannerStatusFromMsg(M::STATUS_TRACKING), PlannerStatus::Tracking);
  EXPECT_EQ(plannerStatusFromMsg(M::STATUS_STALE), PlannerStatus::Stale);
  EXPECT_EQ(plannerStatusFromMsg(M::STATUS_LOST_FOLLOWING_PATH), PlannerStatus::LostFollowingPath);
  EXPECT_EQ(plannerStatusFromMsg(M::STATUS_LOST_STOPPED), PlannerStatus::LostStopped);
  // and back: the planner publishes static_cast<uint8_t>(status)
  EXPECT_EQ(static_cast<std::uint8_t>(PlannerStatus::Idle), M::STATUS_IDLE);
  EXPECT_EQ(static_cast<std::uint8_t>(PlannerStatus::Initializing), M::STATUS_INITIALIZING);
  EXPECT_EQ(static_cast<std::uint8_t>(PlannerStatus::Tracking), M::STATUS_TRACKING);
  EXPECT_EQ(static_cast<std::uint8_t>(PlannerStatus::Stale), M::STATUS_STALE);
  EXPECT_EQ(static_cast<std::uint8_t>(PlannerStatus::LostFollowingPath), M::STATUS_LOST_FOLLOWING_PATH);
  EXPECT_EQ(static_cast<std::uint8_t>(PlannerStatus::LostStopped), M::STATUS_LOST_STOPPED);
  EXPECT_EQ(convoy_common::kPlannerStatusMax, M::STATUS_LOST_STOPPED) << "a new status needs a new enumerator";
}

TEST(ControllerConversions, DesiredStateFields)
{
  const DesiredConversion c = fromMsg(desired(), 99.0);
  ASSERT_TRUE(c.non_finite_field.empty());
  EXPECT_DOUBLE_EQ(c.point.stamp_s, 12.5);
  EXPECT_EQ(c.point.x, 1.5);
  EXPECT_EQ(c.point.y, -0.25);
  EXPECT_EQ(c.point.path_angle, 0.3);
  EXPECT_EQ(c.point.speed, 0.4);
  EXPECT_EQ(c.point.path_angle_rate, -0.05);
  EXPECT_EQ(c.leader_speed_mps, 0.6);
  EXPECT_EQ(c.leader_accel_mps2, -0.25);
  EXPECT_EQ(c.status, PlannerStatus::Tracking);
  EXPECT_TRUE(c.has_path);
}

TEST(ControllerConversions, ZeroStampIsNow)
{
  convoy_msgs::DesiredState m = desired();
  m.header.stamp = ros::Time();
  EXPECT_EQ(fromMsg(m, 42.25).point.stamp_s, 42.25);
}

TEST(ControllerConversions, FirstNonFiniteFieldIsNamed)
{
  convoy_msgs::DesiredState m = desired();
  m.speed = kNan;
  m.path_angle_rate = kInf;
  EXPECT_EQ(fromMsg(m, 0.0).non_finite_field, "speed");
  m = desired();
  m.x = -kInf;
  m.y = kNan;
  EXPECT_EQ(fromMsg(m, 0.0).non_finite_field, "x");
  m = desired();
  m.y = kNan;
  EXPECT_EQ(fromMsg(m, 0.0).non_finite_field, "y");
  m = desired();
  m.path_angle = kNan;
  EXPECT_EQ(fromMsg(m, 0.0).non_finite_field, "path_angle");
  m = desired();
  m.path_angle_rate = kNan;
  EXPECT_EQ(fromMsg(m, 0.0).non_finite_field, "path_angle_rate");
  m = desired();
  m.leader_speed = kNan;  // not a reason to refuse: the governor's input falls back to a standing leader
  m.leader_accel = kNan;  // nor this: a leader not known to brake
  const DesiredConversion c = fromMsg(m, 0.0);
  EXPECT_TRUE(c.non_finite_field.empty());
  EXPECT_EQ(c.leader_speed_mps, 0.0);
  EXPECT_EQ(c.leader_accel_mps2, 0.0);
}

TEST(ControllerConversions, UnknownStatusIsIdleButHasAPath)
{
  convoy_msgs::DesiredState m = desired();
  m.status = 6;
  DesiredConversion c = fromMsg(m, 0.0);
  EXPECT_EQ(c.status, PlannerStatus::Idle);
  EXPECT_TRUE(c.has_path) << "only STATUS_IDLE says no path (the gate's rule)";
  m.status = convoy_msgs::DesiredState::STATUS_IDLE;
  c = fromMsg(m, 0.0);
  EXPECT_EQ(c.status, PlannerStatus::Idle);
  EXPECT_FALSE(c.has_path);
}

TEST(ControllerConversions, OdometryYaw)
{
  Pose2D p;
  // yaw 2.0 about z
  ASSERT_TRUE(fromMsg(odom(3.0, -4.0, 0, 0, std::sin(1.0), std::cos(1.0)), &p));
  EXPECT_EQ(p.x, 3.0);
  EXPECT_EQ(p.y, -4.0);
  EXPECT_NEAR(p.yaw, 2.0, 1e-12);
  // a half turn: yaw pi
  ASSERT_TRUE(fromMsg(odom(0, 0, 0, 0, 1, 0), &p));
  EXPECT_NEAR(std::fabs(p.yaw), M_PI, 1e-12);
}

TEST(ControllerConversions, OdometryRefused)
{
  Pose2D p{ 7.0, 8.0, 0.5 };
  EXPECT_FALSE(fromMsg(odom(kNan, 0, 0, 0, 0, 1), &p));
  EXPECT_FALSE(fromMsg(odom(0, kInf, 0, 0, 0, 1), &p));
  EXPECT_FALSE(fromMsg(odom(0, 0, 0, 0, 0, 0), &p)) << "an all-zero quaternion is no rotation";
  EXPECT_FALSE(fromMsg(odom(0, 0, 0, 0, kNan, 1), &p));
  EXPECT_FALSE(fromMsg(odom(0, 0, 1e200, 0, 0, 1), &p)) << "norm overflows";
  EXPECT_EQ(p.x, 7.0) << "untouched";
  EXPECT_EQ(p.yaw, 0.5);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
