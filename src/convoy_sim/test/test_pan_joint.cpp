// PanJoint (the simulated VC-C4 pan joint) against the analytic slew: constant rate to the target,
// clamped to the limits, exact between commands.
#include <convoy_sim/pan_joint.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace
{
constexpr double kDeg = M_PI / 180.0;
constexpr double kTol = 1e-12;  // rad: the joint is piecewise linear, exact in double
convoy_sim::PanJoint vcc4()
{
  return convoy_sim::PanJoint(convoy_sim::PanJoint::Limits{ 98 * kDeg, 90 * kDeg });
}
}  // namespace

TEST(PanJoint, StartsAtZeroAndSlewsAtTheRate)
{
  convoy_sim::PanJoint p = vcc4();
  EXPECT_EQ(p.angleAt(5.0), 0.0);
  ASSERT_TRUE(p.command(1.0, 45 * kDeg));
  EXPECT_NEAR(p.angleAt(0.5), 0.0, kTol) << "before the command the joint rests";
  EXPECT_NEAR(p.angleAt(1.25), 22.5 * kDeg, kTol) << "90 deg/s for 0.25 s";
  EXPECT_NEAR(p.angleAt(1.5), 45 * kDeg, kTol) << "reaches the target after 0.5 s";
  EXPECT_NEAR(p.angleAt(9.0), 45 * kDeg, kTol) << "and holds it";
}

TEST(PanJoint, ClampsToTheLimits)
{
  convoy_sim::PanJoint p = vcc4();
  ASSERT_TRUE(p.command(0.0, -170 * kDeg));
  EXPECT_NEAR(p.targetAt(0.1), -98 * kDeg, kTol);
  EXPECT_NEAR(p.angleAt(10.0), -98 * kDeg, kTol);
}

TEST(PanJoint, ANewCommandStartsFromWhereTheJointIs)
{
  convoy_sim::PanJoint p = vcc4();
  ASSERT_TRUE(p.command(0.0, 90 * kDeg));
  ASSERT_TRUE(p.command(0.5, -90 * kDeg));  // at 45 deg then
  EXPECT_NEAR(p.angleAt(0.5), 45 * kDeg, kTol);
  EXPECT_NEAR(p.angleAt(1.0), 0.0, kTol);
  EXPECT_NEAR(p.angleAt(2.0), -90 * kDeg, kTol);
  EXPECT_NEAR(p.angleAt(0.25), 22.5 * kDeg, kTol) << "the past stays as it was";
}

TEST(PanJoint, RefusesOutOfOrderAndNonFiniteCommands)
{
  convoy_sim::PanJoint p = vcc4();
  ASSERT_TRUE(p.command(1.0, 10 * kDeg));
  EXPECT_FALSE(p.command(0.5, 20 * kDeg));
  EXPECT_FALSE(p.command(2.0, std::nan("")));
  EXPECT_FALSE(p.command(std::nan(""), 0.0));
  EXPECT_NEAR(p.angleAt(5.0), 10 * kDeg, kTol);
  EXPECT_THROW(convoy_sim::PanJoint(convoy_sim::PanJoint::Limits{ 0.0, 1.0 }), std::invalid_argument);
  EXPECT_THROW(convoy_sim::PanJoint(convoy_sim::PanJoint::Limits{ 1.0, -1.0 }), std::invalid_argument);
}

TEST(PanJoint, ForgettingKeepsLaterAnglesExact)
{
  convoy_sim::PanJoint p = vcc4();
  for (int k = 0; k < 100; ++k)
    ASSERT_TRUE(p.command(0.1 * k, (k % 2 ? 30 : -30) * kDeg));
  const double before = p.angleAt(9.45);
  p.forgetBefore(9.0);
  EXPECT_NEAR(p.angleAt(9.45), before, kTol);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
