// Camera geometry on the vehicle: mount and optical frame, plate on the leader, jitter, extrapolation.
#include <convoy_sim/camera_model.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace convoy_sim;

TEST(CameraModel, OpticalFrameLooksAlongBodyX)
{
  const Eigen::Matrix3d R = cameraLinkToOptical();
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d::UnitX())) << "optical z = forward";
  EXPECT_TRUE(R.col(0).isApprox(-Eigen::Vector3d::UnitY())) << "optical x = right";
  EXPECT_TRUE(R.col(1).isApprox(-Eigen::Vector3d::UnitZ())) << "optical y = down";
  const Eigen::Quaterniond q(R);
  EXPECT_NEAR(std::fabs(q.x()), 0.5, 1e-12);
  EXPECT_NEAR(q.x() * q.w(), -0.25, 1e-12);  // (-0.5, 0.5, -0.5, 0.5) up to sign
  EXPECT_NEAR(q.y() * q.w(), 0.25, 1e-12);
  EXPECT_NEAR(q.z() * q.w(), -0.25, 1e-12);
}

TEST(CameraModel, LeaderStraightAheadIsOnTheOpticalAxis)
{
  CameraMount mount;  // x 0.1, z 0.3
  const PlanarPose follower{ 1.0, 2.0, 0.7 };
  const PlanarPose leader{ 1.0 + 1.5 * std::cos(0.7), 2.0 + 1.5 * std::sin(0.7), 0.7 };
  const Eigen::Isometry3d T_wc = cameraInWorld(follower, mount);
  const Eigen::Isometry3d T_wp = plateInWorld(leader, mount.z, Eigen::Vector3d::Zero());
  const Eigen::Isometry3d T_cp = T_wc.inverse() * T_wp;
  EXPECT_LT((T_cp.translation() - Eigen::Vector3d(0, 0, 1.4)).norm(), 1e-12);
  // same heading: the plate faces the camera squarely (the pose plateFacingCamera builds)
  EXPECT_TRUE(T_cp.linear().isApprox(plateFacingCamera(1.4).linear(), 1e-12));
  // a leader to the follower's left shows at negative optical x (image left)
  const PlanarPose left{ follower.x - 0.3 * std::sin(0.7) + 1.5 * std::cos(0.7),
                         follower.y + 0.3 * std::cos(0.7) + 1.5 * std::sin(0.7), 0.7 };
  EXPECT_LT((T_wc.inverse() * plateInWorld(left, mount.z, Eigen::Vector3d::Zero())).translation().x(), -0.29);
}

TEST(CameraModel, JitterStaysWithinItsAmplitudes)
{
  PlateJitter j;
  EXPECT_TRUE(jitterAngles(j, 3.0, 1).isZero());
  j.roll_rad = 0.03;
  j.pitch_rad = 0.05;
  j.yaw_rad = 0.0;
  double max_r = 0, max_p = 0;
  for (int k = 0; k < 4000; ++k)
  {
    const Eigen::Vector3d a = jitterAngles(j, 0.01 * k, 5);
    max_r = std::max(max_r, std::fabs(a.x()));
    max_p = std::max(max_p, std::fabs(a.y()));
    EXPECT_EQ(a.z(), 0.0);
  }
  EXPECT_LE(max_r, 0.03 + 1e-12);
  EXPECT_LE(max_p, 0.05 + 1e-12);
  EXPECT_GT(max_r, 0.5 * 0.03) << "the wander must use its range";
  EXPECT_GT(max_p, 0.5 * 0.05);
  EXPECT_EQ(jitterAngles(j, 1.234, 5), jitterAngles(j, 1.234, 5));
  EXPECT_NE(jitterAngles(j, 1.234, 5), jitterAngles(j, 1.234, 6));
}

TEST(CameraModel, ExtrapolationIntegratesTheTwistExactly)
{
  // straight
  PlanarPose p = extrapolate({ 1, 2, M_PI / 2 }, 0.5, 0.0, 0.0, 2.0);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 3.0, 1e-12);
  // a quarter circle of radius 2 to the left: v = 1, w = 0.5, t = pi
  p = extrapolate({ 0, 0, 0 }, 1.0, 0.0, 0.5, M_PI);
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.yaw, M_PI / 2, 1e-12);
  // backwards in time undoes forwards
  const PlanarPose q = extrapolate(extrapolate({ 0.3, -0.2, 0.4 }, 0.7, 0.1, -0.9, 0.25), 0.7, 0.1, -0.9, -0.25);
  EXPECT_NEAR(q.x, 0.3, 1e-12);
  EXPECT_NEAR(q.y, -0.2, 1e-12);
  EXPECT_NEAR(q.yaw, 0.4, 1e-12);
  // tiny turn rate: the small-angle branch agrees with the exact one
  const PlanarPose a = extrapolate({ 0, 0, 0 }, 1.0, 0.0, 1e-10, 1.0),
                   b = extrapolate({ 0, 0, 0 }, 1.0, 0.0, 1e-6, 1.0);
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, 0.5e-10, 1e-15);
}

TEST(CameraModel, LeaderBodyStaysBelowThePlateAndTheMastBehindIt)
{
  const auto boxes = leaderBody({ 1, 0, 0 }, 0.3 - 0.03 - 0.015, 0.3);
  ASSERT_EQ(boxes.size(), 2u);
  const BoxObstacle& b = boxes[0];
  EXPECT_LE(b.z_min + b.height, 0.255 - 0.03 + 1e-12);
  const BoxObstacle& mast = boxes[1];
  EXPECT_GT(mast.x - 0.5 * mast.size_x, 1.0)
      << "the mast stands in front of the plate plane (behind it for the follower)";
  EXPECT_NEAR(mast.z_min + mast.height, 0.3, 1e-12);
  const auto low = leaderBody({ 1, 0, 0 }, 0.01, 0.04);
  EXPECT_GT(low[0].height, 0.0);
  EXPECT_NO_THROW(low[0].validate());
  EXPECT_NO_THROW(low[1].validate());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
