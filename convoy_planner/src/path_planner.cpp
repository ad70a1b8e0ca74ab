#include "convoy_planner/path_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace convoy_planner
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Eq 4.6 over less time than this is no speed measurement (crumbs 1e-322 s apart gave an infinite
/// speed: found by fuzz_planner); ROS stamps resolve 1 ns. s.
constexpr double kMinSpeedDtS = 1e-6;

/// brake_for_leader: the leader track's estimate is used while its last measurement is this recent, s,
/// and the leader counts as braking above this deceleration, m/s^2 (below it the filter's noise).
constexpr double kLeaderFreshS = 0.5;
constexpr double kLeaderBrakingMps2 = 0.05;

/// Finite and within the range any real clock / odometry frame stays in (found by fuzz_planner).
bool usableTime(double t)
{
  return std::isfinite(t) && std::abs(t) <= PathPlanner::kMaxAbsTimeS;
}
bool usablePosition(const Eigen::Vector2d& p)
{
  return p.allFinite() && p.cwiseAbs().maxCoeff() <= PathPlanner::kMaxAbsPositionM;
}
}

PathPlanner::PathPlanner(const PlannerParams& params)
  : params_(params)
  , buffer_(static_cast<std::size_t>(params.capacity))
  , t_start_(kNaN)
  , last_cycle_t_(kNaN)
  , track_(params.leader)
{
  convoy_common::throwIfInvalid(params_.validate(), "PathPlanner");
}

void PathPlanner::setParams(const PlannerParams& params)
{
  convoy_common::throwIfInvalid(params.validate(), "PathPlanner");
  params_ = params;
  buffer_.setCapacity(static_cast<std::size_t>(params_.capacity));
  track_.setParams(params_.leader);
}

void PathPlanner::reset(double t_start)
{
  buffer_.clear();
  forgotten_.clear();
  path_ = CubicPath();
  status_ = Status::Idle;
  t_start_ = t_start;
  last_cycle_t_ = kNaN;
  last_rx_t_ = 0.0;
  last_accepted_ = Crumb();
  last_accepted_t_ = 0.0;
  time_offset_ = 0.0;
  accepted_ = 0;
  track_.setParams(params_.leader);
  track_.reset();
  crumbs_refused_ = positions_refused_ = 0;
  prev_closest_.setZero();
  prev_closest_t_ = 0.0;
  v_stat_ = v_stat_prev_ = v_f_ = 0.0;
  stopped_ = false;
  point_speed_ = 0.0;
  cap_speed_ = kInf;
  t_oldest_ = 0.0;
  t_span_ = 1.0;
  tau_closest_ = 1.0;
  tau_follow_ = tau_desired_ = tau_cap_ = tau_out_ = 0.0;
  cap_t_ = 0.0;
  path_angle_ = 0.0;
  lost_ = lost_limit_ = have_seen_ = false;
  lost_t0_ = lost_moved_ = tau_stop_ = last_seen_t_ = 0.0;
  last_seen_.setZero();
  follower_speed_ = headway_speed_ = 0.0;
  spacing_applied_m_ = params_.follow_distance_m;
  out_ = Output();
}

Eigen::Vector2d PathPlanner::bodyToOdom(const Eigen::Vector2d& follower, double yaw, const Eigen::Vector2d& body)
{
  const double c = std::cos(yaw), s = std::sin(yaw);
  return { follower.x() + body.x() * c - body.y() * s,    // Eq 4.1a
           follower.y() + body.x() * s + body.y() * c };  // Eq 4.1b
}

std::vector<Crumb> PathPlanner::initialFill(double t_first, const Eigen::Vector2d& first,
                                            const Eigen::Vector2d& follower, double follower_yaw,
                                            double forget_distance, double t1, int n)
{
  // Eq 4.9-4.12 in vector form: the line y = m x through the follower and the first crumb, the far
  // point (x*, y*) at the forget distance from the follower on the side away from the crumb. The
  // vector form needs no special case for x1 = 0 (infinite slope m).
  Eigen::Vector2d away = follower - first;
  if (away.norm() < 1e-9)
  {
    away = -Eigen::Vector2d(std::cos(follower_yaw), std::sin(follower_yaw));  // crumb on the follower: behind it
  }
  const Eigen::Vector2d far = follower + forget_distance * away.normalized();
  std::vector<Crumb> fill;
  fill.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int k = 0; k < n; ++k)
  {
    const double f = static_cast<double>(k) / n;
    Crumb c;
    c.p = far + f * (first - far);
    c.t = t_first - 2.0 * t1 + 2.0 * t1 * f;
    c.artificial = true;
    fill.push_back(c);
  }
  return fill;
}

