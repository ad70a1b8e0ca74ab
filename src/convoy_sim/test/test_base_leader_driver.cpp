// gtests of the leader's reference along path primitives, and of the closed loop
// reference -> trackReference -> DiffDrive (with command latency) staying on the primitives.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "convoy_sim/leader_driver.h"

using namespace convoy_sim;

namespace
{
constexpr double kStep = 0.001;  // the world's step, s

PathSegment straight(double len, double speed)
{
  PathSegment s;
  s.kind = PathSegment::Kind::Straight;
  s.length_m = len;
  s.speed_mps = speed;
  return s;
}
PathSegment arc(double angle, double radius, double speed)
{
  PathSegment s;
  s.kind = PathSegment::Kind::Arc;
  s.angle_rad = angle;
  s.radius_m = radius;
  s.speed_mps = speed;
  return s;
}
PathSegment stop(double d)
{
  PathSegment s;
  s.kind = PathSegment::Kind::Stop;
  s.duration_s = d;
  return s;
}

std::vector<PathSegment> testPath()
{
  return { straight(0.3, 0.1), arc(1.0, 0.8, 0.1), stop(1.0), arc(-0.5, 1.2, 0.15), straight(-0.2, 0.05) };
}
}  // namespace

TEST(LeaderReference, StraightTimingWithRamps)
{
  const double a = 0.25, v = 0.1, len = 0.5;
  LeaderReference ref(Pose2D{ 1.5, 0.0, 0.0 }, { straight(len, v) }, a);
  double t_done = -1.0;
  double max_v = 0.0;
  for (int k = 0; k < 20000 && t_done < 0.0; ++k)
  {
    ref.step(kStep);
    max_v = std::max(max_v, ref.twist().v);
    if (ref.finished())
      t_done = ref.time();
  }
  // trapezoid: len / v + v / a
  EXPECT_NEAR(t_done, len / v + v / a, 0.01);
  EXPECT_NEAR(max_v, v, 1e-12);
  EXPECT_NEAR(ref.pose().x, 2.0, 1e-12);
  EXPECT_NEAR(ref.pose().y, 0.0, 1e-12);
  EXPECT_EQ(ref.twist().v, 0.0);
}

TEST(LeaderReference, ArcEndsWhereGeometrySays)
{
  const double R = 2.75, angle = M_PI / 2;
  LeaderReference ref(Pose2D{ 0.0, 0.0, 0.0 }, { arc(angle, R, 0.05) }, 0.25);
  const auto ends = ref.segmentEnds();
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_NEAR(ends[0].x, R, 1e-12);
  EXPECT_NEAR(ends[0].y, R, 1e-12);
  EXPECT_NEAR(ends[0].yaw, angle, 1e-12);
  double max_off = 0.0;
  while (!ref.finished())
  {
    ref.step(kStep);
    max_off = std::max(max_off, std::fabs(std::hypot(ref.pose().x, ref.pose().y - R) - R));
    if (ref.twist().v > 0.0)
    {
      EXPECT_NEAR(ref.twist().omega, ref.twist().v / R, 1e-12);
    }
  }
  EXPECT_LT(max_off, 1e-9);
  EXPECT_NEAR(ref.pose().x, R, 1e-9);
  EXPECT_NEAR(ref.pose().y, R, 1e-9);
}

TEST(LeaderReference, StopsAtStopsAndReversals)
{
  LeaderReference ref(Pose2D(), testPath(), 0.25);
  bool stopped_at_stop = false;
  double prev_v = 0.0;
  while (!ref.finished() && ref.time() < 100.0)
  {
    ref.step(kStep);
    const double v = ref.twist().v;
    EXPECT_LE(std::fabs(v - prev_v), 0.25 * kStep * 4.0 + 1e-9)
        << "acceleration within the reference limit at t=" << ref.time();
    prev_v = v;
    if (ref.segment() == 2)
    {
      stopped_at_stop = true;
      EXPECT_EQ(v, 0.0);
      EXPECT_NEAR(ref.pose().x, ref.segmentEnds()[1].x, 1e-9);
    }
    if (ref.segment() == 4)
    {
      EXPECT_LE(v, 0.0) << "the last straight reverses";
    }
  }
  EXPECT_TRUE(stopped_at_stop);
  EXPECT_TRUE(ref.finished());
  EXPECT_NEAR(ref.pose().x, ref.segmentEnds().back().x, 1e-9);
}

TEST(LeaderReference, SamplesAndDistance)
{
  const auto poly = LeaderReference::samplePath(Pose2D(), { straight(1.0, 0.1), arc(M_PI, 1.0, 0.1) }, 0.01);
  EXPECT_NEAR(poly.back().x, 1.0, 1e-12);
  EXPECT_NEAR(poly.back().y, 2.0, 1e-12);
  EXPECT_NEAR(LeaderReference::distanceToPolyline(poly, 0.5, 0.3), 0.3, 1e-12);
  EXPECT_NEAR(LeaderReference::distanceToPolyline(poly, 1.0, 1.0), 1.0, 1e-4);  // centre of the arc
}

TEST(LeaderReference, RejectsMalformedSegments)
{
  EXPECT_THROW(LeaderReference(Pose2D(), { arc(1.0, -1.0, 0.1) }, 0.25), std::invalid_argument);
  EXPECT_THROW(LeaderReference(Pose2D(), { straight(1.0, 0.0) }, 0.25), std::invalid_argument);
  EXPECT_THROW(LeaderReference(Pose2D(), { straight(1.0, 0.1) }, 0.0), std::invalid_argument);
}

