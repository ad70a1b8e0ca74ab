// gtests of the metrics core with analytic answers (DESIGN.md "Metrics").
#include <gtest/gtest.h>

#include <cmath>

#include "convoy_sim/metrics.h"

using convoy_sim::FollowerMetrics;
using convoy_sim::FollowerSample;
using convoy_sim::LeaderPath;
using convoy_sim::MetricsParams;
using convoy_sim::Obstacle;
using Eigen::Vector2d;

namespace
{
constexpr double kTol = 1e-9;
constexpr double kChordTol = 1e-4;  // polyline vs true circle with 1 cm spacing on r = 2.75 m

/// Leader on a CCW circle of radius r centred on (0, r), starting at the origin heading +x.
LeaderPath circleLeader(double r, double angle, double step = 0.005)
{
  LeaderPath path;
  for (double a = 0.0; a <= angle + 1e-12; a += step / r)
    path.add(Vector2d(r * std::sin(a), r - r * std::cos(a)), a);
  return path;
}

FollowerSample at(double t, const Vector2d& truth)
{
  FollowerSample s;
  s.t_s = t;
  s.truth = truth;
  return s;
}
}  // namespace

// A sample brought to the row time by its own twist: a straight line exactly, an arc to second
// order in omega dt, never more than max_dt either way.
TEST(AlignToTime, StraightArcAndClamp)
{
  convoy_sim::TimedPose p;
  p.x = 1.0;
  p.y = 2.0;
  p.yaw = M_PI / 2.0;
  p.t = 10.0;
  p.v = 0.5;
  const convoy_sim::TimedPose a = convoy_sim::alignToTime(p, 10.04, 0.1);
  EXPECT_NEAR(a.x, 1.0, kTol);
  EXPECT_NEAR(a.y, 2.0 + 0.5 * 0.04, kTol);
  EXPECT_NEAR(a.t, 10.04, kTol);
  const convoy_sim::TimedPose back = convoy_sim::alignToTime(p, 9.98, 0.1);
  EXPECT_NEAR(back.y, 2.0 - 0.5 * 0.02, kTol) << "earlier rows go back along the twist";
  const convoy_sim::TimedPose far = convoy_sim::alignToTime(p, 12.0, 0.1);
  EXPECT_NEAR(far.y, 2.0 + 0.5 * 0.1, kTol) << "clamped to max_dt";
  // on the 2.75 m circle at 0.5 m/s, 33 ms: the exact arc endpoint within 1e-6 m
  convoy_sim::TimedPose c;
  c.v = 0.5;
  c.omega = 0.5 / 2.75;
  const double dt = 1.0 / 30.0, phi = c.omega * dt;
  const convoy_sim::TimedPose q = convoy_sim::alignToTime(c, dt, 0.1);
  EXPECT_NEAR(q.x, 2.75 * std::sin(phi), 1e-6);
  EXPECT_NEAR(q.y, 2.75 * (1.0 - std::cos(phi)), 1e-6);
  EXPECT_NEAR(q.yaw, phi, kTol);
}

TEST(MetricsParams, ValidateNamesTheParameter)
{
  MetricsParams p;
  EXPECT_NO_THROW(p.validate());
  p.footprint_radius_m = -1.0;
  try
  {
    p.validate();
    FAIL() << "negative footprint accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("footprint_radius_m"), std::string::npos) << e.what();
  }
}

TEST(BoxClearance, OutsideInsideAndCorner)
{
  Obstacle b;
  b.x = 2.0;
  b.y = 0.0;
  b.size_x = 1.0;
  b.size_y = 2.0;
  EXPECT_NEAR(convoy_sim::boxDistance(b, Vector2d(0.0, 0.0)), 1.5, kTol);                   // in front of the -x face
  EXPECT_NEAR(convoy_sim::boxDistance(b, Vector2d(2.0, 3.0)), 2.0, kTol);                   // beside the +y face
  EXPECT_NEAR(convoy_sim::boxDistance(b, Vector2d(3.5, 4.0)), std::hypot(1.0, 3.0), kTol);  // past a corner
  EXPECT_NEAR(convoy_sim::boxDistance(b, Vector2d(2.0, 0.0)), -0.5, kTol);  // centre: 0.5 to the x faces
  EXPECT_NEAR(convoy_sim::footprintClearance(b, Vector2d(0.0, 0.0), 0.25), 1.25, kTol);
}

