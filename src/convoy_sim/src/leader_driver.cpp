#include "convoy_sim/leader_driver.h"

#include <convoy_common/geometry.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace convoy_sim
{
namespace
{
void require(bool ok, const std::string& name, double value, const char* range)
{
  if (!ok || !std::isfinite(value))
  {
    std::ostringstream s;
    s << name << " = " << value << ": must be " << range;
    throw std::invalid_argument(s.str());
  }
}

double clampAbs(double x, double limit)
{
  return std::max(-limit, std::min(limit, x));
}
}  // namespace

void LeaderDriverParams::validate() const
{
  require(accel_mps2 > 0.0, "leader_accel_mps2", accel_mps2, "> 0 (m/s^2)");
  require(k_x >= 0.0, "leader_k_x", k_x, ">= 0 (1/s)");
  require(k_y >= 0.0, "leader_k_y", k_y, ">= 0 (1/m^2)");
  require(k_theta >= 0.0, "leader_k_theta", k_theta, ">= 0 (1/m)");
  require(max_correction_mps >= 0.0, "leader_max_correction_mps", max_correction_mps, ">= 0 (m/s)");
  require(max_correction_radps >= 0.0, "leader_max_correction_radps", max_correction_radps, ">= 0 (rad/s)");
}

Pose2D poseAlong(const Pose2D& start, const PathSegment& seg, double s)
{
  Pose2D p = start;
  if (seg.kind == PathSegment::Kind::Straight)
  {
    const double dir = seg.length_m < 0.0 ? -1.0 : 1.0;
    p.x += dir * s * std::cos(start.yaw);
    p.y += dir * s * std::sin(start.yaw);
  }
  else if (seg.kind == PathSegment::Kind::Arc)
  {
    const double turn = seg.angle_rad < 0.0 ? -1.0 : 1.0;
    integrateArc(p, s, turn * s / seg.radius_m);
  }
  return p;
}

LeaderReference::LeaderReference(const Pose2D& start, const std::vector<PathSegment>& path, double accel_mps2)
  : path_(path), accel_(accel_mps2), pose_(start)
{
  if (!(accel_ > 0.0))
    throw std::invalid_argument("leader reference acceleration must be > 0");
  Pose2D p = start;
  for (std::size_t i = 0; i < path_.size(); ++i)
  {
    const PathSegment& seg = path_[i];
    const std::string key = "leader.path[" + std::to_string(i) + "]";
    if (seg.kind == PathSegment::Kind::Arc)
      require(seg.radius_m > 0.0, key + ".radius", seg.radius_m, "> 0 (m)");
    if (seg.kind != PathSegment::Kind::Stop)
      require(seg.speed_mps > 0.0, key + ".speed", seg.speed_mps, "> 0 (m/s)");
    else
      require(seg.duration_s >= 0.0, key + ".stop", seg.duration_s, ">= 0 (s)");
    starts_.push_back(p);
    p = poseAlong(p, seg, segmentLength(i));
    ends_.push_back(p);
  }
}

double LeaderReference::segmentLength(std::size_t i) const
{
  const PathSegment& seg = path_[i];
  switch (seg.kind)
  {
    case PathSegment::Kind::Straight:
      return std::fabs(seg.length_m);
    case PathSegment::Kind::Arc:
      return std::fabs(seg.angle_rad) * seg.radius_m;
    default:
      return 0.0;
  }
}

double LeaderReference::direction(std::size_t i) const
{
  if (i >= path_.size() || path_[i].kind == PathSegment::Kind::Stop)
    return 0.0;
  if (path_[i].kind == PathSegment::Kind::Straight && path_[i].length_m < 0.0)
    return -1.0;
  return 1.0;
}

double LeaderReference::speedCap() const
{
  // |v| may not exceed sqrt(vb^2 + 2 a d) for any boundary b ahead at distance d that must be
  // passed at speed <= vb; stop at the first boundary that requires rest.
  double cap = path_[seg_].speed_mps;
  double d = segmentLength(seg_) - s_;
  const double dir = direction(seg_);
  for (std::size_t j = seg_ + 1;; ++j)
  {
    const bool rest = direction(j) != dir;  // stop, end of path, or reversal
    const double vb = rest ? 0.0 : path_[j].speed_mps;
    cap = std::min(cap, std::sqrt(vb * vb + 2.0 * accel_ * std::max(0.0, d)));
    if (rest)
      break;
    d += segmentLength(j);
  }
  return cap;
}

void LeaderReference::enterNext()
{
  ++seg_;
  s_ = 0.0;
  if (seg_ < path_.size() && direction(seg_) == 0.0)
    speed_ = 0.0;
}

void LeaderReference::updatePose()
{
  if (seg_ < path_.size())
    pose_ = poseAlong(starts_[seg_], path_[seg_], s_);
  else if (!ends_.empty())
    pose_ = ends_.back();
}

BodyTwist LeaderReference::twist() const
{
  BodyTwist tw;
  if (finished() || direction(seg_) == 0.0)
    return tw;
  const PathSegment& seg = path_[seg_];
  tw.v = direction(seg_) * speed_;
  if (seg.kind == PathSegment::Kind::Arc)
    tw.omega = (seg.angle_rad < 0.0 ? -1.0 : 1.0) * speed_ / seg.radius_m;
  return tw;
}

BodyTwist LeaderReference::twistAhead(double lead_s) const
{
  BodyTwist tw = twist();
  if (tw.v == 0.0)
    return tw;
  const double speed = std::max(0.0, std::min(path_[seg_].speed_mps, speed_ + accel_now_ * lead_s));
  tw.omega *= speed / speed_;
  tw.v *= speed / speed_;
  return tw;
}

void LeaderReference::step(double dt)
{
  const double speed_before = speed_;
  const std::size_t seg_before = seg_;
  t_ += dt;
  double left = dt;
  // a few iterations at most: zero-length stops and segments crossed within one step
  for (int guard = 0; left > 0.0 && !finished() && guard < 1000; ++guard)
  {
    const PathSegment& seg = path_[seg_];
    if (seg.kind == PathSegment::Kind::Stop)
    {
      const double need = seg.duration_s - s_;
      if (left < need)
      {
        s_ += left;
        left = 0.0;
      }
      else
      {
        left -= need;
        enterNext();
      }
      continue;
    }
    const double before = speed_;
    speed_ = std::min(speed_ + accel_ * left, speedCap());
    const double ds = 0.5 * (before + speed_) * left;
    const double remaining = segmentLength(seg_) - s_;
    // arrive when the step would reach the end, or when the ramp-down has (numerically) arrived
    if (ds >= remaining || (speedCap() < 1e-9 && remaining < 2.0 * accel_ * left * left))
    {
      const bool rest = direction(seg_ + 1) != direction(seg_);
      const double carry = rest ? 0.0 : ds - remaining;
      enterNext();
      if (rest)
        speed_ = 0.0;
      s_ = std::min(carry, finished() ? 0.0 : segmentLength(seg_));
      left = 0.0;
    }
    else
    {
      s_ += ds;
      left = 0.0;
    }
  }
  accel_now_ = (seg_ == seg_before && dt > 0.0) ? (speed_ - speed_before) / dt : 0.0;
  updatePose();
}

std::vector<Pose2D> LeaderReference::samplePath(const Pose2D& start, const std::vector<PathSegment>& path, double ds)
{
  std::vector<Pose2D> out{ start };
  Pose2D p = start;
  LeaderReference lengths(start, path, 1.0);
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    const double len = lengths.segmentLength(i);
    if (len <= 0.0)
      continue;
    const int n = std::max(1, static_cast<int>(std::ceil(len / ds)));
    for (int k = 1; k <= n; ++k)
      out.push_back(poseAlong(p, path[i], len * k / n));
    p = out.back();
  }
  return out;
}

