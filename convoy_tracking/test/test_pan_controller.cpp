// PanController against its analytic answers: deadband, slew limit, limits, the search sweep.
#include "convoy_tracking/pan_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using convoy_tracking::PanController;
using convoy_tracking::PanControllerParams;

namespace
{
constexpr double kDeg = M_PI / 180.0;
constexpr double kTol = 1e-9;          // rad
constexpr double kFrame = 1.0 / 30.0;  // s

PanController::Input seen(double t, double bearing, double pan)
{
  return PanController::Input{ t, true, bearing, pan };
}
PanController::Input lost(double t, double pan)
{
  return PanController::Input{ t, false, 0.0, pan };
}
}  // namespace

TEST(PanController, WithinTheDeadbandTheCommandStays)
{
  PanController c{ PanControllerParams() };
  const double db = PanControllerParams().deadband_rad;
  for (int k = 0; k < 30; ++k)
  {
    const PanController::Output o = c.update(seen(k * kFrame, 0.9 * db * (k % 2 ? 1 : -1), 0.0));
    EXPECT_EQ(o.command_rad, 0.0) << "frame " << k;
    EXPECT_EQ(o.mode, PanController::Mode::Holding);
  }
}

TEST(PanController, TurnsToTheTargetDirectionAtMostAtTheRate)
{
  PanControllerParams p;
  p.max_rate_rps = 60 * kDeg;
  PanController c(p);
  c.update(seen(0.0, 10 * kDeg, 0.0));  // first frame: no time has passed
  PanController::Output o = c.update(seen(0.1, 10 * kDeg, 0.0));
  EXPECT_NEAR(o.command_rad, 6 * kDeg, kTol) << "60 deg/s for 0.1 s";
  EXPECT_EQ(o.mode, PanController::Mode::Centring);
  // the camera has turned 6 deg: the target is 4 deg off the axis now, still 10 deg in the body
  o = c.update(seen(0.2, 4 * kDeg, 6 * kDeg));
  EXPECT_NEAR(o.command_rad, 10 * kDeg, kTol) << "the target's direction pan + bearing, not beyond it";
  o = c.update(seen(0.3, -3 * kDeg, 13 * kDeg));
  EXPECT_NEAR(o.command_rad, 10 * kDeg, kTol) << "a target right of the axis: back towards 10 deg";
}

TEST(PanController, StaysWithinTheLimits)
{
  PanControllerParams p;
  p.limit_rad = 98 * kDeg;
  PanController c(p);
  c.update(seen(0.0, 30 * kDeg, 90 * kDeg));
  for (int k = 1; k < 60; ++k)
    EXPECT_LE(c.update(seen(k * kFrame, 30 * kDeg, 90 * kDeg)).command_rad, 98 * kDeg + kTol);
  EXPECT_NEAR(c.update(seen(3.0, 30 * kDeg, 90 * kDeg)).command_rad, 98 * kDeg, kTol);
}

TEST(PanController, LostItHoldsThenSweepsTheWayTheTargetWent)
{
  PanControllerParams p;
  p.search_delay_s = 0.5;
  p.search_rate_rps = 30 * kDeg;
  p.max_rate_rps = 90 * kDeg;
  p.deadband_rad = 0.0;
  p.limit_rad = 98 * kDeg;
  PanController c(p);
  // the target moves right across the body (direction decreasing); the camera is where it was commanded
  double t = 0.0, a = 0.0;
  for (int k = 0; k < 30; ++k, t += kFrame)
  {
    const double target = -10 * kDeg * t;
    a = c.update(seen(t, target - a, a)).command_rad;
  }
  EXPECT_NEAR(a, -10 * kDeg * (t - kFrame), 0.5 * kDeg) << "the command follows the target";
  const double held = c.update(lost(t, a)).command_rad;
  for (; t < 0.99 * (29 * kFrame + 0.5); t += kFrame)
    EXPECT_EQ(c.update(lost(t, a)).mode, PanController::Mode::Holding) << "t " << t;
  EXPECT_NEAR(c.update(lost(t, a)).command_rad, held, kTol);
  PanController::Output o;
  for (int k = 0; k < 5; ++k)  // into the sweep
  {
    t += kFrame;
    o = c.update(lost(t, a));
  }
  EXPECT_EQ(o.mode, PanController::Mode::Searching);
  EXPECT_LT(o.command_rad, held) << "sweeping right, the way the target went";
  // at 30 deg/s it reaches -98 deg, then turns back
  for (int k = 0; k < 200; ++k)
  {
    t += kFrame;
    o = c.update(lost(t, a));
    EXPECT_GE(o.command_rad, -98 * kDeg - kTol);
  }
  EXPECT_GT(o.command_rad, -98 * kDeg + 1 * kDeg) << "200 frames (6.7 s) later it sweeps back left";
  // found again: centring resumes from the sweep's position
  o = c.update(seen(t + kFrame, 5 * kDeg, o.command_rad));
  EXPECT_EQ(o.mode, PanController::Mode::Centring);
}

TEST(PanController, NeverSeenStaysAtZero)
{
  PanController c{ PanControllerParams() };
  for (int k = 0; k < 100; ++k)
  {
    const PanController::Output o = c.update(lost(k * kFrame, 0.0));
    EXPECT_EQ(o.command_rad, 0.0);
    EXPECT_EQ(o.mode, PanController::Mode::Idle);
  }
}

TEST(PanController, BadInputNeverMakesABadCommand)
{
  PanController c{ PanControllerParams() };
  c.update(seen(0.0, 5 * kDeg, 0.0));
  const double before = c.update(seen(0.1, 5 * kDeg, 0.0)).command_rad;
  PanController::Output o = c.update(seen(0.2, std::nan(""), 0.0));
  EXPECT_TRUE(std::isfinite(o.command_rad));
  o = c.update(seen(0.3, 5 * kDeg, INFINITY));
  EXPECT_TRUE(std::isfinite(o.command_rad));
  o = c.update(seen(std::nan(""), 5 * kDeg, 0.0));
  EXPECT_TRUE(std::isfinite(o.command_rad));
  o = c.update(seen(0.05, 50 * kDeg, 0.0));  // older than the last frame: no time, no move
  EXPECT_NEAR(o.command_rad, before, kTol);
}

TEST(PanController, InvalidParametersAreNamed)
{
  PanControllerParams p;
  p.max_rate_rps = 0.0;
  EXPECT_NE(p.validate().find("max_rate_rps"), std::string::npos);
  EXPECT_THROW(PanController{ p }, std::invalid_argument);
  p = PanControllerParams();
  p.limit_rad = 4.0;
  EXPECT_NE(p.validate().find("limit_rad"), std::string::npos);
  p = PanControllerParams();
  p.deadband_rad = -0.1;
  EXPECT_NE(p.validate().find("deadband_rad"), std::string::npos);
  EXPECT_TRUE(PanControllerParams().validate().empty());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