void PathPlanner::refit()
{
  const std::size_t n = buffer_.size();
  Eigen::VectorXd tau(n);
  Eigen::MatrixX2d xy(n, 2);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Crumb& c = buffer_.at(i);
    xy.row(i) = c.p.transpose();
    // chord length: the distance along the crumbs so far; the thesis: the crumb's (fit) time
    tau(i) = params_.chord_parametrization ? (i == 0 ? 0.0 : tau(i - 1) + (c.p - buffer_.at(i - 1).p).norm()) : c.t;
  }
  double span = tau(n - 1) - tau(0);
  if (params_.chord_parametrization && !(span > 1e-9))
  {
    for (std::size_t i = 0; i < n; ++i)
      tau(i) = buffer_.at(i).t;  // all crumbs on one spot: fall back to time
    span = tau(n - 1) - tau(0);
  }
  t_oldest_ = tau(0);
  t_span_ = span > 0.0 ? span : 1.0;  // one time only: all tau 0, the fit degrades to a constant
  tau = (tau.array() - t_oldest_) / t_span_;
  path_.fit(tau, xy);
}

PathPlanner::CrumbReport PathPlanner::addCrumb(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower,
                                               double follower_yaw)
{
  // Sec 4.1 in named steps: admit it (usable, in order, the vehicle ahead), then the first crumb
  // (Sec 4.1.5), a crumb that is not unique (Eq 4.8) or a unique one (buffer, fit, desired point, speed)
  CrumbReport report;
  if (!admit(t, crumb, follower, follower_yaw, &report))
  {
    return report;
  }
  seen(t, crumb);
  if (status_ == Status::Idle)
  {
    initialize(t, crumb, follower, follower_yaw, &report);
  }
  else
  {
    applySpacing();
    const double prev_rx_t = last_rx_t_;
    last_rx_t_ = t;
    if ((crumb - last_accepted_.p).norm() <= params_.uniqueness_radius_m)
    {
      holdNotUnique(t, crumb, &report);
    }
    else
    {
      acceptUnique(t, crumb, follower, prev_rx_t, &report);
    }
  }
  fillOutput(std::isfinite(last_cycle_t_) ? last_cycle_t_ : t);
  return report;
}

bool PathPlanner::admit(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower, double follower_yaw,
                        CrumbReport* report)
{
  if (!usableTime(t) || !usablePosition(crumb) || !usablePosition(follower) || !std::isfinite(follower_yaw))
  {
    report->result = CrumbResult::NonFinite;
    return false;
  }
  if (status_ != Status::Idle && t <= last_rx_t_)
  {
    report->result = CrumbResult::OutOfOrder;
    return false;
  }
  if (!std::isfinite(t_start_))
  {
    t_start_ = t;
  }
  // identity: the crumb must lie where the vehicle ahead can be (the same frame's leader position
  // was offered already when that stream runs: one measurement, one decision)
  if (!reacquirable(t, crumb) || (params_.gate_leader && !track_.update(t, crumb)))
  {
    ++crumbs_refused_;
    out_.crumbs_refused = crumbs_refused_;
    report->result = CrumbResult::Refused;
    return false;
  }
  return true;
}

