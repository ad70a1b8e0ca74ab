#include "convoy_sim/diff_drive.h"

#include <algorithm>
#include <cmath>

namespace convoy_sim
{
namespace
{
/// Slip noise is specified per this much travel time, so its effect does not depend on the substep.
constexpr double kSlipReferenceStep = 0.01;

double clampAbs(double x, double limit)
{
  return std::max(-limit, std::min(limit, x));
}

/// Moves `current` towards `target` by at most rate*h (rate 0 = jump at the start of the step).
/// Returns the new value; `mean` gets the exact mean over the step of the piecewise-linear ramp.
double ramp(double current, double target, double rate, double h, double& mean)
{
  const double delta = target - current;
  if (rate <= 0.0 || delta == 0.0)
  {
    mean = target;
    return target;
  }
  const double tau = std::fabs(delta) / rate;  // time to reach the target
  if (tau >= h)
  {
    const double next = current + clampAbs(delta, rate * h);
    mean = 0.5 * (current + next);
    return next;
  }
  mean = (0.5 * (current + target) * tau + target * (h - tau)) / h;
  return target;
}
}  // namespace

DiffDrive::DiffDrive(const DiffDriveParams& params, const Pose2D& start)
  : params_(params), truth_(start), rng_(params.seed)
{
  params_.validate();
}

void DiffDrive::start(double t)
{
  t_ = t;
  started_ = true;
}

void DiffDrive::resetTime(double t)
{
  t_ = t;
  started_ = true;
  has_cmd_ = false;  // a stale command must not outlive a time jump
}

bool DiffDrive::setCommand(double t, double v, double omega)
{
  if (!std::isfinite(v) || !std::isfinite(omega))
    return false;
  if (!advance(t))
    return false;
  if (std::abs(v) > params_.max_speed_mps || std::abs(omega) > params_.maxYawRate())
    ++clipped_commands_;
  cmd_.v = v;  // kept as commanded (command()); the motion is limited in substep()
  cmd_.omega = omega;
  has_cmd_ = true;
  cmd_deadline_ = t_ + params_.cmd_timeout_s;
  return true;
}

bool DiffDrive::advance(double t)
{
  if (!started_)
    start(t);
  if (!std::isfinite(t) || t < t_)
    return false;
  while (t - t_ > 1e-12)
  {
    double h = std::min(params_.max_substep_s, t - t_);
    // split the step at the watchdog deadline so the stop starts exactly there
    if (has_cmd_ && cmd_deadline_ > t_ && cmd_deadline_ < t_ + h)
      h = cmd_deadline_ - t_;
    substep(h);
    t_ += h;
  }
  t_ = t;
  return true;
}

double DiffDrive::rightWheelRate() const
{
  return (vel_.v + 0.5 * params_.axle_track_m * vel_.omega) / params_.wheelRadius();
}

double DiffDrive::leftWheelRate() const
{
  return (vel_.v - 0.5 * params_.axle_track_m * vel_.omega) / params_.wheelRadius();
}

void DiffDrive::substep(double h)
{
  BodyTwist target;
  if (enabled_ && !watchdogExpired())
  {
    target.v = clampAbs(cmd_.v, params_.max_speed_mps);
    target.omega = clampAbs(cmd_.omega, params_.maxYawRate());
  }
  // mean body velocity over the substep (exact for the ramps of v and omega separately)
  double v = 0.0, w = 0.0;
  vel_.v = ramp(vel_.v, target.v, params_.max_accel_mps2, h, v);
  vel_.omega = ramp(vel_.omega, target.omega, params_.maxYawAccel(), h, w);

  // wheel rates (rad/s) from the body velocity, then the true motion from the true wheels
  const double r = params_.wheelRadius();
  const double b = params_.axle_track_m;
  const double rate_r = (v + 0.5 * b * w) / r;
  const double rate_l = (v - 0.5 * b * w) / r;
  const double dr_true = rate_r * h * r;
  const double dl_true = rate_l * h * r;
  integrateArc(truth_, 0.5 * (dr_true + dl_true), (dr_true - dl_true) / b);

  // odometry: what the encoders report, with the radius the odometry assumes
  const double dr = measuredTravel(angle_right_, rate_r * h, params_.wheel_radius_error_right, h);
  const double dl = measuredTravel(angle_left_, rate_l * h, params_.wheel_radius_error_left, h);
  const double ds = 0.5 * (dr + dl);
  const double dth = (dr - dl) / b;
  integrateArc(odom_, ds, dth);
  if (h > 0.0)
  {
    odom_vel_.v = ds / h;
    odom_vel_.omega = dth / h;
  }
}

double DiffDrive::measuredTravel(double& wheel_angle, double dangle, double radius_error, double h)
{
  double measured_angle = dangle;
  if (params_.encoder_ticks_per_m > 0.0)
  {
    const double ticks_per_rad = params_.encoder_ticks_per_m * params_.wheelRadius();
    const double before = std::floor(wheel_angle * ticks_per_rad);
    const double after = std::floor((wheel_angle + dangle) * ticks_per_rad);
    measured_angle = (after - before) / ticks_per_rad;
  }
  wheel_angle += dangle;
  double travel = measured_angle * params_.wheelRadius() * (1.0 + radius_error);
  if (params_.slip_noise > 0.0 && h > 0.0)
  {
    // relative noise with variance growing linearly in travel time, independent of the substep
    const double sigma = params_.slip_noise * std::sqrt(kSlipReferenceStep / h);
    travel *= 1.0 + sigma * normal_(rng_);
  }
  return travel;
}

}  // namespace convoy_sim