TEST(BoxClearance, RotatedBox)
{
  Obstacle b;
  b.x = 0.0;
  b.y = 0.0;
  b.yaw = M_PI / 4;
  b.size_x = 2.0;
  b.size_y = 2.0;
  // the box's corner points along +x at distance sqrt(2)
  EXPECT_NEAR(convoy_sim::boxDistance(b, Vector2d(3.0, 0.0)), 3.0 - std::sqrt(2.0), kTol);
}

TEST(LeaderPathTest, StraightLineDistanceAndArcLength)
{
  LeaderPath path;
  for (int i = 0; i <= 100; ++i)
    path.add(Vector2d(0.02 * i, 0.0), 0.0);
  EXPECT_NEAR(path.length(), 2.0, kTol);
  const auto p = path.project(Vector2d(1.3, 0.1));
  EXPECT_NEAR(p.distance, 0.1, kTol);
  EXPECT_NEAR(p.s, 1.3, kTol);
  // behind the start: on the backwards extension, negative arc length, zero deviation
  const auto q = path.project(Vector2d(-0.7, -0.2));
  EXPECT_NEAR(q.distance, 0.2, kTol);
  EXPECT_NEAR(q.s, -0.7, kTol);
}

TEST(LeaderPathTest, SmallMovesAreKeptAsTheTip)
{
  LeaderPath path;
  path.add(Vector2d(0.0, 0.0), 0.0);
  path.add(Vector2d(0.004, 0.0), 0.0);  // under the spacing
  EXPECT_NEAR(path.length(), 0.004, kTol);
}

TEST(FollowerMetricsTest, FollowerOnTheCircleHasZeroDeviationAndOffsetGivesOffset)
{
  const double r = 2.75;
  const LeaderPath leader = circleLeader(r, M_PI);
  FollowerMetrics on("on", 1.0, {});
  FollowerMetrics off("off", 1.0, {});
  const Vector2d centre(0.0, r);
  for (int k = 0; k <= 50; ++k)
  {
    const double a = 0.05 + 0.05 * k;  // along the circle, inside the leader's arc
    const Vector2d radial(std::sin(a), -std::cos(a));
    FollowerSample s = at(0.1 * k, centre + r * radial);
    s.odom = Vector2d(0.0, 0.0);
    s.desired = Vector2d(0.0, 0.0);  // desired error 0: counting starts at once
    const auto row = on.update(s, leader);
    ASSERT_TRUE(row.path_deviation);
    EXPECT_NEAR(*row.path_deviation, 0.0, kChordTol);
    s.truth = centre + (r + 0.1) * radial;  // 0.1 m outside the circle
    const auto row2 = off.update(s, leader);
    EXPECT_NEAR(*row2.path_deviation, 0.1, kChordTol);
  }
  EXPECT_NEAR(*on.summary().rms_path_deviation_m, 0.0, kChordTol);
  EXPECT_NEAR(*off.summary().rms_path_deviation_m, 0.1, kChordTol);
  EXPECT_NEAR(*off.summary().max_path_deviation_m, 0.1, kChordTol);
}

TEST(FollowerMetricsTest, GapOnAStraightLine)
{
  LeaderPath leader;
  FollowerMetrics m("f", 1.0, {});
  // leader from x = 1.5 at 0.1 m/s, follower from 0 at 0.1 m/s: gap 1.5, error 0.5 throughout
  for (int k = 0; k <= 100; ++k)
  {
    const double t = 0.1 * k;
    leader.add(Vector2d(1.5 + 0.1 * t, 0.0), 0.0);
    const auto row = m.update(at(t, Vector2d(0.1 * t, 0.05)), leader);
    ASSERT_TRUE(row.gap_error);
    EXPECT_NEAR(*row.gap_error, 0.5, 1e-9) << "t = " << t;
  }
  EXPECT_NEAR(*m.summary().rms_gap_error_m, 0.5, 1e-9);
  EXPECT_NEAR(*m.summary().final_gap_error_m, 0.5, 1e-9);
}

