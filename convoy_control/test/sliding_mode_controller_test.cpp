// gtests of the ROS-free controller core: analytic checks of Ch. 5 and kinematic closed loops.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "convoy_control/closed_loop_sim.h"
#include "convoy_control/command_limiter.h"
#include "convoy_control/control_supervisor.h"
#include "convoy_control/diff_drive_kinematics.h"
#include "convoy_control/sliding_mode_controller.h"
#include "convoy_control/tustin_low_pass.h"

using namespace convoy_control;

namespace
{
constexpr double kTight = 1e-9;
constexpr double kR = 0.0975;
constexpr double kL = 0.33;

ControllerParams noLimits(ControlLaw law)
{
  ControllerParams p;
  p.law = law;
  p.max_speed_mps = 10.0;
  p.max_reverse_speed_mps = 10.0;
  p.max_turn_rate_radps = 20.0;
  p.max_accel_mps2 = 100.0;
  p.max_angular_accel_radps2 = 100.0;
  return p;
}

DesiredPoint desired(double t, double x, double y, double th, double v)
{
  DesiredPoint d;
  d.stamp_s = t;
  d.x = x;
  d.y = y;
  d.path_angle = th;
  d.speed = v;
  return d;
}
}  // namespace

TEST(Kinematics, WrapAngle)
{
  EXPECT_NEAR(wrapAngle(M_PI), M_PI, kTight);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, kTight) << "(-pi, pi]: -pi maps to +pi";
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, kTight);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * M_PI, kTight);
  EXPECT_NEAR(wrapAngle(0.3), 0.3, kTight);
}

TEST(Kinematics, InputMatrixIsRep103)
{
  DiffDriveKinematics k(kR, kL);
  // equal wheel rates drive along the heading; a faster right wheel turns CCW
  const double th = 0.7;
  const Eigen::Vector3d xdot = k.inputMatrix(th) * Eigen::Vector2d(2.0, 2.0);
  EXPECT_NEAR(xdot.x(), kR * 2.0 * std::cos(th), kTight);
  EXPECT_NEAR(xdot.y(), kR * 2.0 * std::sin(th), kTight);
  EXPECT_NEAR(xdot.z(), 0.0, kTight);
  const Eigen::Vector3d turn = k.inputMatrix(th) * Eigen::Vector2d(1.0, -1.0);
  EXPECT_GT(turn.z(), 0.0) << "right wheel forward, left back must turn left (CCW, REP-103)";
  EXPECT_NEAR(turn.z(), 2.0 * kR / kL, kTight);
}

TEST(Kinematics, PseudoInverseProjectorMatchesEq57)
{
  DiffDriveKinematics k(kR, kL);
  for (double th : { 0.0, 0.4, M_PI / 2, 2.0, -2.9 })
  {
    const Eigen::Matrix3d P = k.inputMatrix(th) * k.pseudoInverse(th);
    // Eq 5.7 in REP-103 form: the direction along the heading and the heading itself
    Eigen::Matrix3d expected;
    const double c = std::cos(th), s = std::sin(th);
    expected << c * c, c * s, 0, c * s, s * s, 0, 0, 0, 1;
    EXPECT_TRUE(P.isApprox(expected, 1e-9)) << "theta " << th << "\nB B+ =\n" << P << "\nexpected\n" << expected;
    EXPECT_FALSE(P.isApprox(Eigen::Matrix3d::Identity(), 1e-3)) << "B B+ is never the identity (Eq 5.7)";
    // Moore-Penrose: B+ B = I (B has full column rank)
    EXPECT_TRUE((k.pseudoInverse(th) * k.inputMatrix(th)).isApprox(Eigen::Matrix2d::Identity(), 1e-9));
  }
}

TEST(Kinematics, WheelRatesRoundTrip)
{
  DiffDriveKinematics k(kR, kL);
  const Eigen::Vector2d tw = k.wheelRatesToTwist(Eigen::Vector2d(3.0, 1.0));
  EXPECT_NEAR(tw(0), kR / 2 * 4.0, kTight);
  EXPECT_NEAR(tw(1), kR / kL * 2.0, kTight);
  const Eigen::Vector2d w = k.twistToWheelRates(tw(0), tw(1));
  EXPECT_NEAR(w(0), 3.0, kTight);
  EXPECT_NEAR(w(1), 1.0, kTight);
}