void PathPlanner::initialize(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower,
                             double follower_yaw, CrumbReport* report)
{
  // Sec 4.1.5: the first crumb and INITIAL_FILL artificial ones; speed 0 until a second real crumb
  const double t1 = std::clamp(t - t_start_, params_.initial_time_min_s, params_.initial_time_max_s);
  buffer_.clear();
  for (const Crumb& c :
       initialFill(t, crumb, follower, follower_yaw, params_.forget_distance_m, t1, params_.initial_fill))
  {
    report->overflow |= !buffer_.push(c);
  }
  Crumb first{ t, crumb, false };
  report->overflow |= !buffer_.push(first);
  refit();
  tau_closest_ = path_.closestTau(crumb, 0.0, params_.closest_tau_max, params_.closest_samples);
  spacing_applied_m_ = followDistance();
  tau_follow_ = path_.tauAtArcLength(tau_closest_, -spacing_applied_m_, 0.0, tau_closest_);
  tau_desired_ = tau_follow_;
  tau_out_ = tau_follow_;
  tau_cap_ = tau_follow_;
  cap_t_ = t;
  // (the fallback where the fill is one point: the follower's heading, wrapped like every published
  // angle; an odometry yaw of 7 rad came out as the path angle: found by fuzz_planner)
  path_angle_ = path_.pathAngle(tau_desired_, std::remainder(follower_yaw, 2.0 * M_PI));
  prev_closest_ = path_.position(tau_closest_);
  prev_closest_t_ = t;
  v_stat_ = v_stat_prev_ = v_f_ = 0.0;
  stopped_ = false;
  point_speed_ = 0.0;
  cap_speed_ = kInf;
  last_accepted_ = first;
  last_accepted_t_ = t;
  time_offset_ = 0.0;
  last_rx_t_ = t;
  accepted_ = 1;
  status_ = Status::Initializing;
  report->result = CrumbResult::Initialized;
}

void PathPlanner::holdNotUnique(double t, const Eigen::Vector2d& crumb, CrumbReport* report)
{
  // Eq 4.8: not unique -> dropped, the statistical speed becomes 0, as if no crumb had come.
  // Improvement over the thesis: a leader whose step per crumb is near the radius (5 cm/s at 1 Hz)
  // has every other crumb dropped, and zeroing at once halves its speed; the speed input is zeroed
  // only once no unique crumb came for speed_hold_s (a stationary leader still gives speed 0).
  if (t - last_accepted_t_ > params_.speed_hold_s)
  {
    v_stat_ = 0.0;
    stopped_ = true;
  }
  if (status_ == Status::Stale)
  {
    status_ = accepted_ >= 2 ? Status::Tracking : Status::Initializing;
  }
  if (params_.keep_follow_distance && path_.valid())
  {
    // the leader is still near the last accepted crumb: the desired point stays one follow
    // distance behind where this crumb puts it (the thesis coasts on at the decaying speed)
    const double tc = path_.closestTau(crumb, 0.0, params_.closest_tau_max, params_.closest_samples);
    tau_cap_ = path_.tauAtArcLength(tc, -spacing_applied_m_, 0.0, tc);
    cap_t_ = t;
    // the leader moved less than the radius since the last accepted crumb: it drives no faster than that
    cap_speed_ = (crumb - last_accepted_.p).norm() / std::max(t - last_accepted_t_, 1e-3);
    tau_desired_ = std::min(tau_desired_, std::max(tau_cap_, 0.0));
  }
  report->result = CrumbResult::NotUnique;
}

void PathPlanner::acceptUnique(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower,
                               double prev_rx_t, CrumbReport* report)
{
  // the previous desired and published points, on the cubic before this crumb (re-projection, smoothing)
  const Eigen::Vector2d prev_desired = path_.position(tau_desired_);
  const Eigen::Vector2d prev_out = path_.position(tau_out_);
  const Crumb c = bufferAndFit(t, crumb, follower, report);
  placeDesiredPoint(t, crumb, prev_desired, prev_out);
  measureSpeed(t, prev_rx_t);
  last_accepted_ = c;
  last_accepted_t_ = t;
  ++accepted_;
  status_ = Status::Tracking;
  report->result = CrumbResult::Accepted;
}

