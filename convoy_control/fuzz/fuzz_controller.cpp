// libFuzzer harness: the follower's controller (sliding_mode_controller.h) stepped with arbitrary
// desired states, poses and times (backwards, repeated, long pauses, NaN / inf / huge), watchdog
// stops, resets and parameter changes, both laws; and the watchdog's decision (control_supervisor.h).
// Invariants, after every call:
//   - setDesired refuses exactly the non-finite states and those stamped before the previous one;
//   - update without a desired state or with a non-finite time / pose is invalid with a zero command;
//   - a valid cycle is finite everywhere (command, wheel rates, error, integral, surface, rates,
//     u_eq, desired point), within the speed and turn-rate limits (or, right after the limits were
//     lowered, between the previous command and them), and within the acceleration limits of the
//     cycle's time step (dt = t - previous cycle; 0 after a stop, a reset, an invalid cycle, for
//     repeated or backwards time or a pause over 1 s: no change allowed); the wheel rates give
//     back the command through the kinematics;
//   - stop() commands zero;
//   - the plausibility gates (input_plausibility.h) accept only states within every limit, refuse
//     NaN, count each refusal once and name it; brakeStep never grows a command, never changes its
//     sign, decelerates within the limits and reaches zero in the time they need.
#include <algorithm>
#include <limits>

#include "convoy_control/control_supervisor.h"
#include "convoy_control/input_plausibility.h"
#include "convoy_control/sliding_mode_controller.h"
#include "convoy_fuzz.h"

using namespace convoy_control;
using convoy_fuzz::pickDouble;
using convoy_fuzz::pickInRange;

namespace
{
ControllerParams pickParams(FuzzedDataProvider& in)
{
  ControllerParams p;
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0)
  {
    p.law = in.ConsumeBool() ? ControlLaw::SLIDING_MODE : ControlLaw::PATH_FRAME_SMC;
    return p;  // the defaults
  }
  p.law = in.ConsumeBool() ? ControlLaw::SLIDING_MODE : ControlLaw::PATH_FRAME_SMC;
  for (int i = 0; i < 3; ++i)
  {
    p.lambda(i) = pickInRange(in, 1e-6, 100.0);
    p.k(i) = pickInRange(in, 0.0, 100.0);
    p.max_integral_term(i) = pickInRange(in, 0.0, 100.0);
  }
  p.epsilon = pickInRange(in, 1e-9, 100.0);
  p.cutoff_hz = pickInRange(in, 1e-9, 100.0);
  p.heading_rate_source = in.ConsumeBool() ? HeadingRateSource::FINITE_DIFFERENCE : HeadingRateSource::PLANNER;
  p.anti_windup = in.ConsumeBool();
  p.path_lambda_theta = pickInRange(in, 0.0, 100.0);
  p.path_k_theta = pickInRange(in, 0.0, 100.0);
  p.cross_track_gain = pickInRange(in, 0.0, 100.0);
  p.max_heading_offset_rad = pickInRange(in, 0.0, 1.4);
  p.offset_speed_scale_mps = pickInRange(in, 1e-9, 10.0);
  p.extrapolate_desired = in.ConsumeBool();
  p.max_extrapolation_s = pickInRange(in, 0.0, 10.0);
  p.wheel_radius_m = pickInRange(in, 1e-6, 10.0);
  p.axle_track_m = pickInRange(in, 1e-6, 10.0);
  p.max_speed_mps = pickInRange(in, 1e-6, 10.0);
  p.max_reverse_speed_mps = pickInRange(in, 0.0, 10.0);
  p.max_turn_rate_radps = pickInRange(in, 1e-6, 20.0);
  p.max_accel_mps2 = pickInRange(in, 1e-6, 100.0);
  p.max_angular_accel_radps2 = pickInRange(in, 1e-6, 100.0);
  p.preserve_curvature = in.ConsumeBool();
  FUZZ_CHECK(p.validate().empty(), "harness built invalid parameters: %s", p.validate().c_str());
  return p;
}