TEST(Kinematics, BoundaryLayerSaturation)
{
  const double eps = 0.2;
  EXPECT_NEAR(saturate(0.1, eps), 0.5, kTight) << "inside the layer: s / eps";
  EXPECT_NEAR(saturate(-0.2, eps), -1.0, kTight) << "on the edge: continuous";
  EXPECT_NEAR(saturate(5.0, eps), 1.0, kTight) << "outside: sign(s)";
  EXPECT_NEAR(saturate(-5.0, eps), -1.0, kTight);
  const Eigen::Vector3d v = saturate(Eigen::Vector3d(0.05, -1.0, 0.3), eps);
  EXPECT_NEAR(v.x(), 0.25, kTight) << "per component";
  EXPECT_NEAR(v.y(), -1.0, kTight);
  EXPECT_NEAR(v.z(), 1.0, kTight);
}

TEST(TustinLowPass, StepResponseAndDcGain)
{
  TustinLowPass f(0.2);
  EXPECT_EQ(f.value(), 0.0) << "starts at zero (Sec 5.2)";
  const double dt = 1.0 / 30.0;
  double y = 0.0;
  for (int i = 0; i < 30 * 20; ++i)
    y = f.update(1.0, dt);
  EXPECT_NEAR(y, 1.0, 1e-6) << "unity DC gain";
  // one time constant 1/(2 pi 0.2) s: 63 %
  TustinLowPass g(0.2);
  const double tau = 1.0 / (2 * M_PI * 0.2);
  const int n = static_cast<int>(std::lround(tau / dt));
  for (int i = 0; i < n; ++i)
    y = g.update(1.0, dt);
  EXPECT_NEAR(y, 1.0 - std::exp(-1.0), 0.02);
  EXPECT_EQ(g.update(std::numeric_limits<double>::quiet_NaN(), dt), y) << "NaN input ignored";
  EXPECT_EQ(g.update(1.0, -dt), y) << "backwards dt ignored";
}

TEST(CommandLimiter, SpeedTurnAndAccelLimits)
{
  CommandLimits l;
  l.max_speed_mps = 0.5;
  l.max_reverse_speed_mps = 0.1;
  l.max_turn_rate_radps = 1.0;
  l.max_accel_mps2 = 1.0;
  l.max_angular_accel_radps2 = 2.0;
  CommandLimiter lim(l);
  double v = 2.0, w = 0.0;
  EXPECT_TRUE(lim.apply(&v, &w, 0.1));
  EXPECT_NEAR(v, 0.1, kTight) << "ramps from zero: braking on start, accel 1 m/s^2 over 0.1 s";
  for (int i = 0; i < 100; ++i)
  {
    v = 2.0;
    w = 0.0;
    lim.apply(&v, &w, 0.1);
  }
  EXPECT_NEAR(v, 0.5, kTight) << "forward speed limit";
  lim.reset();
  v = -5.0;
  w = 0.0;
  for (int i = 0; i < 100; ++i)
  {
    v = -5.0;
    w = 0.0;
    lim.apply(&v, &w, 0.1);
  }
  EXPECT_NEAR(v, -0.1, kTight) << "reverse speed limit";
  // curvature preserved when the turn rate clips
  CommandLimits big = l;
  big.max_accel_mps2 = 1e3;
  big.max_angular_accel_radps2 = 1e3;
  CommandLimiter c(big);
  v = 0.4;
  w = 2.0;
  EXPECT_TRUE(c.apply(&v, &w, 0.1));
  EXPECT_NEAR(w, 1.0, kTight);
  EXPECT_NEAR(v, 0.2, kTight) << "v scaled with omega: same curvature";
  v = 0.3;
  w = 0.5;
  EXPECT_FALSE(c.apply(&v, &w, 0.1)) << "inside every limit: untouched";
}

