#include "convoy_control/input_plausibility.h"

#include <convoy_common/angles.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace convoy_control
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr double kAngleSlackRad = 1e-9;  // rounding of a wrapped angle

Verdict refuse(uint64_t* count, const std::string& reason)
{
  ++*count;
  return Verdict{ false, reason };
}

std::string describe(const char* field, double value, const char* limit_text, double limit, const char* unit)
{
  std::ostringstream s;
  s << field << " = " << value << " " << unit << ": allowed " << limit_text << " " << limit << " " << unit;
  return s.str();
}

double elapsed(double t, double t_last)
{
  const double dt = t - t_last;
  return dt > 0.0 && std::isfinite(dt) ? dt : 0.0;
}
}  // namespace

std::string PlausibilityParams::validate() const
{
  PlausibilityParams copy = *this;  // forEachParam takes fields by reference
  convoy_common::ParamErrors errors;
  copy.forEachParam(errors);
  return errors.str();
}

Verdict DesiredStateGate::check(const DesiredPoint& d, bool has_path, const Pose2D* follower)
{
  const PlausibilityParams& p = params_;
  if (!std::isfinite(d.stamp_s) || !std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.path_angle))
    return refuse(&refused_, "stamp, x, y or path_angle not finite");
  if (!(std::abs(d.speed) <= p.max_desired_speed_mps))
    return refuse(&refused_, describe("speed", d.speed, "|speed| <=", p.max_desired_speed_mps, "m/s"));
  if (!(std::abs(d.path_angle_rate) <= p.max_desired_path_angle_rate_radps))
    return refuse(&refused_, describe("path_angle_rate", d.path_angle_rate,
                                      "|path_angle_rate| <=", p.max_desired_path_angle_rate_radps, "rad/s"));
  if (!(std::abs(d.path_angle) <= kPi + kAngleSlackRad))
    return refuse(&refused_, describe("path_angle", d.path_angle, "|path_angle| <=", kPi, "rad"));
  if (follower)
  {
    const double dist = std::hypot(d.x - follower->x, d.y - follower->y);
    if (!(dist <= p.max_desired_distance_m))
      return refuse(&refused_,
                    describe("distance of (x, y) from the follower", dist, "<=", p.max_desired_distance_m, "m"));
  }
  if (has_path && have_last_)
  {
    const double jump = std::hypot(d.x - last_.x, d.y - last_.y);
    const double allowed = p.max_desired_speed_mps * elapsed(d.stamp_s, last_.stamp_s) + p.desired_jump_m;
    if (!(jump <= allowed))
      return refuse(&refused_, describe("jump of (x, y) from the last accepted state", jump,
                                        "max_desired_speed_mps * elapsed + desired_jump_m =", allowed, "m"));
  }
  if (has_path)
  {
    have_last_ = true;
    last_ = d;
  }
  return Verdict{};
}

Verdict OdometryGate::check(double stamp_s, double now_s, const Pose2D& pose)
{
  const PlausibilityParams& p = params_;
  if (!std::isfinite(stamp_s) || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw))
    return refuse(&refused_, "stamp or pose not finite");
  if (!std::isnan(now_s))
  {
    const double age = now_s - stamp_s;
    if (!(std::abs(age) <= p.max_odom_age_s))
      return refuse(&refused_, describe("age of header.stamp", age, "|age| <=", p.max_odom_age_s, "s"));
  }
  if (have_last_)
  {
    const double dt = elapsed(stamp_s, last_stamp_s_);
    const double jump = std::hypot(pose.x - last_.x, pose.y - last_.y);
    const double allowed = p.max_odom_speed_mps * dt + p.odom_jump_m;
    if (!(jump <= allowed))
      return refuse(&refused_,
                    describe("position jump", jump, "max_odom_speed_mps * elapsed + odom_jump_m =", allowed, "m"));
    const double turn = std::abs(convoy_common::wrapAngle(pose.yaw - last_.yaw));
    const double allowed_turn = p.max_odom_turn_rate_radps * dt + p.odom_yaw_jump_rad;
    if (!(turn <= allowed_turn))
      return refuse(
          &refused_,
          describe("yaw jump", turn, "max_odom_turn_rate_radps * elapsed + odom_yaw_jump_rad =", allowed_turn, "rad"));
  }
  have_last_ = true;
  last_stamp_s_ = stamp_s;
  last_ = pose;
  return Verdict{};
}

void brakeStep(double* v, double* omega, double dt, const CommandLimits& limits)
{
  if (!std::isfinite(*v) || !std::isfinite(*omega) || !(dt > 0.0) || !std::isfinite(dt))
  {
    // no elapsed time: hold the command (a repeated cycle), unless it is not a number
    if (!std::isfinite(*v) || !std::isfinite(*omega))
      *v = *omega = 0.0;
    return;
  }
  if (std::abs(*v) <= limits.max_accel_mps2 * dt && std::abs(*omega) <= limits.max_angular_accel_radps2 * dt)
  {
    *v = *omega = 0.0;  // stops within this step
    return;
  }
  // the smallest fraction kept such that neither deceleration exceeds its limit: the component
  // that takes longer to stop sets the pace, and both reach zero together
  double keep = 0.0;
  if (*v != 0.0)
    keep = std::max(keep, 1.0 - limits.max_accel_mps2 * dt / std::abs(*v));
  if (*omega != 0.0)
    keep = std::max(keep, 1.0 - limits.max_angular_accel_radps2 * dt / std::abs(*omega));
  *v *= keep;
  *omega *= keep;
}

}  // namespace convoy_control