double nextTime(FuzzedDataProvider& in, double* clock)
{
  const int kind = in.ConsumeIntegralInRange<int>(0, 15);
  double t;
  if (kind < 11)
    t = *clock + in.PickValueInArray({ 0.0, 1.0 / 30.0, 0.1, 0.5, 1.5 }) + pickInRange(in, 0.0, 1e-3);
  else if (kind < 13)
    t = *clock - pickInRange(in, 0.0, 2.0);
  else
    t = pickDouble(in, -1e4, 1e4);
  if (std::isfinite(t))
    *clock = t;
  return t;
}

double near(FuzzedDataProvider& in, double centre, double spread)
{
  return in.ConsumeIntegralInRange<int>(0, 7) ? centre + pickInRange(in, -spread, spread)
                                              : pickDouble(in, centre - spread, centre + spread);
}

bool finiteOutput(const ControlOutput& o)
{
  return o.error.allFinite() && o.error_integral.allFinite() && o.sliding_surface.allFinite() &&
         o.desired_rate.allFinite() && o.u_eq.allFinite() && o.wheel_rates.allFinite() &&
         o.desired_position.allFinite() && std::isfinite(o.v) && std::isfinite(o.omega);
}

void checkSupervisor(FuzzedDataProvider& in)
{
  SupervisorInput s;
  s.have_desired = in.ConsumeBool();
  s.have_odom = in.ConsumeBool();
  s.desired_age_s = pickDouble(in, -1.0, 2.0);
  s.odom_age_s = pickDouble(in, -1.0, 2.0);
  s.desired_invalid = in.ConsumeBool();
  s.odom_invalid = in.ConsumeBool();
  s.planner_status = static_cast<PlannerStatus>(in.ConsumeIntegralInRange<int>(0, 3));
  s.have_snake = in.ConsumeBool();
  s.snake_lost = in.ConsumeBool();
  const double timeout = pickInRange(in, 1e-3, 10.0);
  s.snake_age_s = pickDouble(in, -1.0, 2.0);
  const double camera_timeout = pickInRange(in, 1e-3, 10.0);
  const ControlStatus st = supervise(s, timeout, camera_timeout);
  const bool fresh = s.have_desired && s.have_odom && s.desired_age_s >= 0.0 && s.desired_age_s <= timeout &&
                     s.odom_age_s >= 0.0 && s.odom_age_s <= timeout;
  const bool camera = !s.have_snake || (s.snake_age_s >= 0.0 && s.snake_age_s <= camera_timeout);
  const bool run = !s.desired_invalid && !s.odom_invalid && fresh && camera && !(s.have_snake && s.snake_lost) &&
                   s.planner_status != PlannerStatus::Idle;
  FUZZ_CHECK((st == ControlStatus::RUNNING) == run, "supervisor says %s", statusName(st));
}
void checkPlausibility(FuzzedDataProvider& in)
{
  PlausibilityParams p;
  if (in.ConsumeBool())
  {
    p.max_desired_distance_m = pickInRange(in, 1e-6, 100.0);
    p.max_desired_speed_mps = pickInRange(in, 1e-6, 100.0);
    p.max_desired_path_angle_rate_radps = pickInRange(in, 1e-6, 100.0);
    p.desired_jump_m = pickInRange(in, 1e-6, 100.0);
  }
  FUZZ_CHECK(p.validate().empty(), "harness built invalid plausibility limits: %s", p.validate().c_str());
  DesiredStateGate gate(p);
  OdometryGate odom(p);
  double clock = pickInRange(in, -10.0, 1e4);
  const int n = in.ConsumeIntegralInRange<int>(1, 20);
  for (int i = 0; i < n && in.remaining_bytes() > 0; ++i)
  {
    DesiredPoint d;
    d.stamp_s = nextTime(in, &clock);
    d.x = pickDouble(in, -10.0, 10.0);
    d.y = pickDouble(in, -10.0, 10.0);
    d.speed = pickDouble(in, -5.0, 5.0);
    d.path_angle = pickDouble(in, -4.0, 4.0);
    d.path_angle_rate = pickDouble(in, -10.0, 10.0);
    const Pose2D follower{ pickDouble(in, -10.0, 10.0), pickDouble(in, -10.0, 10.0), pickDouble(in, -4.0, 4.0) };
    const bool with_follower = in.ConsumeBool();
    const uint64_t before = gate.refused();
    const Verdict v = gate.check(d, in.ConsumeBool(), with_follower ? &follower : nullptr);
    FUZZ_CHECK(gate.refused() == before + (v.ok ? 0 : 1), "refusals counted %llu -> %llu",
               static_cast<unsigned long long>(before), static_cast<unsigned long long>(gate.refused()));
    FUZZ_CHECK(v.ok == v.reason.empty(), "verdict %d with reason '%s'", v.ok, v.reason.c_str());
    if (v.ok)
    {
      FUZZ_CHECK(std::fabs(d.speed) <= p.max_desired_speed_mps, "accepted speed %g", d.speed);
      FUZZ_CHECK(std::fabs(d.path_angle_rate) <= p.max_desired_path_angle_rate_radps, "accepted rate %g",
                 d.path_angle_rate);
      FUZZ_CHECK(std::fabs(d.path_angle) <= 3.2, "accepted path angle %g", d.path_angle);
      if (with_follower)
        FUZZ_CHECK(std::hypot(d.x - follower.x, d.y - follower.y) <= p.max_desired_distance_m,
                   "accepted a point %g m away", std::hypot(d.x - follower.x, d.y - follower.y));
    }
    const double now = in.ConsumeBool() ? std::nan("") : pickDouble(in, d.stamp_s - 1.0, d.stamp_s + 1.0);
    const uint64_t odom_before = odom.refused();
    const Verdict vo = odom.check(d.stamp_s, now, follower);
    FUZZ_CHECK(odom.refused() == odom_before + (vo.ok ? 0 : 1) && vo.ok == vo.reason.empty(), "odometry verdict %d",
               vo.ok);
    if (vo.ok && !std::isnan(now))
      FUZZ_CHECK(std::fabs(now - d.stamp_s) <= p.max_odom_age_s, "accepted odometry %g s old", now - d.stamp_s);
  }
  // braking
  CommandLimits l;
  l.max_accel_mps2 = pickInRange(in, 1e-6, 100.0);
  l.max_angular_accel_radps2 = pickInRange(in, 1e-6, 100.0);
  double v = pickDouble(in, -10.0, 10.0), w = pickDouble(in, -20.0, 20.0);
  const int steps = in.ConsumeIntegralInRange<int>(1, 50);
  for (int i = 0; i < steps; ++i)
  {
    const double dt = pickDouble(in, -0.1, 1.0);
    const double v0 = v, w0 = w;
    brakeStep(&v, &w, dt, l);
    FUZZ_CHECK(std::isfinite(v) && std::isfinite(w), "brakeStep gave (%g, %g)", v, w);
    if (!std::isfinite(v0) || !std::isfinite(w0))
    {
      FUZZ_CHECK(v == 0.0 && w == 0.0, "non-finite command braked to (%g, %g)", v, w);
      continue;
    }
    FUZZ_CHECK(std::fabs(v) <= std::fabs(v0) && std::fabs(w) <= std::fabs(w0) && v * v0 >= 0.0 && w * w0 >= 0.0,
               "(%g, %g) -> (%g, %g): grew or changed sign", v0, w0, v, w);
    if (dt > 0.0 && std::isfinite(dt))
    {
      // the rounding of the kept fraction (1 - a dt / |v|) is a few ulps of the command itself: 1e-15 rad/s
      // at real commands, 1e292 at the 9e307 rad/s the fuzzer once braked over 1e300 s
      const double round_v = 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(v0);
      const double round_w = 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(w0);
      FUZZ_CHECK(std::fabs(v0 - v) <= l.max_accel_mps2 * dt * (1 + 1e-12) + 1e-12 + round_v, "v %g -> %g in %g s", v0,
                 v, dt);
      FUZZ_CHECK(std::fabs(w0 - w) <= l.max_angular_accel_radps2 * dt * (1 + 1e-12) + 1e-12 + round_w,
                 "w %g -> %g in %g s", w0, w, dt);
      if (std::fabs(v0) <= l.max_accel_mps2 * dt && std::fabs(w0) <= l.max_angular_accel_radps2 * dt)
        FUZZ_CHECK(v == 0.0 && w == 0.0, "(%g, %g) not stopped after %g s", v0, w0, dt);
    }
    else
      FUZZ_CHECK(v == v0 && w == w0, "no elapsed time, yet (%g, %g) -> (%g, %g)", v0, w0, v, w);
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  ControllerParams params = pickParams(in);
  SlidingModeController c(params);
  double clock = pickInRange(in, -10.0, 1e4);
  Pose2D pose{ pickInRange(in, -10.0, 10.0), pickInRange(in, -10.0, 10.0), pickInRange(in, -4.0, 4.0) };

  // the harness's model of the state the limits depend on
  bool have_desired = false;
  double desired_stamp = 0.0;
  bool have_last_t = false;
  double last_t = 0.0;
  double prev_v = 0.0, prev_w = 0.0;

  const int ops = in.ConsumeIntegralInRange<int>(1, 100);
  for (int op = 0; op < ops && in.remaining_bytes() > 0; ++op)
  {
    switch (in.ConsumeIntegralInRange<int>(0, 15))
    {
      case 0:
      case 1:
      case 2:
      case 3:
      {
        DesiredPoint d;
        d.stamp_s = nextTime(in, &clock);
        d.x = near(in, pose.x, 2.0);
        d.y = near(in, pose.y, 2.0);
        d.path_angle = near(in, pose.yaw, 1.0);
        d.speed = near(in, 0.2, 0.6);
        d.path_angle_rate = near(in, 0.0, 1.0);
        const bool finite = std::isfinite(d.stamp_s) && std::isfinite(d.x) && std::isfinite(d.y) &&
                            std::isfinite(d.path_angle) && std::isfinite(d.speed) && std::isfinite(d.path_angle_rate);
        const bool want = finite && !(have_desired && d.stamp_s < desired_stamp);
        const bool got = c.setDesired(d);
        FUZZ_CHECK(got == want, "setDesired returned %d (finite %d, stamp %g after %g)", got, finite, d.stamp_s,
                   desired_stamp);
        if (got)
        {
          have_desired = true;
          desired_stamp = d.stamp_s;
        }
        FUZZ_CHECK(c.hasDesired() == have_desired, "hasDesired %d", c.hasDesired());
        FUZZ_CHECK(std::isfinite(c.desiredHeadingRate()), "heading rate %g", c.desiredHeadingRate());
        break;
      }
      case 4:
      case 5:
      case 6:
      case 7:
      case 8:
      case 9:
      case 10:
      {
        const double t = nextTime(in, &clock);
        pose.x = near(in, pose.x, 0.1);
        pose.y = near(in, pose.y, 0.1);
        pose.yaw = near(in, pose.yaw, 0.2);
        const ControlOutput o = c.update(t, pose);
        const bool finite_in = std::isfinite(t) && std::isfinite(pose.x) && std::isfinite(pose.y) &&
                               std::isfinite(pose.yaw);
        if (!have_desired || !finite_in)
          FUZZ_CHECK(!o.valid, "valid cycle without a desired state or with a non-finite input");
        if (!o.valid)
        {
          FUZZ_CHECK(o.v == 0.0 && o.omega == 0.0, "invalid cycle commands v %g omega %g", o.v, o.omega);
          have_last_t = false;
          prev_v = prev_w = 0.0;
          // an invalid pose leaves pose as it was for the next cycles' neighbourhood
          if (!finite_in)
            pose = Pose2D{ 0.0, 0.0, 0.0 };
          break;
        }
        double dt = 0.0;
        if (have_last_t)
        {
          dt = t - last_t;
          if (!(dt > 0.0) || dt > 1.0)
            dt = 0.0;
        }
        have_last_t = true;
        last_t = t;
        const ControllerParams& p = c.params();
        FUZZ_CHECK(finiteOutput(o),
                   "non-finite valid output: v %g omega %g error (%g %g %g) integral (%g %g %g) "
                   "surface (%g %g %g) rate (%g %g %g) at pose (%g %g %g)",
                   o.v, o.omega, o.error.x(), o.error.y(), o.error.z(), o.error_integral.x(), o.error_integral.y(),
                   o.error_integral.z(), o.sliding_surface.x(), o.sliding_surface.y(), o.sliding_surface.z(),
                   o.desired_rate.x(), o.desired_rate.y(), o.desired_rate.z(), pose.x, pose.y, pose.yaw);
        const double tol = 1e-9;
        FUZZ_CHECK(
            o.v <= std::max(p.max_speed_mps, prev_v) + tol && o.v >= std::min(-p.max_reverse_speed_mps, prev_v) - tol,
            "v %g outside [%g, %g] (previous %g)", o.v, -p.max_reverse_speed_mps, p.max_speed_mps, prev_v);
        FUZZ_CHECK(std::fabs(o.omega) <= std::max(p.max_turn_rate_radps, std::fabs(prev_w)) + tol,
                   "omega %g beyond %g (previous %g)", o.omega, p.max_turn_rate_radps, prev_w);
        FUZZ_CHECK(std::fabs(o.v - prev_v) <= p.max_accel_mps2 * dt * (1 + 1e-12) + tol,
                   "v %g from %g in %g s: beyond %g m/s^2", o.v, prev_v, dt, p.max_accel_mps2);
        FUZZ_CHECK(std::fabs(o.omega - prev_w) <= p.max_angular_accel_radps2 * dt * (1 + 1e-12) + tol,
                   "omega %g from %g in %g s: beyond %g rad/s^2", o.omega, prev_w, dt, p.max_angular_accel_radps2);
        // (rounding relative to the wheel rates: a 1e-6 m wheel turns at 1e7 rad/s)
        const Eigen::Vector2d back = c.kinematics().wheelRatesToTwist(o.wheel_rates);
        const double wheels = p.wheel_radius_m * o.wheel_rates.cwiseAbs().sum();
        FUZZ_CHECK(std::fabs(back(0) - o.v) <= 1e-12 + 1e-9 * (std::fabs(o.v) + wheels) &&
                       std::fabs(back(1) - o.omega) <= 1e-12 + 1e-9 * (std::fabs(o.omega) + wheels / p.axle_track_m),
                   "wheel rates give (%.17g, %.17g) for (%.17g, %.17g)", back(0), back(1), o.v, o.omega);
        prev_v = o.v;
        prev_w = o.omega;
        break;
      }
      case 11:
      {
        const ControlOutput o = c.stop();
        FUZZ_CHECK(o.v == 0.0 && o.omega == 0.0 && o.valid == have_desired, "stop commands v %g omega %g", o.v,
                   o.omega);
        have_last_t = false;
        prev_v = prev_w = 0.0;
        break;
      }
      case 12:
        c.reset();
        have_desired = false;
        have_last_t = false;
        prev_v = prev_w = 0.0;
        break;
      case 13:
        params = pickParams(in);
        c.setParams(params);  // valid: must not throw
        break;
      case 14:
        checkSupervisor(in);
        break;
      default:
        checkPlausibility(in);
        break;
    }
  }
  return 0;
}
