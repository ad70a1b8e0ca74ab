// Interface maths (Eq 3.10, 3.15-3.17) and calibration, against analytic pinhole answers.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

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
  p = InterfaceParams();
  p.focal_tolerance = 0.0;
  EXPECT_NE(p.validate().find("focal_tolerance"), std::string::npos);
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
  const RelativePosition r0 = computeRelativePosition(SnakeMeasurement{ 320.0, 240.0, 1e308, 1e308, 0.0 }, Intrinsics(),
                                                      p);
  EXPECT_FALSE(r0.valid) << "depth " << r0.depth_m;
}

namespace
{
/// The intrinsics of the calibrated 640x480 camera (Table 6.1's f, the image centre).
Intrinsics calibrated()
{
  Intrinsics k;
  k.fx = k.fy = kF;
  k.cx = 319.5;
  k.cy = 239.5;
  return k;
}

bool contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}
}  // namespace

TEST(CheckIntrinsics, TheCalibratedCameraIsAccepted)
{
  const InterfaceParams p;
  EXPECT_EQ(checkIntrinsics(calibrated(), 640, 480, p), "");
  Intrinsics k = calibrated();
  k.fx = k.fy = kF * (1.0 + 0.9 * p.focal_tolerance);  // within the tolerance
  k.cx = 330;
  EXPECT_EQ(checkIntrinsics(k, 640, 480, p), "");
  EXPECT_EQ(checkIntrinsics(calibrated(), 0, 0, p), "") << "unknown image size: no principal-point check";
}

TEST(CheckIntrinsics, ThePlaceholderOfImagePublisherIsRefused)
{
  // image_publisher without camera_info_url: K = [1 0 w/2; 0 1 h/2; 0 0 1]
  Intrinsics k;
  k.fx = k.fy = 1.0;
  k.cx = 320;
  k.cy = 240;
  const std::string why = checkIntrinsics(k, 640, 480, InterfaceParams());
  EXPECT_TRUE(contains(why, "placeholder")) << why;
  EXPECT_TRUE(contains(why, "camera_info_url")) << why;
}

TEST(CheckIntrinsics, FxInconsistentWithTheDepthGainIsRefused)
{
  const InterfaceParams p;
  for (const double factor : { 1.0 + 1.1 * p.focal_tolerance, 1.0 - 1.1 * p.focal_tolerance, 0.5, 2.0 })
  {
    Intrinsics k = calibrated();
    k.fx = k.fy = kF * factor;
    const std::string why = checkIntrinsics(k, 640, 480, p);
    EXPECT_TRUE(contains(why, "inconsistent with the calibrated depth gain")) << factor << ": " << why;
    EXPECT_TRUE(contains(why, "835.235")) << "names the calibrated f: " << why;
  }
  // the same fx is fine once gamma and f are calibrated for that camera
  InterfaceParams q;
  q.focal_length_px = 600.0;
  q.depth_gain = kL * 600.0;
  Intrinsics k = calibrated();
  k.fx = k.fy = 600.0;
  EXPECT_EQ(checkIntrinsics(k, 640, 480, q), "");
  // non-square pixels beyond the tolerance
  k.fy = 600.0 * (1.0 + 1.1 * q.focal_tolerance);
  EXPECT_TRUE(contains(checkIntrinsics(k, 640, 480, q), "pixel aspect")) << checkIntrinsics(k, 640, 480, q);
}

TEST(CheckIntrinsics, PrincipalPointOutsideTheImageIsRefused)
{
  const InterfaceParams p;
  for (const auto& c : { std::make_pair(-1.0, 240.0), std::make_pair(641.0, 240.0), std::make_pair(320.0, -0.5),
                         std::make_pair(320.0, 481.0) })
  {
    Intrinsics k = calibrated();
    k.cx = c.first;
    k.cy = c.second;
    const std::string why = checkIntrinsics(k, 640, 480, p);
    EXPECT_TRUE(contains(why, "principal point")) << c.first << "," << c.second << ": " << why;
    EXPECT_TRUE(contains(why, "640x480")) << why;
  }
  // a principal point on the border is still inside
  Intrinsics k = calibrated();
  k.cx = 640;
  EXPECT_EQ(checkIntrinsics(k, 640, 480, p), "");
}

TEST(CheckIntrinsics, NonFiniteAndZeroAreRefused)
{
  const InterfaceParams p;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (int field = 0; field < 4; ++field)
    for (const double bad : { nan, inf })
    {
      Intrinsics k = calibrated();
      (field == 0 ? k.fx : field == 1 ? k.fy : field == 2 ? k.cx : k.cy) = bad;
      EXPECT_TRUE(contains(checkIntrinsics(k, 640, 480, p), "non-finite")) << field << " " << bad;
    }
  Intrinsics zero;  // an uncalibrated camera_info_manager: K all zero
  zero.fx = zero.fy = zero.cx = zero.cy = 0.0;
  EXPECT_TRUE(contains(checkIntrinsics(zero, 640, 480, p), "not positive")) << checkIntrinsics(zero, 640, 480, p);
  Intrinsics negative = calibrated();
  negative.fy = -kF;
  EXPECT_TRUE(contains(checkIntrinsics(negative, 640, 480, p), "not positive"));
}

TEST(CalibrationYaml, WritesIntoNewDirectoriesAndReadsBack)
{
  char tmpl[] = "/tmp/convoy_calib_test.XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string path = std::string(tmpl) + "/convoy/follower0/calibration.yaml";
  std::string err;
  ASSERT_TRUE(writeCalibrationYaml(path, 701.25, 42.0625, &err)) << err;
  double f = 0, gamma = 0;
  ASSERT_TRUE(readCalibrationYaml(path, &f, &gamma, &err)) << err;
  EXPECT_DOUBLE_EQ(f, 701.25);
  EXPECT_DOUBLE_EQ(gamma, 42.0625);
  // missing key, bad value, missing file
  std::ofstream(path) << "# comment\nfocal_length_px: 835.2  # px\n";
  EXPECT_FALSE(readCalibrationYaml(path, &f, &gamma, &err));
  EXPECT_TRUE(contains(err, "depth_gain")) << err;
  std::ofstream(path) << "focal_length_px: 835.2\ndepth_gain: nan\n";
  EXPECT_FALSE(readCalibrationYaml(path, &f, &gamma, &err));
  std::ofstream(path) << "focal_length_px: 835x\ndepth_gain: 50\n";
  EXPECT_FALSE(readCalibrationYaml(path, &f, &gamma, &err));
  EXPECT_TRUE(contains(err, "focal_length_px")) << err;
  EXPECT_FALSE(readCalibrationYaml(std::string(tmpl) + "/none.yaml", &f, &gamma, &err));
  EXPECT_DOUBLE_EQ(f, 701.25) << "outputs untouched on failure";
  std::remove(path.c_str());
  for (const std::string d : { "/convoy/follower0", "/convoy", "" })
    ::rmdir((std::string(tmpl) + d).c_str());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