Crumb PathPlanner::bufferAndFit(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower,
                                CrumbReport* report)
{
  // A long wait since the last accepted crumb (a leader that stood still) would squeeze all older
  // crumbs to one end of tau and let the cubic overshoot across the empty interval: the gap is
  // cut to max_crumb_gap_s in the fit's time (tau is only a parameter; the speed uses real time).
  const double gap = t - last_accepted_t_;
  if (gap > params_.max_crumb_gap_s)
  {
    time_offset_ += gap - params_.max_crumb_gap_s;
  }
  const Crumb c{ t - time_offset_, crumb, false };
  report->overflow = !buffer_.push(c);
  std::vector<Crumb> gone;
  report->forgotten = buffer_.forget(follower, params_.forget_distance_m,
                                     static_cast<std::size_t>(params_.min_fit_crumbs), &gone,
                                     params_.forget_search_arc_m);
  for (const Crumb& g : gone)
  {
    forgotten_.push_back(g);
  }
  while (forgotten_.size() > kForgottenKept)
  {
    forgotten_.pop_front();
  }
  refit();
  return c;
}

void PathPlanner::placeDesiredPoint(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& prev_desired,
                                    const Eigen::Vector2d& prev_out)
{
  // Sec 4.1.3: closest point to the newest crumb over tau in [0, 1.1], then one follow distance back
  tau_closest_ = path_.closestTau(crumb, 0.0, params_.closest_tau_max, params_.closest_samples);
  tau_follow_ = path_.tauAtArcLength(tau_closest_, -spacing_applied_m_, 0.0, tau_closest_);
  if (params_.reproject_desired && status_ != Status::Initializing)
  {
    tau_desired_ = path_.closestTau(prev_desired, 0.0, tau_closest_, params_.closest_samples);
  }
  else
  {
    tau_desired_ = tau_follow_;
  }
  tau_cap_ = tau_follow_;
  cap_t_ = t;
  // the published point: projected onto the new cubic (no jump) when smoothing, else the thesis's
  tau_out_ = params_.smooth_desired ? path_.closestTau(prev_out, 0.0, tau_closest_, params_.closest_samples)
                                    : tau_desired_;
  path_angle_ = path_.pathAngle(tau_out_, path_angle_);
}

void PathPlanner::measureSpeed(double t, double prev_rx_t)
{
  // Eq 4.6 on the closest points (the "statistical filter")
  const Eigen::Vector2d closest = path_.position(tau_closest_);
  // after a stop the leader stood within the radius of the last accepted crumb until the previous
  // crumb: measured from there, not from the last accepted crumb (which may be long before)
  const double since = params_.restart_speed_after_stop && stopped_ ? std::max(prev_closest_t_, prev_rx_t)
                                                                    : prev_closest_t_;
  const double dt = t - since;
  v_stat_ = dt > kMinSpeedDtS ? (closest - prev_closest_).norm() / dt : 0.0;
  stopped_ = false;
  // a braking leader: the cap moves on at no more than the speed just measured (v_f lags it)
  cap_speed_ = v_stat_;
  prev_closest_ = closest;
  prev_closest_t_ = t;
}

bool PathPlanner::reacquirable(double t, const Eigen::Vector2d& p) const
{
  if (!lost_ || !have_seen_ || t < lost_t0_)
    return true;
  // where the leader can have driven since it was last seen, plus the gate's measurement noise
  const double reach = params_.lost_max_leader_speed_mps * std::max(0.0, t - last_seen_t_) +
                       4.0 * params_.leader.sigma_m;
  return (p - last_seen_).norm() <= reach;
}

void PathPlanner::seen(double t, const Eigen::Vector2d& p)
{
  if (!have_seen_ || t >= last_seen_t_)
  {
    have_seen_ = true;
    last_seen_ = p;
    last_seen_t_ = t;
  }
  if (!lost_ || t < lost_t0_)
    return;  // (a crumb of a frame before the loss, processed late, does not end it)
  lost_ = lost_limit_ = false;
  if (status_ == Status::LostFollowingPath || status_ == Status::LostStopped)
    status_ = accepted_ >= 2 ? Status::Tracking : Status::Initializing;
  // the leader's speed bound is unknown after the gap: the next crumb measures it (Eq 4.6)
}

double PathPlanner::brakingTau(double tau_max) const
{
  const double a = params_.max_point_accel_mps2;
  const double v = std::max(0.0, point_speed_);
  const double d = a > 0.0 ? v * v / (2.0 * a) : 0.0;
  return path_.tauAtArcLength(tau_out_, d, 0.0, std::max(tau_out_, tau_max));
}