TEST(ControllerParams, DefaultsAreTable61AndValidateNamesTheField)
{
  ControllerParams p;
  EXPECT_EQ(p.validate(), "");
  EXPECT_EQ(p.lambda, Eigen::Vector3d(1, 1, 3));
  EXPECT_EQ(p.k, Eigen::Vector3d(0.1, 0.1, 3));
  EXPECT_EQ(p.epsilon, 0.2);
  EXPECT_EQ(p.cutoff_hz, 0.2);
  EXPECT_EQ(p.law, ControlLaw::PATH_FRAME_SMC) << "what the robot runs (config/default.yaml, Controller.cfg)";
  p.epsilon = 0.0;
  p.lambda.z() = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = p.validate();
  EXPECT_NE(msg.find("epsilon = 0 s: allowed (0, 100] s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lambda_theta = nan 1/s"), std::string::npos) << msg;
  EXPECT_THROW(SlidingModeController c(p), std::invalid_argument);
  ControlLaw law;
  EXPECT_TRUE(parseLaw("path_frame_smc", &law));
  EXPECT_EQ(law, ControlLaw::PATH_FRAME_SMC);
  EXPECT_FALSE(parseLaw("pid", &law));
}

TEST(SlidingMode, EquivalentControlReproducesFeasibleDesiredRate)
{
  // on the desired point with the desired heading, xdot_d = (v cos th, v sin th, 0) is feasible:
  // u_eq must reproduce it exactly, the switching term is zero (s = 0)
  ControllerParams p = noLimits(ControlLaw::SLIDING_MODE);
  SlidingModeController c(p);
  const double th = 0.6, v = 0.3;
  ASSERT_TRUE(c.setDesired(desired(0.0, 1.0, 2.0, th, v)));
  const ControlOutput o = c.update(0.0, Pose2D{ 1.0, 2.0, th });
  ASSERT_TRUE(o.valid);
  const Eigen::Vector3d xdot = c.kinematics().inputMatrix(th) * o.u_eq;
  EXPECT_NEAR(xdot.x(), v * std::cos(th), 1e-9);
  EXPECT_NEAR(xdot.y(), v * std::sin(th), 1e-9);
  EXPECT_NEAR(xdot.z(), 0.0, 1e-9);
  EXPECT_NEAR(o.sliding_surface.norm(), 0.0, 1e-12);
  EXPECT_NEAR(o.v, 0.0, 1e-12) << "first cycle after start is braked (ramp from zero, dt = 0)";
  const ControlOutput o2 = c.update(0.1, Pose2D{ 1.0, 2.0, th });
  EXPECT_GT(o2.v, 0.0);
}

// The planner's desired point backs off (negative speed) after it overshot the follow-distance cap:
// on the point with its heading, both laws feed that signed speed forward (the path-frame law once
// took the norm of the desired velocity and drove forwards at |v_d|).
TEST(BothLaws, BackingDesiredPointIsFedForwardWithItsSign)
{
  for (ControlLaw law : { ControlLaw::SLIDING_MODE, ControlLaw::PATH_FRAME_SMC })
  {
    ControllerParams p = noLimits(law);
    SlidingModeController c(p);
    const double th = 0.4, v = -0.1;
    ASSERT_TRUE(c.setDesired(desired(0.0, 1.0, 2.0, th, v)));
    c.update(0.0, Pose2D{ 1.0, 2.0, th });
    ASSERT_TRUE(c.setDesired(desired(0.1, 1.0 + v * 0.1 * std::cos(th), 2.0 + v * 0.1 * std::sin(th), th, v)));
    const ControlOutput o = c.update(0.1, Pose2D{ 1.0 + v * 0.1 * std::cos(th), 2.0 + v * 0.1 * std::sin(th), th });
    ASSERT_TRUE(o.valid);
    EXPECT_NEAR(o.v, v, 1e-6) << "law " << static_cast<int>(law);
    EXPECT_NEAR(o.omega, 0.0, 1e-6);
  }
}