TEST(FollowerMetricsTest, TimeHeadwayGapIsAgainstTheFollowersPolicy)
{
  // issue 16: a follower on time headway h is measured against follow distance + h * its true speed
  LeaderPath leader;
  FollowerMetrics m("f", 1.0, {});
  m.setTimeHeadway(2.0);
  for (int k = 0; k <= 100; ++k)
  {
    const double t = 0.1 * k;
    leader.add(Vector2d(1.5 + 0.1 * t, 0.0), 0.0);
    FollowerSample s = at(t, Vector2d(0.1 * t, 0.05));
    s.truth_speed = 0.1;
    const auto row = m.update(s, leader);
    ASSERT_TRUE(row.gap_error);
    EXPECT_NEAR(*row.gap_error, 1.5 - 1.0 - 2.0 * 0.1, 1e-9) << "t = " << t;  // gap - d0 - h v
  }
  FollowerMetrics reversing("r", 1.0, {});
  reversing.setTimeHeadway(2.0);
  LeaderPath still;
  still.add(Vector2d(1.5, 0.0), 0.0);
  FollowerSample s = at(0.0, Vector2d(0.0, 0.0));
  s.truth_speed = -0.2;  // a reversing follower's policy gap is d0, not shorter
  EXPECT_NEAR(*reversing.update(s, still).gap_error, 0.5, 1e-9);
  EXPECT_THROW(m.setTimeHeadway(-1.0), std::invalid_argument);
}

TEST(FollowerMetricsTest, GapAlongAFullCircleDoesNotJumpToTheFirstLap)
{
  const double r = 1.0;
  const LeaderPath leader = circleLeader(r, 2.0 * M_PI + 2.0, 0.002);  // more than one lap
  const double total = leader.length();
  FollowerMetrics m("f", 1.0, {});
  // follower walks the circle 1.0 m of arc behind the leader's final position, arriving from the start
  std::optional<double> last;
  for (double s = -0.5; s <= total - 1.0; s += 0.01)
  {
    const double a = s / r;
    const Vector2d p = s < 0.0 ? Vector2d(s, 0.0) : Vector2d(r * std::sin(a), r - r * std::cos(a));
    last = m.update(at(s + 1.0, p), leader).gap_error;
  }
  ASSERT_TRUE(last);
  EXPECT_NEAR(*last, 0.0, 0.02) << "follower 1 m of arc behind the leader on its second lap";
}

TEST(FollowerMetricsTest, DesiredErrorCountsFromTheFirstInstantBelow5cm)
{
  LeaderPath leader;
  leader.add(Vector2d(1.5, 0.0), 0.0);
  FollowerMetrics m("f", 1.0, {});
  const double errors[] = { 0.5, 0.3, 0.1, 0.04, 0.06, 0.02 };
  double t = 0.0;
  for (double e : errors)
  {
    FollowerSample s = at(t, Vector2d(0.0, 0.0));
    s.odom = Vector2d(0.0, 0.0);
    s.desired = Vector2d(0.0, e);
    m.update(s, leader);
    t += 0.05;
  }
  const auto sum = m.summary();
  ASSERT_TRUE(sum.rms_desired_error_m);
  EXPECT_NEAR(*sum.max_desired_error_m, 0.06, kTol) << "the catch-up (0.5, 0.3, 0.1) is excluded";
  EXPECT_NEAR(*sum.rms_desired_error_m, std::sqrt((0.04 * 0.04 + 0.06 * 0.06 + 0.02 * 0.02) / 3.0), kTol);
  ASSERT_TRUE(sum.settle_time_s);
  EXPECT_NEAR(*sum.settle_time_s, 0.15, kTol);
  // path deviation counts from the same instant: 3 rows, all 1.5 m... the follower is on the extension (0 m)
  EXPECT_NEAR(*sum.max_path_deviation_m, 0.0, kTol);
}

