#include "convoy_control/sliding_mode_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace convoy_control
{
namespace
{
/// Finite-difference samples further apart than this are not differenced (a gap, not a rate).
constexpr double kMaxDifferenceGapS = 1.0;
/// Integration steps longer than this are treated as a restart (no integration, no ramp credit).
constexpr double kMaxCycleS = 1.0;
/// cos(e_th) floor of the along-track speed law: never more than twice the speed demand.
constexpr double kMinCosHeadingError = 0.5;

CommandLimits limitsOf(const ControllerParams& p)
{
  CommandLimits l;
  l.max_speed_mps = p.max_speed_mps;
  l.max_reverse_speed_mps = p.max_reverse_speed_mps;
  l.max_turn_rate_radps = p.max_turn_rate_radps;
  l.max_accel_mps2 = p.max_accel_mps2;
  l.max_angular_accel_radps2 = p.max_angular_accel_radps2;
  l.preserve_curvature = p.preserve_curvature;
  return l;
}

bool finite(const DesiredPoint& d)
{
  return std::isfinite(d.stamp_s) && std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.path_angle) &&
         std::isfinite(d.speed) && std::isfinite(d.path_angle_rate);
}
}  // namespace

SlidingModeController::SlidingModeController(const ControllerParams& params)
  : params_(params)
  , kin_(params.wheel_radius_m, params.axle_track_m)
  , limiter_(limitsOf(params))
  , heading_rate_filter_(params.cutoff_hz)
{
  const std::string problems = params.validate();
  if (!problems.empty())
    throw std::invalid_argument("convoy_control: invalid parameters: " + problems);
}

void SlidingModeController::setParams(const ControllerParams& params)
{
  const std::string problems = params.validate();
  if (!problems.empty())
    throw std::invalid_argument("convoy_control: invalid parameters: " + problems);
  if (params.law != params_.law)
    integral_.setZero();
  params_ = params;
  kin_ = DiffDriveKinematics(params.wheel_radius_m, params.axle_track_m);
  limiter_.setLimits(limitsOf(params));
  heading_rate_filter_.setCutoff(params.cutoff_hz);
}

void SlidingModeController::reset()
{
  have_desired_ = false;
  have_last_t_ = false;
  last_saturated_ = false;
  integral_.setZero();
  heading_rate_filter_.reset();
  limiter_.reset();
}

bool SlidingModeController::setDesired(const DesiredPoint& d)
{
  if (!finite(d))
    return false;
  if (have_desired_)
  {
    const double dt = d.stamp_s - desired_.stamp_s;
    if (dt < 0.0)
      return false;
    // Eq 5.14: finite difference of the (wrapped) path angle; Eq 5.15: Tustin low-pass
    if (dt > 0.0 && dt <= kMaxDifferenceGapS)
      heading_rate_filter_.update(wrapAngle(d.path_angle - desired_.path_angle) / dt, dt);
  }
  desired_ = d;
  desired_.path_angle = wrapAngle(d.path_angle);
  have_desired_ = true;
  return true;
}

double SlidingModeController::desiredHeadingRate() const
{
  if (params_.heading_rate_source == HeadingRateSource::PLANNER)
    return have_desired_ ? desired_.path_angle_rate : 0.0;
  return heading_rate_filter_.value();
}

ControlOutput SlidingModeController::stop()
{
  limiter_.reset();
  have_last_t_ = false;
  last_saturated_ = false;
  ControlOutput out;
  out.error_integral = integral_;
  out.valid = have_desired_;
  return out;
}

void SlidingModeController::integrate(Eigen::Vector3d* integral, const Eigen::Vector3d& error, double dt) const
{
  // Eq 5.12 (Riemann sum). Anti-windup: conditional integration (not while the last command was
  // clipped by a limit) and a clamp on each surface's integral term |Lambda_i I_i|.
  if (params_.anti_windup && last_saturated_)
    return;
  *integral += error * dt;
  if (!params_.anti_windup)
    return;
  for (int i = 0; i < 3; ++i)
  {
    const double bound = params_.max_integral_term(i) / params_.lambda(i);
    (*integral)(i) = std::clamp((*integral)(i), -bound, bound);
  }
}