TEST(SlidingMode, MatchesHandComputedEq59)
{
  ControllerParams p = noLimits(ControlLaw::SLIDING_MODE);
  p.anti_windup = false;
  SlidingModeController c(p);
  const double th = 0.0;
  c.setDesired(desired(0.0, 0.0, 0.0, th, 0.2));
  c.update(0.0, Pose2D{ -0.1, 0.05, 0.02 });
  c.setDesired(desired(0.1, 0.0, 0.0, th, 0.2));
  const ControlOutput o = c.update(0.1, Pose2D{ -0.1, 0.05, 0.02 });
  // desired point extrapolated by v_d * 0 (stamp = t); error and integral after one step
  const Eigen::Vector3d e(-0.1, 0.05, 0.02);
  EXPECT_TRUE(o.error.isApprox(e, 1e-12));
  EXPECT_TRUE(o.error_integral.isApprox(e * 0.1, 1e-12)) << o.error_integral.transpose();
  const Eigen::Vector3d s = e + p.lambda.cwiseProduct(e * 0.1);
  EXPECT_TRUE(o.sliding_surface.isApprox(s, 1e-12));
  // by hand: (v, omega) = M^T (xdot_d - Lambda e - K sat(s/eps)), M = [cos, sin, 0; 0, 0, 1]
  const Eigen::Vector3d r = Eigen::Vector3d(0.2, 0.0, 0.0) - p.lambda.cwiseProduct(e) -
                            p.k.cwiseProduct(saturate(s, p.epsilon));
  const double th_robot = 0.02;
  EXPECT_NEAR(o.v, std::cos(th_robot) * r.x() + std::sin(th_robot) * r.y(), 1e-9);
  EXPECT_NEAR(o.omega, r.z(), 1e-9);
  EXPECT_FALSE(o.saturated);
}

TEST(SlidingMode, NonFiniteInputGivesZeroCommand)
{
  SlidingModeController c;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(c.update(0.0, Pose2D{ 0, 0, 0 }).valid) << "no desired state yet";
  EXPECT_FALSE(c.setDesired(desired(0.0, nan, 0.0, 0.0, 0.1)));
  EXPECT_FALSE(c.hasDesired());
  ASSERT_TRUE(c.setDesired(desired(1.0, 1.0, 0.0, 0.0, 0.1)));
  const ControlOutput o = c.update(1.0, Pose2D{ 0, nan, 0 });
  EXPECT_FALSE(o.valid);
  EXPECT_EQ(o.v, 0.0);
  EXPECT_EQ(o.omega, 0.0);
  EXPECT_FALSE(c.setDesired(desired(0.5, 1.0, 0.0, 0.0, 0.1))) << "time going backwards is refused";
}

TEST(BothLaws, OverflowingDesiredStateGivesZeroCommandAndRecovers)
{
  // found by fuzz_controller: a finite desired point 1.8e308 m away gave a "valid" cycle whose
  // published fields (u_eq, surfaces, ...) were infinite
  const double big = std::numeric_limits<double>::max();
  for (ControlLaw law : { ControlLaw::SLIDING_MODE, ControlLaw::PATH_FRAME_SMC })
  {
    for (double th : { 0.0, 0.5, 3.8 })
    {
      SlidingModeController c(noLimits(law));
      ASSERT_TRUE(c.setDesired(desired(0.0, -1.6, big, th, 0.1)));
      for (int i = 0; i < 3; ++i)
      {
        const ControlOutput o = c.update(i / 30.0, Pose2D{ 0.0, 0.0, th });
        const bool finite = o.error.allFinite() && o.error_integral.allFinite() && o.sliding_surface.allFinite() &&
                            o.desired_rate.allFinite() && o.u_eq.allFinite() && o.wheel_rates.allFinite() &&
                            o.desired_position.allFinite() && std::isfinite(o.v) && std::isfinite(o.omega);
        EXPECT_TRUE(!o.valid || finite) << lawName(law) << " theta " << th << " cycle " << i;
        if (!o.valid)
        {
          EXPECT_EQ(o.v, 0.0);
          EXPECT_EQ(o.omega, 0.0);
        }
      }
      // a real desired state afterwards is tracked again
      ASSERT_TRUE(c.setDesired(desired(1.0, 1.0, 0.0, 0.0, 0.1)));
      c.update(1.0, Pose2D{ 0.0, 0.0, 0.0 });
      const ControlOutput o = c.update(1.0 + 1.0 / 30.0, Pose2D{ 0.0, 0.0, 0.0 });
      EXPECT_TRUE(o.valid) << lawName(law);
      EXPECT_GT(o.v, 0.0) << lawName(law);
    }
  }
}

