// LeaderTrack: the constant-acceleration filter against analytic leader motions, and its gate.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "convoy_planner/leader_track.h"

using convoy_planner::LeaderTrack;
using convoy_planner::LeaderTrackParams;

namespace
{
constexpr double kDt = 1.0 / 30.0;  // the camera's frame period, s
}

TEST(LeaderTrack, ConstantSpeedIsFollowedExactly)
{
  LeaderTrack tr;
  const Eigen::Vector2d v(0.3, 0.4);  // 0.5 m/s
  for (int k = 0; k <= 300; ++k)
    ASSERT_TRUE(tr.update(k * kDt, Eigen::Vector2d(1.0, 2.0) + v * (k * kDt)));
  EXPECT_NEAR(tr.speed(), 0.5, 1e-3);
  EXPECT_NEAR(tr.accelAlong(), 0.0, 1e-2);
  EXPECT_NEAR((tr.position() - (Eigen::Vector2d(1.0, 2.0) + v * 10.0)).norm(), 0.0, 1e-4);
  EXPECT_NEAR((tr.predict(11.0) - (Eigen::Vector2d(1.0, 2.0) + v * 11.0)).norm(), 0.0, 2e-3);
}

TEST(LeaderTrack, BrakingIsSeenWithinAFewFrames)
{
  // 0.5 m/s along x, braking at 0.25 m/s^2 from t = 3 s (noise-free measurements)
  LeaderTrack tr;
  auto x = [](double t) { return t < 3.0 ? 0.5 * t : 1.5 + 0.5 * (t - 3.0) - 0.125 * (t - 3.0) * (t - 3.0); };
  for (int k = 0; k * kDt < 3.0; ++k)
    tr.update(k * kDt, Eigen::Vector2d(x(k * kDt), 0.0));
  int k = static_cast<int>(std::ceil(3.0 / kDt));
  int frames_to_see = -1;
  for (int i = 0; i < 30; ++i, ++k)  // 1 s of braking (the leader stops after 2 s)
  {
    ASSERT_TRUE(tr.update(k * kDt, Eigen::Vector2d(x(k * kDt), 0.0)));
    if (frames_to_see < 0 && tr.accelAlong() < -0.125)
      frames_to_see = i + 1;
  }
  ASSERT_GT(frames_to_see, 0) << "never saw the braking";
  EXPECT_LE(frames_to_see, 20) << "half the deceleration seen after " << frames_to_see << " frames";
  EXPECT_NEAR(tr.accelAlong(), -0.25, 0.05);
  const double t = (k - 1) * kDt;
  EXPECT_NEAR(tr.speed(), 0.5 - 0.25 * (t - 3.0), 0.01);
}

TEST(LeaderTrack, NoisyMeasurementsAreNotRefusedAndTheSpeedIsSmooth)
{
  LeaderTrackParams p;
  p.sigma_m = 0.02;
  LeaderTrack tr(p);
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 0.02);
  double sq = 0.0;
  int counted = 0;
  for (int k = 0; k < 3000; ++k)  // 100 s on a 2.75 m circle at 0.2 m/s
  {
    const double t = k * kDt, a = 0.2 * t / 2.75;
    const Eigen::Vector2d truth(2.75 * std::sin(a), 2.75 * (1.0 - std::cos(a)));
    tr.update(t, truth + Eigen::Vector2d(n(rng), n(rng)));
    if (k > 150)
    {
      sq += (tr.speed() - 0.2) * (tr.speed() - 0.2);
      ++counted;
    }
  }
  EXPECT_EQ(tr.refused(), 0u) << "a leader on its path measured with its noise is never refused";
  EXPECT_LT(std::sqrt(sq / counted), 0.05) << "speed RMS error, m/s";
}

TEST(LeaderTrack, AJumpToAnotherVehicleIsRefused)
{
  LeaderTrack tr;
  for (int k = 0; k < 90; ++k)
    tr.update(k * kDt, Eigen::Vector2d(0.2 * k * kDt, 0.0));
  // the next frame measures the vehicle one metre further on (an identity swap)
  EXPECT_FALSE(tr.update(90 * kDt, Eigen::Vector2d(0.2 * 90 * kDt + 1.0, 0.0)));
  EXPECT_GT(tr.lastNis(), tr.params().gate_nis);
  EXPECT_EQ(tr.refused(), 1u);
  // and it keeps refusing it while the true leader's measurements pass
  EXPECT_FALSE(tr.update(91 * kDt, Eigen::Vector2d(0.2 * 91 * kDt + 1.0, 0.0)));
  EXPECT_TRUE(tr.update(92 * kDt, Eigen::Vector2d(0.2 * 92 * kDt, 0.0)));
  EXPECT_NEAR(tr.speed(), 0.2, 0.01) << "the refused ones did not move the track";
}

