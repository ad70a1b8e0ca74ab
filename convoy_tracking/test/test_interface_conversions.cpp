// The interface's message conversions (interface_conversions.h) and the nominal intrinsics.
#include "convoy_tracking/interface_conversions.h"

#include <convoy_msgs/Breadcrumb.h>
#include <gtest/gtest.h>

using namespace convoy_tracking;

namespace
{
sensor_msgs::CameraInfo info(double fx, double fy, double cx, double cy)
{
  sensor_msgs::CameraInfo m;
  m.width = 640;
  m.height = 480;
  m.distortion_model = "plumb_bob";
  m.D = { 0, 0, 0, 0, 0 };
  m.K = { fx, 0, cx, 0, fy, cy, 0, 0, 1 };
  m.R = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  m.P = { fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0 };
  return m;
}
}  // namespace

TEST(InterfaceConversions, CameraInfoIsK)
{
  Intrinsics k;
  EXPECT_EQ(intrinsicsFromMsg(info(800, 810, 320.5, 240.25), &k), "");
  EXPECT_EQ(k.fx, 800);
  EXPECT_EQ(k.fy, 810);
  EXPECT_EQ(k.cx, 320.5);
  EXPECT_EQ(k.cy, 240.25);
}

TEST(InterfaceConversions, ProjectionMatrixWinsOverK)
{
  // a rectified camera: image_geometry's fx() ... are P's entries
  sensor_msgs::CameraInfo m = info(800, 800, 320, 240);
  m.P = { 780, 0, 318, 0, 0, 790, 242, 0, 0, 0, 1, 0 };
  Intrinsics k;
  EXPECT_EQ(intrinsicsFromMsg(m, &k), "");
  EXPECT_EQ(k.fx, 780);
  EXPECT_EQ(k.fy, 790);
  EXPECT_EQ(k.cx, 318);
  EXPECT_EQ(k.cy, 242);
}

TEST(InterfaceConversions, UncalibratedCameraInfoGivesZeroK)
{
  // camera_info_manager without a calibration: K = 0 (checkIntrinsics refuses it, not the conversion)
  Intrinsics k;
  sensor_msgs::CameraInfo none;
  intrinsicsFromMsg(none, &k);
  EXPECT_EQ(k.fx, 0.0);
  EXPECT_EQ(k.fy, 0.0);
  EXPECT_FALSE(checkIntrinsics(k, 640, 480, InterfaceParams()).empty());
}

TEST(InterfaceConversions, Measurement)
{
  convoy_msgs::SnakeState s;
  s.xc_px = 300.5;
  s.yc_px = 200.25;
  s.l_px = 40;
  s.h_px = 30;
  s.phi_rad = 0.1;
  const SnakeMeasurement m = measurementFromMsg(s);
  EXPECT_EQ(m.xc, 300.5);
  EXPECT_EQ(m.yc, 200.25);
  EXPECT_EQ(m.l, 40);
  EXPECT_EQ(m.h, 30);
  EXPECT_EQ(m.phi, 0.1);
}

TEST(InterfaceConversions, CrumbFlags)
{
  using S = convoy_msgs::SnakeState;
  using B = convoy_msgs::Breadcrumb;
  S s;
  EXPECT_EQ(crumbFlags(s, false), B::FLAG_NONE);
  EXPECT_EQ(crumbFlags(s, true), B::FLAG_REACQUIRED);
  s.flags = S::FLAG_TOUCHES_BORDER;
  EXPECT_EQ(crumbFlags(s, false), B::FLAG_PARTIAL);
  s.flags = S::FLAG_PARTIAL;
  EXPECT_EQ(crumbFlags(s, false), B::FLAG_PARTIAL);
  s.flags = S::FLAG_REACQUIRED;
  EXPECT_EQ(crumbFlags(s, false), B::FLAG_REACQUIRED);
  s.flags = S::FLAG_PARTIAL | S::FLAG_TOUCHES_BORDER | S::FLAG_REACQUIRED;
  EXPECT_EQ(crumbFlags(s, false), B::FLAG_PARTIAL | B::FLAG_REACQUIRED);
}

TEST(InterfaceConversions, StateGate)
{
  convoy_msgs::SnakeState s;
  s.status = convoy_msgs::SnakeState::STATUS_TRACKING;
  EXPECT_EQ(gateState(s, 0.1, 0.5), StateGate::Ok);
  EXPECT_EQ(gateState(s, 0.5, 0.5), StateGate::Ok) << "at the limit: still fresh";
  EXPECT_EQ(gateState(s, 0.51, 0.5), StateGate::TooOld);
  EXPECT_EQ(gateState(s, -0.2, 0.5), StateGate::Ok) << "stamped ahead of now: not old";
  s.status = convoy_msgs::SnakeState::STATUS_LOST;
  EXPECT_EQ(gateState(s, 0.1, 0.5), StateGate::NotTracking);
  s.status = convoy_msgs::SnakeState::STATUS_ACQUIRING;
  EXPECT_EQ(gateState(s, 9.0, 0.5), StateGate::NotTracking) << "not tracking comes first";
}

TEST(NominalIntrinsics, ImageCentreAndCalibratedFocalLength)
{
  Intrinsics k = nominalIntrinsics(700.0, 800, 600);
  EXPECT_EQ(k.fx, 700.0);
  EXPECT_EQ(k.fy, 700.0);
  EXPECT_EQ(k.cx, 399.5);
  EXPECT_EQ(k.cy, 299.5);
  k = nominalIntrinsics(700.0, 0, 0);  // size unknown: that of a 640 x 480 image
  EXPECT_EQ(k.cx, 319.5);
  EXPECT_EQ(k.cy, 239.5);
  k = nominalIntrinsics(700.0, 320, 0);
  EXPECT_EQ(k.cx, 159.5);
  EXPECT_EQ(k.cy, 239.5);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