TEST(SlidingMode, HeadingRateIsFilteredFiniteDifference)
{
  SlidingModeController c;  // finite difference, 0.2 Hz
  const double dt = 1.0 / 30.0, rate = 0.1;
  for (int i = 0; i < 30 * 30; ++i)
    c.setDesired(desired(i * dt, 0, 0, wrapAngle(rate * i * dt), 0.0));
  EXPECT_NEAR(c.desiredHeadingRate(), rate, 1e-4) << "steady turn: the filtered difference reaches the rate";
  // a wrap across +-pi is not a jump
  SlidingModeController w;
  w.setDesired(desired(0.0, 0, 0, M_PI - 0.01, 0.0));
  w.setDesired(desired(dt, 0, 0, -M_PI + 0.01, 0.0));
  EXPECT_GT(w.desiredHeadingRate(), 0.0);
  EXPECT_LT(w.desiredHeadingRate(), 0.02 / dt);
}

TEST(AntiWindup, IntegralStaysBounded)
{
  // a lateral offset the faithful law cannot remove: without anti-windup the integral grows
  // without bound (Fig 6.12); with it, |Lambda_i I_i| <= max_integral_term_i
  for (bool aw : { true, false })
  {
    ControllerParams p;
    p.law = ControlLaw::SLIDING_MODE;
    p.anti_windup = aw;
    SlidingModeController c(p);
    const double dt = 1.0 / 30.0;
    Eigen::Vector3d last;
    for (int i = 0; i < 30 * 60; ++i)
    {
      c.setDesired(desired(i * dt, 0.0, 0.0, 0.0, 0.0));
      last = c.update(i * dt, Pose2D{ 0.0, 0.3, 0.0 }).error_integral;
    }
    if (aw)
    {
      for (int k = 0; k < 3; ++k)
        EXPECT_LE(std::abs(p.lambda(k) * last(k)), p.max_integral_term(k) + 1e-12) << "component " << k;
    }
    else
      EXPECT_GT(std::abs(last.y()), 10.0) << "without anti-windup the integral winds up (the test can fail)";
  }
}

TEST(AntiWindup, NoIntegrationWhileSaturated)
{
  ControllerParams p;
  p.law = ControlLaw::SLIDING_MODE;
  p.max_speed_mps = 0.05;  // far too slow to close 2 m: saturated throughout
  SlidingModeController c(p);
  const double dt = 1.0 / 30.0;
  ControlOutput o;
  for (int i = 0; i < 60; ++i)
  {
    c.setDesired(desired(i * dt, 2.0, 0.0, 0.0, 0.0));
    o = c.update(i * dt, Pose2D{ 0.0, 0.0, 0.0 });
  }
  EXPECT_TRUE(o.saturated);
  EXPECT_LT(std::abs(o.error_integral.x()), 2.0 * dt + 1e-9) << "integrates only until the first clipped command";
}

TEST(Supervisor, WatchdogPolicy)
{
  SupervisorInput in;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_STALE) << "nothing received";
  in.have_desired = in.have_odom = true;
  in.planner_status = PlannerStatus::Tracking;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::RUNNING);
  in.desired_age_s = 0.6;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_STALE);
  in.desired_age_s = 0.1;
  in.odom_age_s = 0.51;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_STALE);
  in.odom_age_s = -1.0;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_STALE) << "clock went backwards";
  in.odom_age_s = 0.0;
  in.have_snake = in.snake_lost = true;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_LOST);
  in.snake_lost = false;
  in.planner_status = PlannerStatus::Idle;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_IDLE);
  in.planner_status = PlannerStatus::Initializing;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::RUNNING) << "INITIALIZING still drives onto the desired point";
  in.odom_invalid = true;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_INVALID);
  in.odom_invalid = false;
  // the camera watchdog: a snake_state older than its own (shorter) timeout stops, before LOST
  in.planner_status = PlannerStatus::Tracking;
  in.snake_age_s = 0.29;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::RUNNING);
  in.snake_age_s = 0.31;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_CAMERA) << "camera or tracker silent";
  in.snake_lost = true;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_CAMERA) << "silent beats lost: the more urgent cause";
  in.snake_age_s = 0.0;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_LOST);
  in.have_snake = false;
  in.snake_lost = false;
  in.snake_age_s = 99.0;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::RUNNING) << "no tracker on snake_state at all: not watched";
}

