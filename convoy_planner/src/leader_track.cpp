#include "convoy_planner/leader_track.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace convoy_planner
{
std::string LeaderTrackParams::validate() const
{
  LeaderTrackParams copy = *this;  // forEachParam takes fields by reference
  convoy_common::ParamErrors errors;
  copy.forEachParam(errors);
  return errors.str();
}

LeaderTrack::LeaderTrack(const LeaderTrackParams& params) : params_(params)
{
  convoy_common::throwIfInvalid(params_.validate(), "LeaderTrack");
}

void LeaderTrack::setParams(const LeaderTrackParams& params)
{
  convoy_common::throwIfInvalid(params.validate(), "LeaderTrack");
  params_ = params;
}

void LeaderTrack::reset()
{
  initialized_ = false;
  history_.clear();
  decisions_.clear();
  accepted_ = refused_ = 0;
}

LeaderTrack::Mat6 LeaderTrack::transition(double dt)
{
  Mat6 F = Mat6::Identity();
  for (int i = 0; i < 2; ++i)
  {
    F(i, 2 + i) = dt;
    F(i, 4 + i) = 0.5 * dt * dt;
    F(2 + i, 4 + i) = dt;
  }
  return F;
}

LeaderTrack::Mat6 LeaderTrack::processNoise(double dt) const
{
  // white jerk of spectral density q = sigma_j^2, integrated exactly over dt (per axis)
  const double q = params_.jerk_sigma_mps3 * params_.jerk_sigma_mps3;
  const double d2 = dt * dt, d3 = d2 * dt, d4 = d3 * dt, d5 = d4 * dt;
  Eigen::Matrix3d Q1;
  Q1 << d5 / 20.0, d4 / 8.0, d3 / 6.0, d4 / 8.0, d3 / 3.0, d2 / 2.0, d3 / 6.0, d2 / 2.0, dt;
  Q1 *= q;
  Mat6 Q = Mat6::Zero();
  for (int i = 0; i < 2; ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        Q(2 * r + i, 2 * c + i) = Q1(r, c);
  return Q;
}

void LeaderTrack::start(double t, const Eigen::Vector2d& p)
{
  x_.setZero();
  x_.head<2>() = p;
  P_.setZero();
  const double s = params_.sigma_m * params_.sigma_m;
  const double sv = params_.init_speed_sigma_mps * params_.init_speed_sigma_mps;
  const double sa = params_.init_accel_sigma_mps2 * params_.init_accel_sigma_mps2;
  for (int i = 0; i < 2; ++i)
  {
    P_(i, i) = s;
    P_(2 + i, 2 + i) = sv;
    P_(4 + i, 4 + i) = sa;
  }
  t_ = t;
  initialized_ = true;
  history_.clear();
  history_.push_back({ t_, x_, P_ });
}

double LeaderTrack::nis(double t0, const Vec6& x, const Mat6& P, double t, const Eigen::Vector2d& p) const
{
  const double dt = t - t0;
  const Mat6 F = transition(dt);
  const Mat6 Pp = F * P * F.transpose() + processNoise(dt);
  const Eigen::Vector2d nu = p - (F * x).head<2>();
  const Eigen::Matrix2d S = Pp.topLeftCorner<2, 2>() + params_.sigma_m * params_.sigma_m * Eigen::Matrix2d::Identity();
  return nu.dot(S.ldlt().solve(nu));
}

bool LeaderTrack::remember(double t, bool decision)
{
  decisions_.emplace_back(t, decision);
  while (decisions_.size() > 256)
    decisions_.pop_front();
  if (decision)
    ++accepted_;
  else
    ++refused_;
  return decision;
}

bool LeaderTrack::decideLate(double t, const Eigen::Vector2d& p)
{
  // the newest stored state at or before t (none: older than what is kept)
  auto it = history_.rend();
  if (t_ - t <= params_.late_s)
    for (auto h = history_.rbegin(); h != history_.rend(); ++h)
      if (h->t <= t)
      {
        it = h;
        break;
      }
  if (it == history_.rend())
  {
    last_nis_ = std::numeric_limits<double>::infinity();
    return remember(t, false);
  }
  last_nis_ = nis(it->t, it->x, it->P, t, p);
  return remember(t, last_nis_ <= params_.gate_nis);
}

bool LeaderTrack::update(double t, const Eigen::Vector2d& p)
{
  for (auto d = decisions_.rbegin(); d != decisions_.rend(); ++d)
    if (d->first == t)
      return d->second;  // the same frame again (its breadcrumb after its leader position)
  if (!std::isfinite(t) || !p.allFinite())
    return false;
  if (!initialized_ || t - t_ > params_.reinit_s || t < t_ - params_.reinit_s)
  {
    start(t, p);  // a new track (the first measurement, after a long silence, or time went far back)
    last_nis_ = 0.0;
    return remember(t, true);
  }
  if (t <= t_)
    return decideLate(t, p);  // out of order: gated against the track at its time, the track unchanged
  const double dt = t - t_;
  const Mat6 F = transition(dt);
  const Vec6 xp = F * x_;
  const Mat6 Pp = F * P_ * F.transpose() + processNoise(dt);
  Eigen::Matrix<double, 2, 6> H = Eigen::Matrix<double, 2, 6>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  const Eigen::Vector2d nu = p - xp.head<2>();
  const Eigen::Matrix2d S = Pp.topLeftCorner<2, 2>() + params_.sigma_m * params_.sigma_m * Eigen::Matrix2d::Identity();
  last_nis_ = nu.dot(S.ldlt().solve(nu));
  if (!(last_nis_ <= params_.gate_nis))
    return remember(t, false);
  const Eigen::Matrix<double, 6, 2> K = Pp * H.transpose() * S.inverse();
  x_ = xp + K * nu;
  P_ = (Mat6::Identity() - K * H) * Pp;
  P_ = 0.5 * (P_ + P_.transpose());
  t_ = t;
  history_.push_back({ t_, x_, P_ });
  // keep what a measurement up to late_s old needs: the newest state at or before t_ - late_s, and all after it
  while (history_.size() > 1 && history_[1].t <= t_ - params_.late_s)
    history_.pop_front();
  return remember(t, true);
}

double LeaderTrack::accelAlong() const
{
  const Eigen::Vector2d v = velocity();
  const double s = v.norm();
  return s < 0.01 ? 0.0 : acceleration().dot(v) / s;
}

Eigen::Vector2d LeaderTrack::predict(double t) const
{
  return (transition(std::max(0.0, t - t_)) * x_).head<2>();
}

}  // namespace convoy_planner
