// Interface maths (Eq 3.10, 3.15-3.17) and calibration, against analytic pinhole answers.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "convoy_tracking/relative_position.h"

using namespace convoy_tracking;

namespace
{
const double kF = 835.235, kGamma = 50.067, kL = kGamma / kF;

/// The snake measurement of an upright (Phi = 0) W x L plate at (X right, Y down, D forward) in the camera.
SnakeMeasurement project(double X, double Y, double D, double W, const Intrinsics& k)
{
  SnakeMeasurement s;
  s.xc = k.cx + k.fx * X / D;
  s.yc = k.cy + k.fy * Y / D;
  s.l = 0.5 * k.fx * W / D;
  s.h = 0.5 * k.fy * kL / D;
  s.phi = 0.0;
  return s;
}
}  // namespace

TEST(RelativePosition, CentredTargetAtOneMetre)
{
  Intrinsics k;
  InterfaceParams p;
  const RelativePosition r = computeRelativePosition(project(0, 0, 1.0, 0.09, k), k, p);
  ASSERT_TRUE(r.valid) << r.error;
  EXPECT_NEAR(r.depth_m, 1.0, 1e-9);
  EXPECT_EQ(r.axis, DepthAxis::Minor);
  EXPECT_NEAR(r.bearing_rad, 0.0, 1e-12);
  EXPECT_NEAR(r.body.x(), 1.0 + p.camera_in_body.x(), 1e-9);
  EXPECT_NEAR(r.body.y(), 0.0, 1e-9);
  EXPECT_NEAR(r.body.z(), p.camera_in_body.z(), 1e-9);
}

TEST(RelativePosition, RightOfCentreIsNegativeBodyY)
{
  Intrinsics k;
  InterfaceParams p;
  p.camera_in_body = Eigen::Vector3d::Zero();
  const RelativePosition r = computeRelativePosition(project(0.2, -0.05, 1.5, 0.09, k), k, p);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.depth_m, 1.5, 1e-9);
  EXPECT_NEAR(r.camera.x(), 0.2, 1e-9);
  EXPECT_NEAR(r.camera.y(), -0.05, 1e-9);
  EXPECT_NEAR(r.body.y(), -0.2, 1e-9) << "REP-103: right of the image centre is negative y";
  EXPECT_NEAR(r.body.z(), 0.05, 1e-9) << "above the centre (camera y < 0) is positive z";
  EXPECT_NEAR(r.bearing_rad, -std::atan(0.2 / 1.5), 1e-12) << "Eq 3.10, positive to the left";
}

TEST(RelativePosition, SwitchingRule)
{
  EXPECT_EQ(chooseDepthAxis(0.0, M_PI / 4, "switch"), DepthAxis::Minor);
  EXPECT_EQ(chooseDepthAxis(44.9 * M_PI / 180, M_PI / 4, "switch"), DepthAxis::Minor);
  EXPECT_EQ(chooseDepthAxis(M_PI / 4, M_PI / 4, "switch"), DepthAxis::Major) << "Eq 3.17b: at and above 45 deg";
  EXPECT_EQ(chooseDepthAxis(-80 * M_PI / 180, M_PI / 4, "switch"), DepthAxis::Major) << "|Phi|";
  EXPECT_EQ(chooseDepthAxis(-80 * M_PI / 180, M_PI / 4, "minor"), DepthAxis::Minor);
  EXPECT_EQ(chooseDepthAxis(0.0, M_PI / 4, "major"), DepthAxis::Major);
  // a plate yawed so far that its vertical side is the major axis: depth from l
  Intrinsics k;
  InterfaceParams p;
  SnakeMeasurement s;
  s.xc = k.cx;
  s.yc = k.cy;
  s.l = 0.5 * k.fy * kL / 1.2;
  s.h = 0.3 * s.l;
  s.phi = -M_PI / 2;
  const RelativePosition r = computeRelativePosition(s, k, p);
  EXPECT_EQ(r.axis, DepthAxis::Major);
  EXPECT_NEAR(r.depth_m, 1.2, 1e-9);
}

