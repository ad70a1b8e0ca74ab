#include "convoy_control/closed_loop_sim.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "convoy_control/diff_drive_kinematics.h"
#include "convoy_control/sliding_mode_controller.h"
#include "convoy_control/tustin_low_pass.h"

namespace convoy_control
{
namespace
{
struct TrajPoint
{
  double x, y, th, w;
};

/// The point at arc length d moving at speed v.
TrajPoint trajectory(const SimScenario& s, double d, double v)
{
  if (!s.circle)
    return { d, 0.0, 0.0, 0.0 };
  const double a = d / s.radius_m;
  return { s.radius_m * std::sin(a), s.radius_m * (1.0 - std::cos(a)), wrapAngle(a), v / s.radius_m };
}
}  // namespace

SimResult runClosedLoop(const SimScenario& sc, const ControllerParams& params, bool record)
{
  SlidingModeController ctrl(params);
  std::mt19937 rng(sc.seed);
  std::normal_distribution<double> n01(0.0, 1.0);

  const double dt = 1.0 / sc.rate_hz;
  const int steps = static_cast<int>(std::lround(sc.duration_s * sc.rate_hz));
  const int substeps = 10;
  Pose2D pose{ sc.along_offset_m, sc.lateral_offset_m, sc.heading_offset_rad };
  double jx = 0.0, jy = 0.0, jth = 0.0, next_jump = sc.jitter_period_s;

  TustinLowPass speed_filter(sc.speed_filter_hz > 0.0 ? sc.speed_filter_hz : 1.0);
  double arc = 0.0, speed = 0.0;
  const double steady_from = sc.hold_s + 0.5 * (sc.duration_s - sc.hold_s);

  SimResult r;
  double sum_sq = 0.0, steady_sq = 0.0;
  int count = 0, steady_count = 0;
  for (int i = 0; i <= steps; ++i)
  {
    const double t = i * dt;
    const double target_speed = t >= sc.hold_s ? sc.speed_mps : 0.0;
    speed = sc.speed_filter_hz > 0.0 ? speed_filter.update(target_speed, dt) : target_speed;
    if (i > 0)
      arc += speed * dt;
    if ((sc.jitter_pos_m > 0.0 || sc.jitter_angle_rad > 0.0) && t >= next_jump)
    {
      jx = sc.jitter_pos_m * n01(rng);
      jy = sc.jitter_pos_m * n01(rng);
      jth = sc.jitter_angle_rad * n01(rng);
      next_jump += sc.jitter_period_s;
    }
    const TrajPoint p = trajectory(sc, arc, speed);
    DesiredPoint d;
    d.stamp_s = t;
    d.x = p.x + jx;
    d.y = p.y + jy;
    d.path_angle = wrapAngle(p.th + jth);
    d.speed = speed;
    d.path_angle_rate = p.w;
    ctrl.setDesired(d);
    const ControlOutput out = ctrl.update(t, pose);

    const double ex = pose.x - d.x, ey = pose.y - d.y;
    const double err = std::hypot(ex, ey);
    const double cross = std::abs(-std::sin(d.path_angle) * ex + std::cos(d.path_angle) * ey);
    r.max_heading_dev_rad = std::max(r.max_heading_dev_rad, std::abs(wrapAngle(pose.yaw - d.path_angle)));
    r.max_speed_mps = std::max(r.max_speed_mps, std::abs(out.v));
    r.max_turn_rate_radps = std::max(r.max_turn_rate_radps, std::abs(out.omega));
    if (!r.settled && err < kSettleThresholdM)
    {
      r.settled = true;
      r.settle_time_s = t;
    }
    if (r.settled)
    {
      r.max_error_m = std::max(r.max_error_m, err);
      r.max_cross_track_m = std::max(r.max_cross_track_m, cross);
      sum_sq += err * err;
      ++count;
    }
    if (t >= steady_from)
    {
      r.steady_max_error_m = std::max(r.steady_max_error_m, err);
      steady_sq += err * err;
      ++steady_count;
    }
    r.final_error_m = err;
    if (record)
    {
      r.t.push_back(t);
      r.x.push_back(pose.x);
      r.y.push_back(pose.y);
      r.theta.push_back(pose.yaw);
      r.xd.push_back(d.x);
      r.yd.push_back(d.y);
      r.v.push_back(out.v);
      r.omega.push_back(out.omega);
    }
    // the unicycle holds the command for one control period (exact arcs in substeps)
    const double h = dt / substeps;
    for (int k = 0; k < substeps; ++k)
    {
      pose.x += out.v * std::cos(pose.yaw + 0.5 * out.omega * h) * h;
      pose.y += out.v * std::sin(pose.yaw + 0.5 * out.omega * h) * h;
      pose.yaw = wrapAngle(pose.yaw + out.omega * h);
    }
  }
  if (steady_count > 0)
    r.steady_rms_error_m = std::sqrt(steady_sq / steady_count);
  if (count > 0)
    r.rms_error_m = std::sqrt(sum_sq / count);
  else
    r.max_error_m = r.final_error_m;
  return r;
}

std::vector<SimScenario> benchmarkScenarios()
{
  std::vector<SimScenario> v;
  auto add = [&v](const std::string& name, bool circle, double speed, double duration, double along, double lateral,
                  double jitter_pos, double jitter_angle) {
    SimScenario s;
    s.name = name;
    s.circle = circle;
    s.speed_mps = speed;
    s.duration_s = duration;
    s.along_offset_m = along;
    s.lateral_offset_m = lateral;
    s.jitter_pos_m = jitter_pos;
    s.jitter_angle_rad = jitter_angle;
    v.push_back(s);
  };
  add("line_5cm_s", false, 0.05, 70.0, -0.5, 0.0, 0.0, 0.0);
  add("line_0.5m_s", false, 0.5, 40.0, -0.5, 0.0, 0.0, 0.0);
  add("circle_5cm_s", true, 0.05, 130.0, -0.5, 0.0, 0.0, 0.0);
  add("circle_0.5m_s", true, 0.5, 50.0, -0.5, 0.0, 0.0, 0.0);
  add("circle_5cm_s_lateral_0.1m", true, 0.05, 130.0, -0.5, 0.1, 0.0, 0.0);
  add("circle_0.5m_s_lateral_0.1m", true, 0.5, 50.0, -0.5, 0.1, 0.0, 0.0);
  add("circle_5cm_s_jitter", true, 0.05, 130.0, -0.5, 0.0, 0.005, 0.02);
  add("circle_0.5m_s_jitter", true, 0.5, 50.0, -0.5, 0.0, 0.005, 0.02);
  return v;
}

}  // namespace convoy_control
