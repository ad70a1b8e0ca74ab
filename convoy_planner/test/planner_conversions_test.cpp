// The planner's message conversions (planner_conversions.h) and input decisions (crumb_intake.h).
#include "convoy_planner/crumb_intake.h"
#include "convoy_planner/planner_conversions.h"

#include <gtest/gtest.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <limits>

using namespace convoy_planner;

namespace
{
const double kNan = std::numeric_limits<double>::quiet_NaN();

nav_msgs::Odometry odom(double x, double y, double yaw, const std::string& frame = "odom")
{
  nav_msgs::Odometry m;
  m.header.frame_id = frame;
  m.pose.pose.position.x = x;
  m.pose.pose.position.y = y;
  m.pose.pose.orientation.z = std::sin(0.5 * yaw);
  m.pose.pose.orientation.w = std::cos(0.5 * yaw);
  return m;
}

convoy_msgs::Breadcrumb crumb()
{
  convoy_msgs::Breadcrumb c;
  c.header.stamp = ros::Time(5, 0);
  c.header.frame_id = "base_link";
  c.valid = true;
  c.position.x = 2.0;
  c.position.y = 0.5;
  return c;
}
}  // namespace

TEST(PlannerConversions, Odometry)
{
  Eigen::Vector2d p(9, 9);
  double yaw = 9.0;
  ASSERT_EQ(fromMsg(odom(1.0, -2.0, 0.75), "odom", &p, &yaw), OdomCheck::Ok);
  EXPECT_EQ(p, Eigen::Vector2d(1.0, -2.0));
  EXPECT_NEAR(yaw, 0.75, 1e-12);
  ASSERT_EQ(fromMsg(odom(0, 0, -2.5, ""), "odom", &p, &yaw), OdomCheck::Ok) << "no frame: taken as odom";
  EXPECT_NEAR(yaw, -2.5, 1e-12);
}

TEST(PlannerConversions, OdometryYawAtGimbalLockIsWrapped)
{
  // yaw psi = 1 then pitch +90 deg: tf2::getYaw's gimbal-lock branch answers pi + psi (> pi)
  const double h = 0.5, c = std::cos(h), s = std::sin(h), r = std::sqrt(0.5);
  nav_msgs::Odometry m = odom(0, 0, 0);
  m.pose.pose.orientation.w = c * r;
  m.pose.pose.orientation.x = -s * r;
  m.pose.pose.orientation.y = c * r;
  m.pose.pose.orientation.z = s * r;
  ASSERT_GT(std::abs(tf2::getYaw(m.pose.pose.orientation)), M_PI) << "the case this test is about";
  Eigen::Vector2d p;
  double yaw = 0.0;
  ASSERT_EQ(fromMsg(m, "odom", &p, &yaw), OdomCheck::Ok);
  EXPECT_NEAR(yaw, 1.0 - M_PI, 1e-9);
}

TEST(PlannerConversions, OdometryRefused)
{
  Eigen::Vector2d p(9, 9);
  double yaw = 9.0;
  EXPECT_EQ(fromMsg(odom(kNan, 0, 0), "odom", &p, &yaw), OdomCheck::NonFinite);
  EXPECT_EQ(fromMsg(odom(0, std::numeric_limits<double>::infinity(), 0), "odom", &p, &yaw), OdomCheck::NonFinite);
  nav_msgs::Odometry bad_q = odom(0, 0, 0);
  bad_q.pose.pose.orientation.z = kNan;
  EXPECT_EQ(fromMsg(bad_q, "odom", &p, &yaw), OdomCheck::NonFinite);
  EXPECT_EQ(fromMsg(odom(0, 0, 0, "map"), "odom", &p, &yaw), OdomCheck::WrongFrame);
  EXPECT_EQ(p, Eigen::Vector2d(9, 9)) << "untouched";
  EXPECT_EQ(yaw, 9.0);
}

TEST(PlannerConversions, CrumbChecksInOrder)
{
  EXPECT_EQ(checkCrumb(crumb()), CrumbCheck::Ok);
  convoy_msgs::Breadcrumb c = crumb();
  c.valid = false;
  c.position.x = kNan;  // a lost crumb carries NaN: still "lost", not "non-finite"
  EXPECT_EQ(checkCrumb(c), CrumbCheck::Lost);
  c = crumb();
  c.position.y = kNan;
  EXPECT_EQ(checkCrumb(c), CrumbCheck::NonFiniteOrZeroStamp);
  c = crumb();
  c.header.stamp = ros::Time();
  c.header.frame_id.clear();
  EXPECT_EQ(checkCrumb(c), CrumbCheck::NonFiniteOrZeroStamp);
  c = crumb();
  c.header.frame_id.clear();
  EXPECT_EQ(checkCrumb(c), CrumbCheck::NoFrame);
}

TEST(PlannerConversions, YawQuaternion)
{
  const geometry_msgs::Quaternion q = yawToQuaternionMsg(M_PI / 2);
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.y, 0.0);
  EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-15);
  Eigen::Vector2d p;
  double yaw = 0.0;
  nav_msgs::Odometry m = odom(0, 0, 0);
  for (double a : { -3.0, -1.0, 0.0, 0.4, 3.1 })
  {
    m.pose.pose.orientation = yawToQuaternionMsg(a);
    ASSERT_EQ(fromMsg(m, "odom", &p, &yaw), OdomCheck::Ok);
    EXPECT_NEAR(yaw, a, 1e-12) << "round trip through tf2::getYaw";
  }
}

TEST(CrumbIntake, IdleHoldsStillAtTheFollower)
{
  PathPlanner::Output out;
  out.status = PathPlanner::Status::Idle;
  out.position = Eigen::Vector2d(5, 5);
  out.path_angle = 1.0;
  DesiredPose d = desiredPose(out, Eigen::Vector2d(-1, 2), 0.3);
  EXPECT_EQ(d.position, Eigen::Vector2d(-1, 2));
  EXPECT_EQ(d.path_angle, 0.3);
  for (auto s : { PathPlanner::Status::Initializing, PathPlanner::Status::Tracking, PathPlanner::Status::Stale,
                  PathPlanner::Status::LostFollowingPath, PathPlanner::Status::LostStopped })
  {
    out.status = s;
    EXPECT_FALSE(holdsStillAtFollower(s));
    d = desiredPose(out, Eigen::Vector2d(-1, 2), 0.3);
    EXPECT_EQ(d.position, Eigen::Vector2d(5, 5));
    EXPECT_EQ(d.path_angle, 1.0);
  }
  EXPECT_TRUE(holdsStillAtFollower(PathPlanner::Status::Idle));
}

TEST(CrumbIntake, OnlyTheFirstCrumbForgetsFromTheImagePose)
{
  EXPECT_TRUE(forgetsFromImagePose(PathPlanner::Status::Idle));
  for (auto s : { PathPlanner::Status::Initializing, PathPlanner::Status::Tracking, PathPlanner::Status::Stale,
                  PathPlanner::Status::LostFollowingPath, PathPlanner::Status::LostStopped })
    EXPECT_FALSE(forgetsFromImagePose(s));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