ControlOutput SlidingModeController::update(double t, const Pose2D& pose, double speed_cap)
{
  if (!have_desired_ || !std::isfinite(t) || !std::isfinite(pose.x) || !std::isfinite(pose.y) ||
      !std::isfinite(pose.yaw))
  {
    ControlOutput out = stop();
    out.valid = false;
    return out;
  }
  double dt = 0.0;
  if (have_last_t_)
  {
    dt = t - last_t_;
    if (!(dt > 0.0) || dt > kMaxCycleS)
      dt = 0.0;  // repeated or backwards time, or a long pause: no integration, no ramp credit
  }
  last_t_ = t;
  have_last_t_ = true;

  // the desired point, moved along its path angle by v_d * age between planner updates
  double age = params_.extrapolate_desired ? std::clamp(t - desired_.stamp_s, 0.0, params_.max_extrapolation_s) : 0.0;
  const double th_p = desired_.path_angle;
  const double v_d = desired_.speed;
  const Eigen::Vector3d xd(desired_.x + v_d * std::cos(th_p) * age, desired_.y + v_d * std::sin(th_p) * age, th_p);
  // Eq 5.13 in REP-103 form, heading rate from Eq 5.14-5.15 (or the planner)
  const Eigen::Vector3d xdot_d(v_d * std::cos(th_p), v_d * std::sin(th_p), desiredHeadingRate());

  ControlOutput out;
  out.valid = true;
  out.desired_rate = xdot_d;
  out.desired_position = xd.head<2>();
  out.error = Eigen::Vector3d(pose.x - xd.x(), pose.y - xd.y(), wrapAngle(pose.yaw - th_p));

  if (params_.law == ControlLaw::SLIDING_MODE)
    slidingMode(pose, xd, xdot_d, dt, &out);
  else
    pathFrame(pose, xd, xdot_d, dt, &out);

  // finite inputs far out of any real range (a desired point 1e308 m away) overflow on the way:
  // nothing non-finite is ever published, and an overflowed integral does not stick
  if (!std::isfinite(out.v) || !std::isfinite(out.omega) || !out.error.allFinite() || !out.error_integral.allFinite() ||
      !out.sliding_surface.allFinite() || !out.desired_rate.allFinite() || !out.u_eq.allFinite() ||
      !out.desired_position.allFinite())
  {
    if (!integral_.allFinite())
      integral_.setZero();
    ControlOutput bad = stop();
    bad.valid = false;
    return bad;
  }
  out.saturated = limiter_.apply(&out.v, &out.omega, dt, speed_cap);
  last_saturated_ = out.saturated;
  out.wheel_rates = kin_.twistToWheelRates(out.v, out.omega);
  return out;
}

ControlOutput SlidingModeController::pursue(double t, const Eigen::Vector2d& leader)
{
  if (!std::isfinite(t) || !leader.allFinite())
  {
    ControlOutput out = stop();
    out.valid = false;
    return out;
  }
  double dt = 0.0;
  if (have_last_t_)
  {
    dt = t - last_t_;
    if (!(dt > 0.0) || dt > kMaxCycleS)
      dt = 0.0;
  }
  last_t_ = t;
  have_last_t_ = true;
  ControlOutput out;
  out.valid = true;
  const double range = leader.norm(), bearing = std::atan2(leader.y(), leader.x());
  out.error = Eigen::Vector3d(range - params_.pursuit_distance_m, 0.0, bearing);
  out.v = std::max(0.0, params_.pursuit_speed_gain * (range - params_.pursuit_distance_m));
  out.omega = params_.pursuit_turn_gain * bearing;
  out.saturated = limiter_.apply(&out.v, &out.omega, dt);
  last_saturated_ = out.saturated;
  out.wheel_rates = kin_.twistToWheelRates(out.v, out.omega);
  return out;
}