TEST(FollowerMetricsTest, NothingPublishedGivesNulls)
{
  LeaderPath leader;  // the leader never published either
  FollowerMetrics m("f", 1.0, {});
  FollowerSample s;
  s.t_s = 1.0;
  const auto row = m.update(s, leader);
  EXPECT_FALSE(row.desired_error);
  EXPECT_FALSE(row.path_deviation);
  EXPECT_FALSE(row.gap_error);
  EXPECT_FALSE(row.clearance);
  const auto sum = m.summary();
  EXPECT_FALSE(sum.rms_desired_error_m);
  EXPECT_FALSE(sum.max_desired_error_m);
  EXPECT_FALSE(sum.rms_path_deviation_m);
  EXPECT_FALSE(sum.rms_gap_error_m);
  EXPECT_FALSE(sum.min_clearance_m);
  EXPECT_FALSE(sum.target_lost_s);
  EXPECT_FALSE(sum.breadcrumbs_accepted);
  EXPECT_FALSE(sum.settle_time_s);
  EXPECT_EQ(sum.collisions, 0);
}

TEST(FollowerMetricsTest, NoSettleMeansNoDesiredErrorAndNoDeviation)
{
  LeaderPath leader;
  leader.add(Vector2d(1.5, 0.0), 0.0);
  FollowerMetrics m("f", 1.0, {});
  FollowerSample s = at(0.0, Vector2d(0.0, 0.0));
  s.odom = Vector2d(0.0, 0.0);
  s.desired = Vector2d(0.0, 0.2);
  const auto row = m.update(s, leader);
  ASSERT_TRUE(row.desired_error);  // the row has it ...
  EXPECT_NEAR(*row.desired_error, 0.2, kTol);
  EXPECT_FALSE(m.summary().rms_desired_error_m);  // ... the summary does not count it
  EXPECT_FALSE(m.summary().rms_path_deviation_m);
  EXPECT_TRUE(m.summary().rms_gap_error_m);  // the gap error needs no planner
}

TEST(FollowerMetricsTest, ClearanceAndCollisionsCountContacts)
{
  Obstacle b;
  b.x = 2.0;
  b.y = 0.0;
  b.size_x = 1.0;
  b.size_y = 1.0;
  LeaderPath leader;
  leader.add(Vector2d(5.0, 0.0), 0.0);
  FollowerMetrics m("f", 1.0, { b });
  const double xs[] = { 0.0, 1.0, 1.3, 1.0, 1.4, 0.0 };  // 1.3 and 1.4: footprint touches the box face at 1.5
  double t = 0.0;
  for (double x : xs)
  {
    const auto row = m.update(at(t, Vector2d(x, 0.0)), leader);
    ASSERT_TRUE(row.clearance);
    EXPECT_NEAR(*row.clearance, 1.5 - x - 0.25, kTol);
    t += 0.1;
  }
  EXPECT_NEAR(*m.summary().min_clearance_m, 1.5 - 1.4 - 0.25, kTol);
  EXPECT_EQ(m.summary().collisions, 2);
}

TEST(FollowerMetricsTest, TargetLostTimeAndCrumbs)
{
  LeaderPath leader;
  FollowerMetrics m("f", 1.0, {});
  const int status[] = { 1, 1, 2, 2, 2, 1, 1 };  // lost from t = 0.2 to t = 0.5
  for (int k = 0; k < 7; ++k)
  {
    FollowerSample s;
    s.t_s = 0.1 * k;
    s.snake_status = status[k];
    s.crumbs_accepted = static_cast<unsigned>(k);
    m.update(s, leader);
  }
  EXPECT_NEAR(*m.summary().target_lost_s, 0.3, kTol);
  EXPECT_EQ(*m.summary().breadcrumbs_accepted, 6u);
}