void PathPlanner::markLost(double t)
{
  // lost_max_time_s 0: no path memory, the loss is not the planner's business (before issue 11: the
  // controller stops on the tracker's word, STOPPED_LOST)
  if (!usableTime(t) || lost_ || status_ == Status::Idle || !path_.valid() || params_.lost_max_time_s <= 0.0)
    return;
  lost_ = true;
  lost_limit_ = false;
  lost_t0_ = t;
  lost_moved_ = 0.0;
  // never beyond the newest crumb: the leader's point clamped to tau 1, and one follow distance behind it
  const double newest = std::min(tau_closest_, 1.0);
  if (status_ == Status::Initializing || accepted_ < 2)
  {
    // nothing remembered worth following: brake where the point is
    lost_limit_ = true;
    tau_stop_ = brakingTau(std::max(tau_out_, newest));
  }
  else
  {
    double stop = path_.tauAtArcLength(newest, -params_.follow_distance_m, 0.0, newest);
    if (params_.keep_follow_distance)
      stop = std::min(stop, std::max(tau_cap_, 0.0));  // the cap as last seen, without the reach since
    // a point already there or too fast to stop there brakes at its limit (never past the newest crumb)
    tau_stop_ = std::max(stop, std::min(brakingTau(newest), newest));
    tau_stop_ = std::max(tau_stop_, std::min(tau_out_, newest));
  }
  status_ = Status::LostFollowingPath;
  fillOutput(std::isfinite(last_cycle_t_) ? last_cycle_t_ : t);
}

double PathPlanner::lostRemainingM() const
{
  return lost_ && path_.valid() ? std::max(0.0, path_.arcLength(tau_out_, tau_stop_)) : 0.0;
}

bool PathPlanner::observeLeader(double t, const Eigen::Vector2d& position)
{
  if (usableTime(t) && usablePosition(position))
  {
    if (!reacquirable(t, position) || (params_.gate_leader && !track_.update(t, position)))
    {
      ++positions_refused_;
      out_.positions_refused = positions_refused_;
      return false;
    }
    seen(t, position);
  }
  if (!params_.keep_follow_distance || status_ != Status::Tracking || !path_.valid() || !usableTime(t) ||
      !usablePosition(position) || t < cap_t_)
    return false;
  applySpacing();  // tau_follow_ then lies followDistance() behind the newest crumb's point
  const Eigen::Vector2d d = path_.derivative(tau_closest_);
  if (!(d.norm() > 1e-9))
    return false;
  const double ahead = (position - path_.position(tau_closest_)).dot(d.normalized());  // + beyond the newest crumb
  tau_cap_ = path_.tauAtArcLength(tau_follow_, ahead, 0.0, params_.closest_tau_max);
  cap_t_ = t;
  tau_desired_ = std::min(tau_desired_, std::max(tau_cap_, 0.0));
  return true;
}