TEST(LeaderTrack, TheSameFrameTwiceIsOneMeasurement)
{
  LeaderTrack tr;
  tr.update(0.0, Eigen::Vector2d(0, 0));
  tr.update(kDt, Eigen::Vector2d(0.01, 0));
  const std::size_t n = tr.accepted();
  EXPECT_TRUE(tr.update(kDt, Eigen::Vector2d(5.0, 5.0))) << "the first decision for that stamp";
  EXPECT_EQ(tr.accepted(), n);
  EXPECT_NEAR(tr.position().x(), 0.01, 0.01);
}

TEST(LeaderTrack, ALateMeasurementIsGatedAtItsTimeAndChangesNothing)
{
  // 0.2 m/s along x; the frame at k = 60 arrives after the frames up to 65 (it waited for tf)
  LeaderTrack tr;
  auto truth = [](int k) { return Eigen::Vector2d(0.2 * k * kDt, 0.0); };
  for (int k = 0; k <= 65; ++k)
  {
    if (k != 60)
    {
      ASSERT_TRUE(tr.update(k * kDt, truth(k)));
    }
  }
  const Eigen::Vector2d pos = tr.position(), vel = tr.velocity();
  const std::size_t accepted = tr.accepted();
  EXPECT_TRUE(tr.update(60 * kDt, truth(60))) << "where the leader was then: accepted";
  EXPECT_LT(tr.lastNis(), 1.0);
  EXPECT_EQ(tr.accepted(), accepted + 1);
  EXPECT_EQ((tr.position() - pos).norm(), 0.0) << "a late measurement does not move the track";
  EXPECT_EQ((tr.velocity() - vel).norm(), 0.0);
  // a late one that is not where the leader was (another plate, 1 m on) is refused
  EXPECT_FALSE(tr.update(59.5 * kDt, truth(60) + Eigen::Vector2d(1.0, 0.0)));
  EXPECT_GT(tr.lastNis(), tr.params().gate_nis);
  // the same stamps again: the same answers
  EXPECT_TRUE(tr.update(60 * kDt, truth(60) + Eigen::Vector2d(1.0, 0.0)));
  EXPECT_FALSE(tr.update(59.5 * kDt, truth(60)));
}

TEST(LeaderTrack, AMeasurementOlderThanLateSIsRefused)
{
  LeaderTrackParams p;
  p.late_s = 0.5;
  LeaderTrack tr(p);
  for (int k = 0; k <= 60; ++k)  // 2 s
    ASSERT_TRUE(tr.update(k * kDt, Eigen::Vector2d(0.2 * k * kDt, 0.0)));
  EXPECT_TRUE(tr.update(1.61, Eigen::Vector2d(0.322, 0.0)))
      << "0.39 s late, on the path (not a frame time: those are remembered)";
  EXPECT_FALSE(tr.update(1.39, Eigen::Vector2d(0.278, 0.0))) << "0.61 s late: older than late_s";
  p.late_s = 0.0;
  EXPECT_NE(p.validate().find("leader_late_s = 0 s"), std::string::npos) << p.validate();
}

TEST(LeaderTrack, ALongSilenceStartsANewTrack)
{
  LeaderTrackParams p;
  p.reinit_s = 2.0;
  LeaderTrack tr(p);
  for (int k = 0; k < 30; ++k)
    tr.update(k * kDt, Eigen::Vector2d(0.0, 0.0));
  EXPECT_FALSE(tr.update(1.5, Eigen::Vector2d(3.0, 0.0))) << "3 m in 0.5 s: not the leader";
  EXPECT_TRUE(tr.update(1.0 + 2.5, Eigen::Vector2d(3.0, 0.0))) << "after reinit_s: a new track";
  EXPECT_NEAR(tr.position().x(), 3.0, 1e-9);
}

TEST(LeaderTrack, BadInputIsRefused)
{
  LeaderTrack tr;
  EXPECT_FALSE(tr.update(NAN, Eigen::Vector2d(0, 0)));
  EXPECT_FALSE(tr.update(0.0, Eigen::Vector2d(NAN, 0)));
  EXPECT_FALSE(tr.initialized());
  EXPECT_TRUE(tr.update(1.0, Eigen::Vector2d(0, 0)));
  EXPECT_FALSE(tr.update(0.5, Eigen::Vector2d(0, 0))) << "time before the last accepted one";
  LeaderTrackParams p;
  p.sigma_m = 0.0;
  EXPECT_NE(p.validate().find("leader_sigma_m = 0 m"), std::string::npos) << p.validate();
  p = LeaderTrackParams();
  p.gate_nis = NAN;
  EXPECT_THROW(LeaderTrack{ p }, std::invalid_argument);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
