// ContourRectifier: the contour's points undistorted through the CameraInfo's plumb_bob D
// (image_geometry), checked against the forward distortion model written out here.
#include <gtest/gtest.h>

#include <cmath>

#include "convoy_tracking/contour_rectifier.h"

using convoy_tracking::ContourRectifier;

namespace
{
sensor_msgs::CameraInfo info(double k1, double k2, double p1, double p2, double k3)
{
  sensor_msgs::CameraInfo c;
  c.width = 640;
  c.height = 480;
  c.distortion_model = "plumb_bob";
  c.D = { k1, k2, p1, p2, k3 };
  const double f = 835.235, cx = 320.0, cy = 240.0;
  c.K = { f, 0.0, cx, 0.0, f, cy, 0.0, 0.0, 1.0 };
  c.R = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  c.P = { f, 0.0, cx, 0.0, 0.0, f, cy, 0.0, 0.0, 0.0, 1.0, 0.0 };
  return c;
}

/// The plumb_bob model (OpenCV): an ideal pixel -> where the lens puts it.
Eigen::Vector2d distort(const Eigen::Vector2d& p, const sensor_msgs::CameraInfo& c)
{
  const double f = c.K[0], cx = c.K[2], cy = c.K[5];
  const double x = (p.x() - cx) / f, y = (p.y() - cy) / f, r2 = x * x + y * y;
  const double k1 = c.D[0], k2 = c.D[1], p1 = c.D[2], p2 = c.D[3], k3 = c.D[4];
  const double radial = 1.0 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2;
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  return { cx + f * xd, cy + f * yd };
}
}  // namespace

TEST(ContourRectifier, NoDistortionLeavesTheContourAsItIs)
{
  ContourRectifier r;
  std::string err;
  r.setCameraInfo(info(0, 0, 0, 0, 0), &err);
  EXPECT_TRUE(err.empty());
  EXPECT_FALSE(r.active());
  const std::vector<Eigen::Vector2d> c{ { 10.5, 20.25 }, { 600.0, 400.0 } };
  const auto out = r.rectify(c);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], c[0]);
  EXPECT_EQ(out[1], c[1]);
}

TEST(ContourRectifier, UndoesThePlumbBobDistortion)
{
  const sensor_msgs::CameraInfo ci = info(-0.15, 0.08, 0.0005, -0.0003, 0.0);
  ContourRectifier r;
  std::string err;
  r.setCameraInfo(ci, &err);
  EXPECT_TRUE(err.empty()) << err;
  ASSERT_TRUE(r.active());
  // the same CameraInfo again (every frame brings one): still active
  r.setCameraInfo(ci, &err);
  ASSERT_TRUE(r.active());
  std::vector<Eigen::Vector2d> ideal, raw;
  for (double x = 20.0; x < 640.0; x += 150.0)
    for (double y = 20.0; y < 480.0; y += 110.0)
    {
      ideal.emplace_back(x, y);
      raw.push_back(distort(ideal.back(), ci));
    }
  const auto out = r.rectify(raw);
  ASSERT_EQ(out.size(), ideal.size());
  for (std::size_t i = 0; i < ideal.size(); ++i)
    EXPECT_LT((out[i] - ideal[i]).norm(), 0.05) << "point " << i << " raw " << raw[i].transpose();
  // the corner is moved by several px by this lens: the check above is not trivially met
  EXPECT_GT((raw.front() - ideal.front()).norm(), 5.0);
}

TEST(ContourRectifier, MomentsAreThoseOfTheRectifiedContour)
{
  const sensor_msgs::CameraInfo ci = info(-0.15, 0.08, 0.0, 0.0, 0.0);
  ContourRectifier r;
  r.setCameraInfo(ci);
  ASSERT_TRUE(r.active());
  // a square in the ideal image, off-centre, seen through the lens
  std::vector<Eigen::Vector2d> square, raw;
  for (int i = 0; i < 40; ++i)
  {
    const double s = i / 10.0, u = s - std::floor(s);
    const int side = i / 10;
    const double x = side == 0 ? u : side == 1 ? 1.0 : side == 2 ? 1.0 - u : 0.0;
    const double y = side == 0 ? 0.0 : side == 1 ? u : side == 2 ? 1.0 : 1.0 - u;
    square.emplace_back(500.0 + 60.0 * x, 350.0 + 40.0 * y);
    raw.push_back(distort(square.back(), ci));
  }
  const auto m = r.moments(raw);
  const auto ideal = convoy_tracking::computeMoments(square);
  EXPECT_NEAR(m.xc, ideal.xc, 0.05);
  EXPECT_NEAR(m.yc, ideal.yc, 0.05);
  EXPECT_NEAR(m.m00, ideal.m00, 0.005 * ideal.m00);
}

TEST(ContourRectifier, AnUnusableCameraInfoSaysWhyAndStaysInactive)
{
  sensor_msgs::CameraInfo ci = info(-0.15, 0.0, 0.0, 0.0, 0.0);
  ci.distortion_model = "no_such_model";
  ContourRectifier r;
  std::string err;
  r.setCameraInfo(ci, &err);
  EXPECT_FALSE(r.active());
  EXPECT_FALSE(err.empty());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