// Input cycles (lock-step): a silent camera silences the whole chain, so the timer's watchdog cycle
// must come within the camera's timeout once a snake_state was seen (it came after timeout_s 0.5 s).
TEST(Supervisor, InputCycleWatchdogTakesTheCameraTimeoutOnceASnakeWasSeen)
{
  EXPECT_DOUBLE_EQ(inputCycleWatchdogS(false, 0.5, 0.3), 0.5) << "no tracker: the desired state's timeout";
  EXPECT_DOUBLE_EQ(inputCycleWatchdogS(true, 0.5, 0.3), 0.3) << "the camera's, shorter";
  EXPECT_DOUBLE_EQ(inputCycleWatchdogS(true, 0.5, 2.0), 0.5) << "the shorter of the two";
  // the cycle the watchdog then runs stops the follower for the camera
  SupervisorInput in;
  in.have_desired = in.have_odom = in.have_snake = true;
  in.planner_status = PlannerStatus::Tracking;
  in.desired_age_s = in.snake_age_s = inputCycleWatchdogS(true, 0.5, 0.3) + 1e-3;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_CAMERA);
  // ... and it stays the camera while the silence lasts, though the desired state is stale by then
  in.desired_age_s = in.snake_age_s = 2.0;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_CAMERA) << "the cause, not its consequence";
  in.snake_age_s = 0.0;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_STALE) << "camera back, desired state still stale";
}

// Path memory on loss: the tracker says lost, the planner decides whether its point still moves.
TEST(Supervisor, LostFollowsThePlannersRememberedPath)
{
  SupervisorInput in;
  in.have_desired = in.have_odom = in.have_snake = true;
  in.snake_lost = true;
  in.planner_status = PlannerStatus::LostFollowingPath;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::LOST_FOLLOWING_PATH);
  EXPECT_TRUE(commands(ControlStatus::LOST_FOLLOWING_PATH));
  in.planner_status = PlannerStatus::LostStopped;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::LOST_STOPPED);
  EXPECT_FALSE(commands(ControlStatus::LOST_STOPPED)) << "at rest on the path: zero command";
  for (PlannerStatus p : { PlannerStatus::Tracking, PlannerStatus::Stale, PlannerStatus::Initializing })
  {
    in.planner_status = p;
    EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_LOST)
        << "a planner that has not seen the loss is not followed blind (status " << static_cast<int>(p) << ")";
  }
  // the watchdogs still come first
  in.planner_status = PlannerStatus::LostFollowingPath;
  in.snake_age_s = 0.31;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_CAMERA);
  in.snake_age_s = 0.0;
  in.desired_age_s = 0.6;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_STALE);
  in.desired_age_s = 0.0;
  in.desired_invalid = true;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::STOPPED_INVALID);
  in.desired_invalid = false;
  // re-acquired by the tracker before the planner's next state: its remembered point is driven onto
  in.snake_lost = false;
  EXPECT_EQ(supervise(in, 0.5, 0.3), ControlStatus::RUNNING);
  EXPECT_TRUE(commands(ControlStatus::RUNNING));
  for (ControlStatus s : { ControlStatus::STOPPED_STALE, ControlStatus::STOPPED_LOST, ControlStatus::STOPPED_IDLE,
                           ControlStatus::STOPPED_INVALID, ControlStatus::STOPPED_CAMERA })
    EXPECT_FALSE(commands(s)) << statusName(s);
}