double LeaderReference::distanceToPolyline(const std::vector<Pose2D>& poly, double x, double y)
{
  std::vector<Eigen::Vector2d> points;
  points.reserve(poly.size());
  for (const Pose2D& p : poly)
    points.emplace_back(p.x, p.y);
  return convoy_common::pointPolylineDistance(Eigen::Vector2d(x, y), points);
}

BodyTwist trackReference(const Pose2D& ref, const BodyTwist& ref_twist, const Pose2D& truth,
                         const LeaderDriverParams& params)
{
  BodyTwist cmd;
  if (ref_twist.v == 0.0 && ref_twist.omega == 0.0)
    return cmd;  // "stop" means zero, exactly
  // error in the base's body frame
  const double dx = ref.x - truth.x, dy = ref.y - truth.y;
  const double c = std::cos(truth.yaw), s = std::sin(truth.yaw);
  const double ex = c * dx + s * dy;
  const double ey = -s * dx + c * dy;
  const double eth = wrapAngle(ref.yaw - truth.yaw);
  const double v_r = ref_twist.v;
  // path following: keep the reference's curvature whatever speed correction is added, so an
  // along-track correction (latency, ramps) does not pull the base off the arc
  const double curvature = v_r != 0.0 ? ref_twist.omega / v_r : 0.0;
  cmd.v = v_r * std::cos(eth) + clampAbs(params.k_x * ex, params.max_correction_mps);
  if (v_r != 0.0 && cmd.v * v_r < 0.0)
    cmd.v = 0.0;  // never drive against the reference's direction
  const double sign = v_r < 0.0 ? -1.0 : 1.0;
  cmd.omega = curvature * cmd.v + clampAbs(std::fabs(cmd.v) * (params.k_y * ey * sign + params.k_theta * std::sin(eth)),
                                           params.max_correction_radps);
  if (v_r == 0.0)
    cmd.omega = ref_twist.omega + clampAbs(params.k_theta * std::sin(eth), params.max_correction_radps);
  return cmd;
}

}  // namespace convoy_sim