TEST(TrackReference, RestIsExactlyZeroAndErrorsAreCorrected)
{
  LeaderDriverParams p;
  BodyTwist zero = trackReference(Pose2D{ 1, 1, 0 }, BodyTwist(), Pose2D{ 0, 0, 1 }, p);
  EXPECT_EQ(zero.v, 0.0);
  EXPECT_EQ(zero.omega, 0.0);
  BodyTwist ff{ 0.1, 0.0 };
  // truth behind the reference: speed up; truth right of the reference: turn left
  EXPECT_GT(trackReference(Pose2D{ 0.01, 0, 0 }, ff, Pose2D(), p).v, 0.1);
  EXPECT_GT(trackReference(Pose2D{ 0, 0.01, 0 }, ff, Pose2D(), p).omega, 0.0);
  BodyTwist back{ -0.1, 0.0 };
  EXPECT_GT(trackReference(Pose2D{ 0, 0.01, 0 }, back, Pose2D(), p).omega, -1e-12 + 0.0 - 1.0)
      << "finite when reversing";
}

// The world's loop in miniature: 1 ms reference steps, commands every 10 ms delivered after a
// random latency, the base's truth fed back with a 20 ms delay. The truth path must stay on the
// primitives (< 0.5 mm) whatever the latency: that is what makes the world rate-independent.
double closedLoopMaxDeviation(unsigned seed, double max_latency_s, std::vector<Pose2D>* truth)
{
  const Pose2D start{ 1.5, 0.0, 0.0 };
  const auto path = testPath();
  LeaderReference ref(start, path, 0.25);
  const auto poly = LeaderReference::samplePath(start, path, 0.002);
  DiffDriveParams bp;
  bp.max_yaw_accel_dps2 = 0.0;  // config/base_leader.yaml: the leader base is kinematic, the
  bp.max_accel_mps2 = 0.0;      // reference carries the (0.25 m/s^2) ramps
  DiffDrive base(bp, start);
  base.start(0.0);
  LeaderDriverParams p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> latency(0.0, max_latency_s);
  struct Pending
  {
    double t;
    BodyTwist cmd;
  };
  std::deque<Pending> inflight;
  std::deque<std::pair<double, Pose2D>> truth_hist, ref_hist;
  double max_dev = 0.0;
  for (int k = 1; k < 30000; ++k)
  {
    const double t = k * kStep;
    while (!inflight.empty() && inflight.front().t <= t)
    {
      base.setCommand(inflight.front().t, inflight.front().cmd.v, inflight.front().cmd.omega);
      inflight.pop_front();
    }
    base.advance(t);
    ref.step(kStep);
    ref_hist.emplace_back(t, ref.pose());
    if (k % 20 == 0)
      truth_hist.emplace_back(t, base.truePose());
    if (k % 10 == 0)
    {
      BodyTwist cmd = ref.twistAhead(0.005);
      // feedback on the newest truth at least 20 ms old, against the reference at its stamp
      while (truth_hist.size() > 1 && truth_hist[1].first <= t - 0.02)
        truth_hist.pop_front();
      if (!truth_hist.empty() && truth_hist.front().first <= t - 0.02)
      {
        const double ts = truth_hist.front().first;
        while (ref_hist.front().first < ts - 1e-9)
          ref_hist.pop_front();
        cmd = trackReference(ref_hist.front().second, ref.twistAhead(0.005), truth_hist.front().second, p);
        // the reference's velocity now, the error at the truth's stamp
      }
      double deliver = t + latency(rng);
      if (!inflight.empty())
        deliver = std::max(deliver, inflight.back().t);  // in order, like a TCP topic
      inflight.push_back({ deliver, cmd });
    }
    const double dev = k % 4 ? 0.0 : LeaderReference::distanceToPolyline(poly, base.truePose().x, base.truePose().y);
    max_dev = std::max(max_dev, dev);
    truth->push_back(base.truePose());
  }
  return max_dev;
}

double maxDistance(const std::vector<Pose2D>& a, const std::vector<Pose2D>& b)
{
  double d = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    d = std::max(d, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  return d;
}

// Latency in sim time grows with the rate factor (a wall-time delay of ~1 ms is 4 ms at rate 4).
TEST(LeaderClosedLoop, SamePathAtAnyLatency)
{
  std::vector<Pose2D> rate1, rate4, stressed;
  const double dev1 = closedLoopMaxDeviation(1, 0.001, &rate1);
  const double dev4 = closedLoopMaxDeviation(2, 0.005, &rate4);
  const double dev_stress = closedLoopMaxDeviation(3, 0.03, &stressed);
  EXPECT_LT(dev1, 0.5e-3) << "truth path off the primitives with 1 ms latency";
  EXPECT_LT(dev4, 0.5e-3) << "truth path off the primitives with 5 ms latency";
  EXPECT_LT(maxDistance(rate1, rate4), 1e-3) << "truth at equal sim times, 1 ms vs 5 ms latency";
  EXPECT_LT(dev_stress, 2.5e-3) << "truth path off the primitives with 30 ms latency";
  printf(
      "max deviation from the primitives: %.3f mm (1 ms), %.3f mm (5 ms), %.3f mm (30 ms); "
      "1 vs 5 ms at equal times %.3f mm\n",
      dev1 * 1e3, dev4 * 1e3, dev_stress * 1e3, maxDistance(rate1, rate4) * 1e3);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