PathPlanner::Output PathPlanner::propagate(double t)
{
  bool time_reset = false;
  if (!usableTime(t))
  {
    out_.time_reset = false;
    return out_;  // nothing defined to do: the last output again
  }
  if (std::isfinite(last_cycle_t_) && t < last_cycle_t_)
  {
    reset(t);
    time_reset = true;
  }
  const double dt = std::isfinite(last_cycle_t_) ? t - last_cycle_t_ : 0.0;
  last_cycle_t_ = t;
  if (!std::isfinite(t_start_))
  {
    t_start_ = t;
  }

  if (status_ != Status::Idle)
  {
    const double tau_before_cycle = tau_out_;
    applySpacing();
    if (!lost_ && t - last_rx_t_ > params_.stale_timeout_s)
    {
      status_ = Status::Stale;
      v_stat_ = 0.0;
    }
    if (status_ == Status::Initializing)
    {
      v_stat_ = v_stat_prev_ = v_f_ = 0.0;
    }
    else if (dt > 0.0)
    {
      // Eq 4.7, the Tustin (bilinear) discretisation of wc / (s + wc), run every cycle
      const double a = dt * params_.cutoffRadPerSec();
      v_f_ = (v_f_ * (2.0 - a) + a * (v_stat_ + v_stat_prev_)) / (2.0 + a);
      v_f_ = std::max(0.0, v_f_);
      v_stat_prev_ = v_stat_;
      // Eq 4.13: advance by v_f dt of arc length from the previous desired point, never past the leader's point
      if (v_f_ > 0.0)
      {
        tau_desired_ = path_.tauAtArcLength(tau_desired_, v_f_ * dt, 0.0, advanceLimit(t, tau_desired_));
      }
    }
    if (!params_.smooth_desired)
    {
      tau_out_ = tau_desired_;
      point_speed_ = status_ == Status::Initializing ? 0.0 : v_f_;
      if (lost_)  // the thesis's point halts at the stop point at once: its own speed, not v_f
        point_speed_ = dt > 0.0 ? path_.arcLength(tau_before_cycle, tau_out_) / dt : 0.0;
    }
    else if (dt > 0.0)
    {
      // v_f plus a bounded catch-up towards the thesis's point, never past the leader's point: the
      // desired point stays continuous, and settles one follow distance behind the leader
      const double gap = path_.arcLength(tau_out_, tau_desired_);  // signed
      const double bound = std::max(params_.max_catchup_mps, params_.catchup_speed_fraction * v_f_);
      const double catchup = std::clamp(params_.catchup_gain_per_s * gap, -bound, bound);
      double v = status_ == Status::Initializing ? catchup : v_f_ + catchup;
      const double a = params_.max_point_accel_mps2;
      if (a > 0.0)
      {
        v = std::clamp(v, point_speed_ - a * dt, point_speed_ + a * dt);  // a speed profile the base can drive
      }
      // the same limit as the thesis's point going forward; backwards (v < 0) it backs off smoothly
      const double hi = v > 0.0 ? advanceLimit(t, tau_out_) : tau_out_;
      if (v > 0.0 && a > 0.0)
      {
        // brake so as to meet that limit at its own speed (the follow-distance cap moves on at the
        // leader's speed bound; a standing limit is met at rest)
        const double d = path_.arcLength(tau_out_, hi);
        if (lost_)
        {
          // path memory: the stop point stands; the discrete braking profile (speed held over each cycle)
          // keeps the deceleration within a to the last cycle, where sqrt(2 a d) overshoots it
          const double h = 0.5 * a * dt;
          v = std::min(v, -h + std::sqrt(h * h + 2.0 * a * d));
        }
        else
        {
          const double limit_speed = params_.keep_follow_distance ? std::min(v_f_, cap_speed_) : 0.0;
          v = std::min(v, limit_speed + std::sqrt(2.0 * a * d));
          if (params_.brake_for_leader && params_.keep_follow_distance)
            v = std::min(v, leaderStopSpeed(t, d, a));
        }
      }
      double step = v * dt;
      if (v_f_ == 0.0 && step * gap > 0.0 && std::abs(step) > std::abs(gap))
      {
        step = gap;  // a standing desired point is reached, not passed
      }
      const double before = tau_out_;
      tau_out_ = path_.tauAtArcLength(tau_out_, step, 0.0, hi);
      const double moved = path_.arcLength(before, tau_out_);  // signed
      point_speed_ = moved / dt;
    }
    if (lost_)
    {
      lost_moved_ += std::abs(path_.arcLength(tau_before_cycle, tau_out_));
      if (!lost_limit_ && (t - lost_t0_ > params_.lost_max_time_s || lost_moved_ > params_.lost_max_distance_m))
      {
        lost_limit_ = true;  // a memory limit: brake where the point is
        tau_stop_ = std::min(tau_stop_, std::max(tau_out_, brakingTau(tau_stop_)));
      }
      constexpr double kRestMps = 1e-3, kAtStopM = 1e-3;
      const bool at_rest = std::abs(point_speed_) < kRestMps;
      if (at_rest && (lostRemainingM() < kAtStopM || lost_limit_ || v_f_ < kRestMps))
      {
        lost_limit_ = true;  // stays put until the target is re-acquired
        tau_stop_ = tau_out_;
        point_speed_ = 0.0;
        status_ = Status::LostStopped;
      }
      else
        status_ = Status::LostFollowingPath;
    }
    path_angle_ = path_.pathAngle(tau_out_, path_angle_);
    if (dt > 0.0)
    {
      // the time headway's speed: first-order low-pass of the point's (or the odometry's) speed
      const double source = params_.headway_on_odometry ? follower_speed_ : point_speed_;
      headway_speed_ += (1.0 - std::exp(-dt * 2.0 * M_PI * params_.headway_speed_cutoff_hz)) *
                        (source - headway_speed_);
    }
  }
  fillOutput(t);
  out_.time_reset = time_reset;
  return out_;
}