TEST(FollowerMetricsTest, TimeGoingBackwardsIsIgnored)
{
  LeaderPath leader;
  leader.add(Vector2d(1.0, 0.0), 0.0);
  FollowerMetrics m("f", 1.0, {});
  EXPECT_TRUE(m.update(at(1.0, Vector2d(0.0, 0.0)), leader).gap_error);
  EXPECT_FALSE(m.update(at(0.5, Vector2d(0.0, 0.0)), leader).gap_error);
  EXPECT_FALSE(m.update(at(1.0, Vector2d(0.0, 0.0)), leader).gap_error);
  EXPECT_TRUE(m.update(at(1.5, Vector2d(0.0, 0.0)), leader).gap_error);
}

// ---- convoys: vehicle contacts, identity, leader path, string stability -----------------------
TEST(BodyGap, ApartTouchingAndOverlapping)
{
  using convoy_sim::Pose2D;
  const double L = 0.511, W = 0.425;
  // one behind the other on a line: centres 1 m apart -> 1 - L apart
  EXPECT_NEAR(convoy_sim::bodyGap(Pose2D{ 0, 0, 0 }, Pose2D{ 1, 0, 0 }, L, W), 1.0 - L, 1e-12);
  // side by side, 1 m between centres: 1 - W
  EXPECT_NEAR(convoy_sim::bodyGap(Pose2D{ 0, 0, 0 }, Pose2D{ 0, 1, 0 }, L, W), 1.0 - W, 1e-12);
  // diagonal, corner to corner
  const double dx = 1.0 - L, dy = 1.0 - W;
  EXPECT_NEAR(convoy_sim::bodyGap(Pose2D{ 0, 0, 0 }, Pose2D{ 1, 1, 0 }, L, W), std::hypot(dx, dy), 1e-12);
  // touching, then overlapping by 10 cm
  EXPECT_NEAR(convoy_sim::bodyGap(Pose2D{ 0, 0, 0 }, Pose2D{ L, 0, 0 }, L, W), 0.0, 1e-12);
  EXPECT_NEAR(convoy_sim::bodyGap(Pose2D{ 0, 0, 0 }, Pose2D{ L - 0.1, 0, 0 }, L, W), -0.1, 1e-12);
  // turned by 90 degrees, 1 m ahead: its side (W/2) faces our front (L/2)
  EXPECT_NEAR(convoy_sim::bodyGap(Pose2D{ 0, 0, 0 }, Pose2D{ 1, 0, M_PI / 2 }, L, W), 1.0 - 0.5 * L - 0.5 * W, 1e-12);
  // symmetric
  EXPECT_NEAR(convoy_sim::bodyGap(Pose2D{ 1, 2, 0.3 }, Pose2D{ 0, 0, -0.7 }, L, W),
              convoy_sim::bodyGap(Pose2D{ 0, 0, -0.7 }, Pose2D{ 1, 2, 0.3 }, L, W), 1e-12);
}

TEST(PlateInImage, PinholeOfTheMountedCamera)
{
  convoy_sim::Camera cam;  // 640x480, fx 835.235, mount x 0.1
  const convoy_sim::Pose2D self{ 0, 0, 0 };
  const auto ahead = convoy_sim::plateInImage(self, cam, convoy_sim::Pose2D{ 1.1, 0.0, 0.0 });
  ASSERT_TRUE(ahead);
  EXPECT_NEAR(ahead->x(), 320.0, 1e-9);
  EXPECT_NEAR(ahead->y(), 240.0, 1e-9);
  // 0.1 m to the left at 1 m from the camera: u = 320 - 835.235 * 0.1 / 1
  const auto left = convoy_sim::plateInImage(self, cam, convoy_sim::Pose2D{ 1.1, 0.1, 0.0 });
  EXPECT_NEAR(left->x(), 320.0 - 83.5235, 1e-9);
  // the follower turned left by 90 degrees: a plate on its world +y axis is straight ahead
  const auto turned = convoy_sim::plateInImage(convoy_sim::Pose2D{ 0, 0, M_PI / 2 }, cam,
                                               convoy_sim::Pose2D{ 0, 2, 0 });
  EXPECT_NEAR(turned->x(), 320.0, 1e-9);
  EXPECT_FALSE(convoy_sim::plateInImage(self, cam, convoy_sim::Pose2D{ -1.0, 0.0, 0.0 })) << "behind";
}

