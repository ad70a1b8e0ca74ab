// convoy_common against analytic answers.
#include "convoy_common/angles.h"
#include "convoy_common/geometry.h"
#include "convoy_common/planner_status.h"
#include "convoy_common/pose2d.h"
#include "convoy_common/unicycle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace convoy_common;

namespace
{
constexpr double kTight = 1e-12;
}

TEST(Angles, WrapsToMinusPiExclusivePiInclusive)
{
  EXPECT_NEAR(wrapAngle(0.3), 0.3, kTight);
  EXPECT_NEAR(wrapAngle(M_PI), M_PI, kTight);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, kTight) << "(-pi, pi]: -pi maps to +pi";
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, kTight);
  EXPECT_NEAR(wrapAngle(-3 * M_PI / 2), M_PI / 2, kTight);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * M_PI, kTight);
  EXPECT_NEAR(wrapAngle(2 * M_PI * 1000 + 0.25), 0.25, 1e-9);
  for (int i = -50; i <= 50; ++i)
  {
    const double a = 0.37 * i;
    const double w = wrapAngle(a);
    EXPECT_GT(w, -M_PI);
    EXPECT_LE(w, M_PI);
    EXPECT_NEAR(std::remainder(a - w, 2 * M_PI), 0.0, 1e-12) << a;  // same angle
  }
}