// ---------------------------------------------------------------------------------------------
// kinematic closed loops (unicycle, no ROS)
// ---------------------------------------------------------------------------------------------
namespace
{
SimScenario scenario(const std::string& name)
{
  for (const SimScenario& s : benchmarkScenarios())
    if (s.name == name)
      return s;
  ADD_FAILURE() << "no benchmark scenario " << name;
  return SimScenario();
}

SimResult run(const std::string& name, ControlLaw law)
{
  ControllerParams p;
  p.law = law;
  const SimResult r = runClosedLoop(scenario(name), p);
  std::printf(
      "[ closed loop ] %-27s %-14s settled %d at %4.1f s  from settling: max %.2f cm RMS %.2f cm  "
      "steady: max %.2f cm RMS %.2f cm  final %.2f cm  max |th-th_p| %.1f deg\n",
      name.c_str(), lawName(law).c_str(), r.settled, r.settle_time_s, 100 * r.max_error_m, 100 * r.rms_error_m,
      100 * r.steady_max_error_m, 100 * r.steady_rms_error_m, 100 * r.final_error_m,
      r.max_heading_dev_rad * 180 / M_PI);
  return r;
}

// named tolerances of the closed-loop checks
constexpr double kMaxErrorSlowM = 0.02;    // issue 5's goal for the 5 cm/s circle: < 2 cm max
constexpr double kRmsErrorSlowM = 0.01;    // and < 1 cm RMS
constexpr double kMaxErrorFastM = 0.05;    // 0.5 m/s circle: < 5 cm max
constexpr double kMaxHeadingDevRad = 0.5;  // the camera keeps the target in view: no sharp heading excursions
}  // namespace

TEST(ClosedLoop, BothLawsConvergeFromBehindOnLineAndCircle)
{
  for (ControlLaw law : { ControlLaw::SLIDING_MODE, ControlLaw::PATH_FRAME_SMC })
  {
    for (const char* name : { "line_5cm_s", "circle_5cm_s" })
    {
      const SimResult r = run(name, law);
      EXPECT_TRUE(r.settled) << name;
      EXPECT_LT(r.settle_time_s, 10.0) << name << ": onto the desired point during the hold";
      EXPECT_LT(r.steady_max_error_m, kMaxErrorSlowM) << name;
      EXPECT_LT(r.steady_rms_error_m, kRmsErrorSlowM) << name;
      EXPECT_LT(r.max_heading_dev_rad, kMaxHeadingDevRad) << name;
    }
    for (const char* name : { "line_0.5m_s", "circle_0.5m_s" })
    {
      const SimResult r = run(name, law);
      EXPECT_TRUE(r.settled) << name;
      EXPECT_LT(r.max_heading_dev_rad, kMaxHeadingDevRad) << name;
      // with the default limits (the Pioneer's 0.3 m/s^2, 1.7 rad/s^2) the faithful law's x/heading
      // competition leaves it ~13 cm behind on the 0.5 m/s circle (docs/control.md); the improved law holds 5 cm
      if (law == ControlLaw::PATH_FRAME_SMC || std::string(name) == "line_0.5m_s")
      {
        EXPECT_LT(r.steady_max_error_m, kMaxErrorFastM) << name;
      }
    }
  }
}

TEST(ClosedLoop, ImprovedLawBeatsTheFaithfulOne)
{
  for (const char* name : { "circle_5cm_s", "circle_0.5m_s", "circle_5cm_s_jitter", "circle_0.5m_s_jitter" })
  {
    const SimResult f = run(name, ControlLaw::SLIDING_MODE);
    const SimResult i = run(name, ControlLaw::PATH_FRAME_SMC);
    EXPECT_LE(i.max_error_m, f.max_error_m) << name << ": path_frame_smc max error from settling";
    EXPECT_LE(i.steady_rms_error_m, f.steady_rms_error_m) << name << ": path_frame_smc steady RMS";
  }
  // a lateral offset: the faithful law never corrects the error across its heading (Eq 5.7)
  for (const char* name : { "circle_5cm_s_lateral_0.1m", "circle_0.5m_s_lateral_0.1m" })
  {
    const SimResult f = run(name, ControlLaw::SLIDING_MODE);
    const SimResult i = run(name, ControlLaw::PATH_FRAME_SMC);
    EXPECT_TRUE(i.settled) << name;
    EXPECT_LT(i.final_error_m, 0.01) << name;
    EXPECT_LT(i.final_error_m, 0.5 * f.final_error_m) << name << ": the improved law removes the offset";
    EXPECT_LT(i.max_heading_dev_rad, kMaxHeadingDevRad) << name;
  }
}