double PathPlanner::leaderStopSpeed(double t, double room_m, double decel_mps2) const
{
  if (!track_.initialized() || !(t - track_.time() <= kLeaderFreshS))
    return kInf;  // no fresh estimate of the leader: the cap alone
  const double braking = -track_.accelAlong();
  if (!(braking > kLeaderBrakingMps2))
    return kInf;  // not braking: the cap's rule (it moves on at the leader's speed) holds
  // where the leader will stand: its predicted speed now, braking at the estimated rate
  const double v_leader = std::max(0.0, track_.speed() - braking * std::max(0.0, t - track_.time()));
  const double leader_stop_m = v_leader * v_leader / (2.0 * braking);
  return std::sqrt(2.0 * decel_mps2 * std::max(0.0, room_m + leader_stop_m));
}

void PathPlanner::observeFollowerSpeed(double speed_mps)
{
  if (std::isfinite(speed_mps))
    follower_speed_ = speed_mps;
}

double PathPlanner::followDistance() const
{
  return desiredGap(params_.spacing, params_.follow_distance_m, params_.time_headway_s, headway_speed_);
}

void PathPlanner::applySpacing()
{
  const double gap = followDistance();
  const double shift = spacing_applied_m_ - gap;  // > 0: the gap shrank, the points move towards the leader
  spacing_applied_m_ = gap;
  // constant distance: a new follow_distance_m (dynamic_reconfigure) applies from the next crumb, as in the thesis
  if (params_.spacing == SpacingPolicy::ConstantDistance || shift == 0.0 || status_ == Status::Idle || !path_.valid())
    return;
  const double top = params_.closest_tau_max;
  tau_follow_ = path_.tauAtArcLength(tau_follow_, shift, 0.0, tau_closest_);
  tau_cap_ = path_.tauAtArcLength(tau_cap_, shift, 0.0, top);
  tau_desired_ = std::min(path_.tauAtArcLength(tau_desired_, shift, 0.0, top), std::max(tau_cap_, 0.0));
}

double PathPlanner::advanceLimit(double t, double tau_from) const
{
  if (lost_)
    return std::max(tau_from, tau_stop_);  // path memory: up to the stop point (fixed at the loss), no extrapolation
  double hi = std::max(tau_from, tau_closest_);  // never past the leader's point
  if (params_.keep_follow_distance)
  {
    // no closer to the leader than the follow distance behind the latest crumb, plus what the
    // leader can have driven since at the filtered speed
    const double reach = std::min(v_f_, cap_speed_) * std::max(0.0, t - cap_t_);
    hi = std::max(tau_from, std::min(hi, path_.tauAtArcLength(tau_cap_, reach, 0.0, hi)));
  }
  return hi;
}

void PathPlanner::fillOutput(double t)
{
  out_.status = status_;
  out_.t = t;
  out_.crumbs_in_buffer = buffer_.size();
  out_.crumbs_accepted = accepted_;
  out_.crumbs_refused = crumbs_refused_;
  out_.positions_refused = positions_refused_;
  out_.leader_speed = track_.initialized() ? track_.speed() : 0.0;
  out_.leader_accel = track_.initialized() ? track_.accelAlong() : 0.0;
  out_.statistical_speed = v_stat_;
  out_.filtered_speed = status_ == Status::Initializing ? 0.0 : v_f_;
  out_.speed = status_ == Status::Idle ? 0.0 : point_speed_;
  out_.time_reset = false;
  if (status_ == Status::Idle || !path_.valid())
  {
    out_.position.setZero();
    out_.path_angle = 0.0;
    out_.path_angle_rate = 0.0;
    out_.tau = 0.0;
    return;
  }
  out_.position = path_.position(tau_out_);
  out_.path_angle = path_angle_;
  out_.path_angle_rate = path_.curvature(tau_out_) * out_.speed;
  out_.tau = tau_out_;
}

}  // namespace convoy_planner