TEST(TrackedVehicle, TheNearestVisiblePlateUnderTheCentroid)
{
  using convoy_sim::Pose2D;
  convoy_sim::Camera cam;
  const Pose2D self{ 0, 0, 0 };
  // follower0 1 m ahead, the leader 2 m ahead on the same line: the leader's plate is behind
  // follower0's plate (0.12 m wide with its border), so a centroid on the image centre is on follower0
  const std::vector<std::pair<std::string, Pose2D>> line = { { "leader", Pose2D{ 2.1, 0.0, 0.0 } },
                                                             { "follower0", Pose2D{ 1.1, 0.0, 0.0 } } };
  EXPECT_EQ(*convoy_sim::trackedVehicle(self, cam, line, Vector2d(320.0, 240.0), 0.06), "follower0");
  // the leader 0.6 m to the side is in view: a centroid on its projection is on the leader
  const std::vector<std::pair<std::string, Pose2D>> aside = { { "leader", Pose2D{ 2.1, 0.6, 0.0 } },
                                                              { "follower0", Pose2D{ 1.1, 0.0, 0.0 } } };
  const double u_leader = 320.0 - cam.fx * 0.6 / 2.0;
  EXPECT_EQ(*convoy_sim::trackedVehicle(self, cam, aside, Vector2d(u_leader + 3.0, 240.0), 0.06), "leader");
  EXPECT_EQ(*convoy_sim::trackedVehicle(self, cam, aside, Vector2d(322.0, 240.0), 0.06), "follower0");
  EXPECT_FALSE(
      convoy_sim::trackedVehicle(self, cam, { { "behind", Pose2D{ -1.0, 0.0, 0.0 } } }, Vector2d(320.0, 240.0), 0.06));
  // in view: the leader aside, follower0; the leader right behind follower0 is hidden
  EXPECT_EQ(convoy_sim::visiblePlates(self, cam, aside, 0.06).size(), 2u);
  const auto hidden = convoy_sim::visiblePlates(self, cam, line, 0.06);
  ASSERT_EQ(hidden.size(), 1u);
  EXPECT_EQ(hidden[0], "follower0");
}

namespace
{
/// The nominal camera of `self` turned about the vertical by yaw_rad (the mount shaking), m / rad.
Eigen::Isometry3d shaken(const convoy_sim::Pose2D& self, const convoy_sim::Camera& cam, double yaw_rad)
{
  Eigen::Isometry3d T = convoy_sim::nominalCameraPose(self, cam);
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T.linear();
  return T;
}
}  // namespace