TEST(Pursuit, SteersAtTheLeaderAndNeverBacksUp)
{
  ControllerParams p = noLimits(ControlLaw::PURSUIT);
  SlidingModeController c(p);
  c.pursue(0.0, Eigen::Vector2d(1.0, 0.0));  // the limiter ramps from rest: start at the distance
  ControlOutput o = c.pursue(0.05, Eigen::Vector2d(2.0, 0.0));
  ASSERT_TRUE(o.valid);
  EXPECT_NEAR(o.v, p.pursuit_speed_gain * (2.0 - p.pursuit_distance_m), kTight);
  EXPECT_NEAR(o.omega, 0.0, kTight);
  o = c.pursue(0.1, Eigen::Vector2d(1.0, 1.0));  // 45 deg left, range sqrt 2
  EXPECT_NEAR(o.omega, p.pursuit_turn_gain * M_PI / 4.0, kTight);
  EXPECT_NEAR(o.v, p.pursuit_speed_gain * (std::sqrt(2.0) - p.pursuit_distance_m), kTight);
  o = c.pursue(0.2, Eigen::Vector2d(0.5, 0.0));  // closer than the distance: stop, never reverse
  EXPECT_EQ(o.v, 0.0);
  o = c.pursue(0.3, Eigen::Vector2d(NAN, 0.0));
  EXPECT_FALSE(o.valid);
  EXPECT_EQ(o.v, 0.0);
  EXPECT_EQ(o.omega, 0.0);
}

TEST(Pursuit, CutsTheCornerThePathFollowerRetraces)
{
  // the leader drives 3 m straight then a 90 deg left arc of radius 1 m at 0.2 m/s; the pursuing
  // follower starts 1 m behind it. Pursuit steers at the leader's current position, so on the arc it
  // runs inside it: the baseline cuts the corner (what the path planner avoids).
  ControllerParams p;  // the Pioneer's limits
  p.law = ControlLaw::PURSUIT;
  SlidingModeController c(p);
  const double v = 0.2, R = 1.0, dt = 1.0 / 30.0;
  auto leaderAt = [&](double s) {  // arc length s from (0, 0) heading +x
    if (s <= 3.0)
      return Eigen::Vector2d(s, 0.0);
    const double a = std::min((s - 3.0) / R, M_PI / 2);
    return Eigen::Vector2d(3.0 + R * std::sin(a), R * (1.0 - std::cos(a)));
  };
  Pose2D f{ -1.0, 0.0, 0.0 };
  double min_r = 1e9;
  for (int k = 0; k * dt < 3.0 / v + (M_PI / 2) * R / v + 5.0; ++k)
  {
    const double t = k * dt;
    const Eigen::Vector2d l = leaderAt(v * t);
    const Eigen::Vector2d rel(std::cos(f.yaw) * (l.x() - f.x) + std::sin(f.yaw) * (l.y() - f.y),
                              -std::sin(f.yaw) * (l.x() - f.x) + std::cos(f.yaw) * (l.y() - f.y));
    const ControlOutput o = c.pursue(t, rel);
    f.x += o.v * std::cos(f.yaw) * dt;
    f.y += o.v * std::sin(f.yaw) * dt;
    f.yaw += o.omega * dt;
    if (f.x > 3.0 && f.y < R)
      min_r = std::min(min_r, std::hypot(f.x - 3.0, f.y - R));
  }
  EXPECT_LT(min_r, R - 0.05) << "pursuit runs " << (R - min_r) * 100 << " cm inside the leader's arc";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