void SlidingModeController::slidingMode(const Pose2D& pose, const Eigen::Vector3d& /*xd*/,
                                        const Eigen::Vector3d& xdot_d, double dt, ControlOutput* out)
{
  const Eigen::Vector3d& e = out->error;
  integrate(&integral_, e, dt);
  const Eigen::Vector3d s = e + params_.lambda.cwiseProduct(integral_);  // Eq 5.3
  const Eigen::Matrix<double, 2, 3> B_pinv = kin_.pseudoInverse(pose.yaw);
  const Eigen::Vector2d u_eq = B_pinv * (xdot_d - params_.lambda.cwiseProduct(e));                 // Eq 5.6
  const Eigen::Vector2d u = u_eq - B_pinv * params_.k.cwiseProduct(saturate(s, params_.epsilon));  // Eq 5.9
  const Eigen::Vector2d twist = kin_.wheelRatesToTwist(u);                                         // Eq 5.10
  out->error_integral = integral_;
  out->sliding_surface = s;
  out->u_eq = u_eq;
  out->v = twist(0);
  out->omega = twist(1);
}

void SlidingModeController::pathFrame(const Pose2D& pose, const Eigen::Vector3d& xd, const Eigen::Vector3d& xdot_d,
                                      double dt, ControlOutput* out)
{
  const double th_p = xd.z();
  const double c = std::cos(th_p), sn = std::sin(th_p);
  const double ex = pose.x - xd.x(), ey = pose.y - xd.y();
  const double e_a = c * ex + sn * ey;                  // along-track, + ahead of the desired point
  const double e_c = -sn * ex + c * ey;                 // cross-track, + left of the path
  const double e_th = out->error.z();                   // th - th_p, wrapped
  const double v_d = c * xdot_d.x() + sn * xdot_d.y();  // signed: the desired point may back off
  const double w_p = xdot_d.z();
  const double l1 = params_.lambda.x(), l3 = params_.path_lambda_theta;
  const double k1 = params_.k.x(), k3 = params_.path_k_theta;
  const double eps = params_.epsilon;

  // along-track: e_a' = v cos(e_th) - v_d + w_p e_c  ->  e_a' = -l1 e_a - k1 sat(s_a / eps)
  const double cos_th = std::max(std::cos(e_th), kMinCosHeadingError);
  const double v_eq = (v_d - w_p * e_c - l1 * e_a) / cos_th;

  // heading offset from the cross-track error, faded in with the speed demand
  const double d_max = params_.max_heading_offset_rad;
  const double sigma = std::clamp(v_eq / params_.offset_speed_scale_mps, -1.0, 1.0);
  double delta = 0.0, delta_rate = 0.0;
  if (d_max > 0.0 && params_.cross_track_gain > 0.0)
  {
    const double g = std::tanh(params_.cross_track_gain * e_c / d_max);
    delta = -d_max * g * sigma;
    const double e_c_rate = v_eq * std::sin(e_th) - w_p * e_a;  // path-frame kinematics
    delta_rate = -params_.cross_track_gain * (1.0 - g * g) * sigma * e_c_rate;
  }
  const double e_h = wrapAngle(e_th - delta);

  Eigen::Vector3d err(e_a, 0.0, e_h);
  integrate(&integral_, err, dt);
  integral_.y() = 0.0;
  const double s_a = e_a + l1 * integral_.x();
  const double s_h = e_h + l3 * integral_.z();

  const double v = v_eq - k1 * saturate(s_a, eps) / cos_th;
  const double w_eq = w_p + delta_rate - l3 * e_h;
  const double w = w_eq - k3 * saturate(s_h, eps);

  out->error_integral = integral_;
  out->sliding_surface = Eigen::Vector3d(s_a, e_c, s_h);
  out->u_eq = kin_.twistToWheelRates(v_eq, w_eq);
  out->v = v;
  out->omega = w;
}

}  // namespace convoy_control