TEST(RelativePosition, RejectsNaNIntrinsicsAndMeasurements)
{
  Intrinsics k;
  k.fx = std::nan("");
  InterfaceParams p;
  RelativePosition r = computeRelativePosition(project(0, 0, 1, 0.09, Intrinsics()), k, p);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.error.find("fx"), std::string::npos) << r.error;
  k = Intrinsics();
  k.cy = INFINITY;
  EXPECT_FALSE(computeRelativePosition(project(0, 0, 1, 0.09, Intrinsics()), k, p).valid);
  SnakeMeasurement s = project(0, 0, 1, 0.09, Intrinsics());
  s.h = std::nan("");
  EXPECT_FALSE(computeRelativePosition(s, Intrinsics(), p).valid);
  s = project(0, 0, 1, 0.09, Intrinsics());
  s.h = 0;
  EXPECT_FALSE(computeRelativePosition(s, Intrinsics(), p).valid);
}

TEST(RelativePosition, ParamsValidate)
{
  InterfaceParams p;
  EXPECT_EQ(p.validate(), "");
  p.breadcrumb_rate_hz = 0;
  EXPECT_NE(p.validate().find("breadcrumb_rate_hz"), std::string::npos);
  p = InterfaceParams();
  p.depth_axis = "diagonal";
  EXPECT_NE(p.validate().find("depth_axis"), std::string::npos);
}

TEST(Calibration, RecoversFocalLengthAndDepthGain)
{
  Intrinsics truth;
  truth.fx = truth.fy = 700.0;  // the "real" camera
  Intrinsics guess;             // what the interface believes (default f)
  InterfaceParams p;
  Calibrator cal(1.0, 0.15, guess, p);
  for (int i = 0; i < 30; ++i)
  {
    SnakeMeasurement s = project(0.15, 0.0, 1.0, 0.09, truth);
    s.xc += (i % 2 ? 0.3 : -0.3);  // noise that averages out
    cal.add(s);
  }
  const Calibrator::Result r = cal.result();
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.frames_used, 30);
  EXPECT_NEAR(r.focal_length_px, 700.0, 1e-6) << "Eq 3.10";
  EXPECT_NEAR(r.depth_gain, kL * 700.0, 1e-6) << "Eq 3.15: gamma = L f";
  // centred target: f is kept, gamma still measured
  Calibrator c2(2.0, 0.0, guess, p);
  c2.add(project(0, 0, 2.0, 0.09, guess));
  EXPECT_NEAR(c2.result().focal_length_px, guess.fx, 1e-9);
  EXPECT_NEAR(c2.result().depth_gain, kGamma, 1e-6);
  Calibrator bad(-1.0, 0.0, guess, p);
  bad.add(project(0, 0, 1, 0.09, guess));
  EXPECT_FALSE(bad.result().success);
  Calibrator none(1.0, 0.0, guess, p);
  EXPECT_FALSE(none.result().success);
}

TEST(Calibration, RefusesAResultTheInterfaceWouldReject)
{
  // found by fuzz_relative_position: a lateral offset of 1e-300 m gave f = inf, success
  Intrinsics k;
  InterfaceParams p;
  Calibrator tiny(1.0, 1e-300, k, p);
  tiny.add(project(0.15, 0.0, 1.0, 0.09, k));
  const Calibrator::Result r = tiny.result(0.0);
  EXPECT_FALSE(r.success) << "f = " << r.focal_length_px;
  EXPECT_NE(r.message.find("focal_length_px"), std::string::npos) << r.message;
  // a target side of 0 px: gamma = 0 is no depth gain either
  Calibrator flat(1.0, 0.0, k, p);
  flat.add(SnakeMeasurement{ k.cx, k.cy, 0.0, 0.0, 0.0 });
  EXPECT_FALSE(flat.result().success);
}

TEST(RelativePosition, OverflowingResultIsInvalid)
{
  // finite but absurd inputs overflow the back-projection: invalid, not an infinite crumb
  const double big = std::numeric_limits<double>::max();
  Intrinsics k;
  k.cx = -big;
  ASSERT_EQ(k.validate(), "");
  InterfaceParams p;
  const RelativePosition r = computeRelativePosition(SnakeMeasurement{ big, 240.0, 45.0, 30.0, 0.0 }, k, p);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.error.find("overflow"), std::string::npos) << r.error;
  // and underflow: a side of 1e308 px puts the target at depth 0 (found by fuzz_relative_position)
  const RelativePosition r0 = computeRelativePosition(SnakeMeasurement{ 320.0, 240.0, 1e308, 1e308, 0.0 }, Intrinsics(), p);
  EXPECT_FALSE(r0.valid) << "depth " << r0.depth_m;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