TEST(IdentityJudge, TheNominalCameraIsTheLevelMountAndThePoseOverloadAgrees)
{
  using convoy_sim::Pose2D;
  convoy_sim::Camera cam;
  const Pose2D self{ 0.3, -0.2, 0.4 };
  const Eigen::Isometry3d T = convoy_sim::nominalCameraPose(self, cam);
  // the optical axis along body x, level, at the mount
  EXPECT_NEAR((T.linear().col(2) - Eigen::Vector3d(std::cos(0.4), std::sin(0.4), 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(T.linear().col(1).z(), -1.0, 1e-12) << "optical y is down";
  EXPECT_NEAR(T.translation().z(), cam.mount_z, 1e-12);
  const Pose2D other{ 1.5, 0.4, 0.0 };
  const auto a = convoy_sim::plateInImage(self, cam, other), b = convoy_sim::plateInImage(T, cam, other);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR((*a - *b).norm(), 0.0, 1e-9);
  EXPECT_NEAR(a->y(), 240.0, 1e-9) << "a plate at the camera's height is on the middle row";
}

TEST(IdentityJudge, AShakingCameraIsNoSwapAndARealSwapIsStillCaught)
{
  using convoy_sim::Pose2D;
  convoy_sim::Camera cam;  // fx 835.235, mount x 0.1
  // follower1 at the origin tracks follower0 1 m ahead of its camera (u = 320); the leader 2.5 m ahead
  // of it and 0.18 m to the left projects at u = 320 - 835.235 * 0.18 / 2.5 = 259.9, 60 px apart (not
  // hidden: follower0's plate with its border covers +-50 px at 1 m). A peak of the thesis_hardware
  // mount's yaw shake (3.4 std at 0.2 m/s: std 0.74 deg), 2.5 deg to the right, moves both plates ~36 px left
  // in the image: follower0's plate lands nearer the leader's nominal projection than its own.
  const Pose2D self{ 0.0, 0.0, 0.0 };
  const std::vector<std::pair<std::string, Pose2D>> others = { { "leader", Pose2D{ 2.6, 0.18, 0.0 } },
                                                               { "follower0", Pose2D{ 1.1, 0.0, 0.0 } } };
  const double shake = -2.5 * M_PI / 180.0;
  const Eigen::Isometry3d real = shaken(self, cam, shake);
  const Vector2d on_follower0 = *convoy_sim::plateInImage(real, cam, others[1].second);
  const Vector2d on_leader = *convoy_sim::plateInImage(real, cam, others[0].second);
  EXPECT_NEAR(on_follower0.x(), 320.0 - cam.fx * std::tan(2.5 * M_PI / 180.0), 0.5);
  // the nominal camera is fooled (what the judge did before it knew the camera's real pose) ...
  EXPECT_EQ(*convoy_sim::trackedVehicle(self, cam, others, on_follower0, 0.06), "leader");
  // ... the real camera is not, and a contour truly on the leader's plate is still the leader (the
  // negative control: the judge still sees a real swap)
  EXPECT_EQ(*convoy_sim::trackedVehicle(real, cam, others, on_follower0, 0.06), "follower0");
  EXPECT_EQ(*convoy_sim::trackedVehicle(real, cam, others, on_leader, 0.06), "leader");

  // the same through FollowerMetrics: 4 s of a mount shaking +-2.5 deg at 1.5 Hz, the contour on
  // follower0's plate, then 1 s on the leader's
  auto run = [&](bool with_truth, double swap_from_s) {
    FollowerMetrics m("follower1", 1.0, {});
    m.setConvoy("follower0", cam, 0.06);
    LeaderPath ahead;
    for (int i = 0; i <= 100; ++i)
      ahead.add(Vector2d(0.05 * i, 0.0), 0.0);
    for (int k = 0; k < 50; ++k)
    {
      const double t = 0.1 * k;
      FollowerSample s = at(t, Vector2d(0.0, 0.0));
      s.truth_yaw = 0.0;
      s.others = others;
      const Eigen::Isometry3d cam_t = shaken(self, cam, 2.5 * M_PI / 180.0 * std::sin(2.0 * M_PI * 1.5 * t));
      s.snake_centroid_px = *convoy_sim::plateInImage(cam_t, cam, others[t >= swap_from_s ? 0 : 1].second);
      if (with_truth)
        s.image_truth = FollowerSample::ImageTruth{ cam_t, others };
      m.update(s, ahead);
    }
    return m.summary();
  };
  const convoy_sim::FollowerSummary nominal = run(false, 1e9), judged = run(true, 1e9), real_swap = run(true, 4.0);
  EXPECT_GT(nominal.identity_swaps, 0) << "without the camera's real pose the shake counts as swaps";
  EXPECT_EQ(judged.identity_swaps, 0) << "with it, none";
  EXPECT_EQ(real_swap.identity_swaps, 1) << "a contour on the leader's plate is a swap";
  EXPECT_NEAR(real_swap.identity_swap_s, 1.0, 1e-9);
}

TEST(FollowerMetricsTest, VehicleContactsIdentitySwapsAndStringStability)
{
  using convoy_sim::Pose2D;
  // follower1 drives along x behind follower0 (which it follows), the leader beside follower0
  FollowerMetrics m("follower1", 1.0, {});
  convoy_sim::Camera cam;
  m.setConvoy("follower0", cam, 0.06);
  LeaderPath ahead;  // follower0's path along y = 0
  for (int i = 0; i <= 100; ++i)
    ahead.add(Vector2d(0.05 * i, 0.0), 0.0);
  double t = 0.0;
  auto row = [&](double x, double f0x, double leader_y, bool on_leader, bool moving) {
    FollowerSample s = at(t, Vector2d(x, 0.0));
    s.truth_yaw = 0.0;
    s.others = { { "follower0", Pose2D{ f0x, 0.0, 0.0 } }, { "leader", Pose2D{ f0x + 1.0, leader_y, 0.0 } } };
    const auto target = on_leader ? s.others[1].second : s.others[0].second;
    s.snake_centroid_px = convoy_sim::plateInImage(Pose2D{ x, 0.0, 0.0 }, cam, target);
    s.leader_moving = moving;
    const convoy_sim::FollowerRowMetrics r = m.update(s, ahead);
    t += 0.1;
    return r;
  };
  // 1 s standing: the leader not yet moving (no gap-error norm), on follower0's plate
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(*row(1.0, 2.1, 0.5, false, false).tracked_vehicle, "follower0");
  // 1 s on the leader's plate: one swap episode, 1 s long
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(*row(1.0, 2.1, 0.5, true, true).tracked_vehicle, "leader");
  for (int k = 0; k < 5; ++k)
    row(1.0, 2.1, 0.5, false, true);
  // then it closes in until the bodies overlap by 5 cm
  const convoy_sim::FollowerRowMetrics hit = row(2.1 - 0.511 + 0.05, 2.1, 0.5, false, true);
  EXPECT_NEAR(*hit.vehicle_gap, -0.05, 1e-9);
  row(1.0, 2.1, 0.5, false, true);
  const convoy_sim::FollowerSummary s = m.summary();
  EXPECT_EQ(s.identity_swaps, 1);
  EXPECT_NEAR(s.identity_swap_s, 1.0, 1e-9);
  EXPECT_EQ(s.vehicle_collisions, 1);
  EXPECT_EQ(s.collisions, 1) << "collisions counts vehicle contacts too";
  EXPECT_NEAR(*s.min_vehicle_gap_m, -0.05, 1e-9);
  // gap error: follower0's path length is 5 m, the follower at x = 1: gap 5 - 1 - 1 = 3 m on every
  // row from the leader's first motion on (17 rows of 0.1 s, the hit row at x = 1.639: 2.361 m)
  ASSERT_TRUE(s.gap_error_l2);
  const double l2 = std::sqrt(16 * 0.1 * 9.0 + 0.1 * 2.361 * 2.361);
  EXPECT_NEAR(*s.gap_error_l2, l2, 1e-3);
  EXPECT_NEAR(*s.gap_error_peak_m, 3.0, 1e-9);
}

TEST(MetricsJson, NullsAndKeys)
{
  convoy_sim::RunSummary run;
  run.scenario = "x\"y";
  run.sim_duration_s = 10.0;
  convoy_sim::FollowerSummary f;
  f.name = "follower0";
  f.rms_gap_error_m = 0.25;
  run.followers.push_back(f);
  const std::string j = convoy_sim::toJson(run);
  EXPECT_NE(j.find("\"scenario\": \"x\\\"y\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"wall_duration_s\": null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"rms_desired_error_m\": null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"rms_gap_error_m\": 0.25"), std::string::npos) << j;
  EXPECT_NE(j.find("\"collisions\": 0"), std::string::npos) << j;
  EXPECT_NE(j.find("\"breadcrumbs_accepted\": null"), std::string::npos) << j;
  for (const char* k :
       { "\"vehicle_collisions\": 0", "\"min_vehicle_gap_m\": null", "\"identity_swaps\": 0",
         "\"breadcrumbs_rejected\": null", "\"gap_error_ratio_l2\": null", "\"max_leader_path_deviation_m\": null" })
    EXPECT_NE(j.find(k), std::string::npos) << k << " in " << j;
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