TEST(Angles, NonFiniteStaysNonFinite)
{
  EXPECT_TRUE(std::isnan(wrapAngle(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(wrapAngle(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
  EXPECT_EQ(wrapAngle(-std::numeric_limits<double>::infinity()), -std::numeric_limits<double>::infinity());
}

TEST(Pose2D, YawQuaternionRoundTrip)
{
  for (double yaw : { 0.0, 0.5, -0.5, M_PI / 2, -M_PI / 2, 3.0, -3.0, M_PI })
  {
    const Quaternion q = yawToQuaternion(yaw);
    EXPECT_NEAR(q.x, 0.0, kTight);
    EXPECT_NEAR(q.y, 0.0, kTight);
    EXPECT_NEAR(q.z * q.z + q.w * q.w, 1.0, kTight);
    EXPECT_NEAR(wrapAngle(quaternionToYaw(q) - yaw), 0.0, 1e-12) << yaw;
  }
  // a quarter turn: (0, 0, sin(pi/4), cos(pi/4))
  const Quaternion q = yawToQuaternion(M_PI / 2);
  EXPECT_NEAR(q.z, std::sqrt(0.5), kTight);
  EXPECT_NEAR(q.w, std::sqrt(0.5), kTight);
}

TEST(Pose2D, YawOfATiltedQuaternionIsItsZYXYaw)
{
  // roll 0.2 about x after yaw 0.7 about z: q = q_z(0.7) * q_x(0.2); the ZYX yaw is 0.7
  const double cy = std::cos(0.35), sy = std::sin(0.35), cr = std::cos(0.1), sr = std::sin(0.1);
  const double w = cy * cr, x = cy * sr, y = sy * sr, z = sy * cr;
  EXPECT_NEAR(quaternionToYaw(x, y, z, w), 0.7, 1e-12);
}

TEST(Pose2D, UsableQuaternion)
{
  EXPECT_TRUE(isUsableQuaternion(0, 0, 0, 1));
  EXPECT_TRUE(isUsableQuaternion(0, 0, 2e-6, 0)) << "not normalised but a rotation";
  EXPECT_FALSE(isUsableQuaternion(0, 0, 0, 0));
  EXPECT_FALSE(isUsableQuaternion(0, 0, 0, 5e-7));
  EXPECT_FALSE(isUsableQuaternion(std::numeric_limits<double>::quiet_NaN(), 0, 0, 1));
  EXPECT_FALSE(isUsableQuaternion(0, 0, std::numeric_limits<double>::infinity(), 1));
}

TEST(Geometry, PointSegment)
{
  const Eigen::Vector2d a(0, 0), b(2, 0);
  EXPECT_NEAR(pointSegmentDistance(Eigen::Vector2d(1, 3), a, b), 3.0, kTight);   // above the middle
  EXPECT_NEAR(pointSegmentDistance(Eigen::Vector2d(-3, 4), a, b), 5.0, kTight);  // beyond a: to a
  EXPECT_NEAR(pointSegmentDistance(Eigen::Vector2d(5, -4), a, b), 5.0, kTight);  // beyond b: to b
  EXPECT_NEAR(pointSegmentDistance(Eigen::Vector2d(3, 4), a, a), 5.0, kTight) << "zero length: the point";
}

TEST(Geometry, PointPolyline)
{
  const std::vector<Eigen::Vector2d> l{ { 0, 0 }, { 1, 0 }, { 1, 1 } };
  EXPECT_NEAR(pointPolylineDistance(Eigen::Vector2d(2, 0.5), l), 1.0, kTight);
  EXPECT_NEAR(pointPolylineDistance(Eigen::Vector2d(0.5, -0.25), l), 0.25, kTight);
  EXPECT_NEAR(pointPolylineDistance(Eigen::Vector2d(0.5, 0.5), l), 0.5, kTight);
  EXPECT_NEAR(pointPolylineDistance(Eigen::Vector2d(3, 4), { Eigen::Vector2d(0, 0) }), 5.0, kTight);
  EXPECT_TRUE(std::isinf(pointPolylineDistance(Eigen::Vector2d(0, 0), {})));
}

TEST(Unicycle, StraightLine)
{
  Pose2D p{ 1.0, 2.0, M_PI / 2 };
  integrateArc(p, 3.0, 0.0);
  EXPECT_NEAR(p.x, 1.0, kTight);
  EXPECT_NEAR(p.y, 5.0, kTight);
  EXPECT_NEAR(p.yaw, M_PI / 2, kTight);
}

TEST(Unicycle, QuarterCircleAndFullCircle)
{
  // radius 2, CCW from the origin heading +x: a quarter turn ends at (2, 2) heading +y
  Pose2D p;
  integrateArc(p, M_PI, M_PI / 2);
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.yaw, M_PI / 2, 1e-12);
  // four quarter steps of a CW circle come back to the start
  Pose2D c{ 0.5, -1.0, 0.3 };
  for (int i = 0; i < 4; ++i)
    integrateArc(c, 0.25 * M_PI, -M_PI / 2);
  EXPECT_NEAR(c.x, 0.5, 1e-12);
  EXPECT_NEAR(c.y, -1.0, 1e-12);
  EXPECT_NEAR(c.yaw, 0.3, 1e-12);
}

TEST(Unicycle, SmallTurnsAreTheChord)
{
  // an arc of length ds turning by d ends one chord 2 (ds/d) sin(d/2) away, along yaw + d/2
  for (double d : { 1e-6, 5e-10, -3e-10 })
  {
    Pose2D p{ 0.0, 0.0, 0.4 };
    integrateArc(p, 1.0, d);
    const double chord = std::fabs(d) > 0 ? std::sin(0.5 * d) / (0.5 * d) : 1.0;
    EXPECT_NEAR(p.x, chord * std::cos(0.4 + 0.5 * d), 1e-9) << d;
    EXPECT_NEAR(p.y, chord * std::sin(0.4 + 0.5 * d), 1e-9) << d;
    EXPECT_NEAR(p.yaw, 0.4 + d, 1e-15) << d;
  }
}

TEST(PlannerStatus, FromByte)
{
  PlannerStatus s = PlannerStatus::Tracking;
  for (std::uint8_t b = 0; b <= kPlannerStatusMax; ++b)
  {
    ASSERT_TRUE(plannerStatusFromByte(b, &s));
    EXPECT_EQ(static_cast<std::uint8_t>(s), b);
  }
  s = PlannerStatus::Tracking;
  EXPECT_FALSE(plannerStatusFromByte(kPlannerStatusMax + 1, &s));
  EXPECT_FALSE(plannerStatusFromByte(255, &s));
  EXPECT_EQ(s, PlannerStatus::Tracking) << "untouched on a bad byte";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
