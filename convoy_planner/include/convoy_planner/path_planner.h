// The breadcrumb path planner of thesis Ch. 4, ROS-free: crumbs in the odometry frame in, a desired
// point one follow distance behind the leader on a least-squares cubic, a path angle and a
// low-pass filtered desired speed out.
#pragma once

#include <convoy_common/planner_status.h>
#include <Eigen/Core>
#include <cstddef>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

#include "convoy_planner/breadcrumb_buffer.h"
#include "convoy_planner/cubic_path.h"
#include "convoy_planner/leader_track.h"
#include "convoy_planner/planner_params.h"

namespace convoy_planner
{
class PathPlanner
{
public:
  /// Same values as convoy_msgs/DesiredState's STATUS_* constants (one definition, convoy_common).
  using Status = convoy_common::PlannerStatus;

  enum class CrumbResult
  {
    Initialized,  ///< first crumb: artificial fill laid, cubic fitted
    Accepted,     ///< unique crumb: added, old ones forgotten, refitted, speed updated
    NotUnique,    ///< within uniqueness_radius_m of the last accepted crumb: dropped, speed input 0 (Eq 4.8)
    NonFinite,  ///< NaN / inf in time or position, or beyond kMaxAbsTimeS / kMaxAbsPositionM: rejected, state untouched
    OutOfOrder,  ///< not newer than the last crumb: rejected, state untouched
    Refused      ///< not where the vehicle ahead can be (gate_leader, LeaderTrack): rejected, state untouched
  };

  struct CrumbReport
  {
    CrumbResult result = CrumbResult::NonFinite;
    bool overflow = false;      ///< the buffer was full: the oldest crumb was dropped
    std::size_t forgotten = 0;  ///< crumbs forgotten by the forget distance this time
  };

  /// One cycle's desired state (what convoy_msgs/DesiredState carries).
  struct Output
  {
    Status status = Status::Idle;
    double t = 0.0;                                      ///< cycle time, s
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< desired point in odom, m
    double path_angle = 0.0;                             ///< atan2(dy/dtau, dx/dtau), rad
    double speed = 0.0;              ///< speed of the published point along the path (the controller's feed-forward),
                                     ///< m/s: v_f (Eq 4.7) without smooth_desired; with it v_f plus the catch-up,
                                     ///< acceleration-limited, negative while the point backs off
    double filtered_speed = 0.0;     ///< v_f of Eq 4.7, m/s, >= 0 (0 while initializing)
    double path_angle_rate = 0.0;    ///< curvature * speed, rad/s
    double tau = 0.0;                ///< normalised time of the desired point
    double statistical_speed = 0.0;  ///< v of Eq 4.6 (the filter input), m/s
    std::size_t crumbs_in_buffer = 0;
    std::size_t crumbs_accepted = 0;
    std::size_t crumbs_refused = 0;     ///< breadcrumbs refused by the gate since the reset
    std::size_t positions_refused = 0;  ///< leader positions refused by the gate since the reset
    double leader_speed = 0.0;          ///< the leader's speed (LeaderTrack), m/s
    double leader_accel = 0.0;          ///< its acceleration along its heading (negative: braking), m/s^2
    bool time_reset = false;            ///< this cycle's time was before the previous one: the planner was reset
  };

  /// Forgotten crumbs kept for display (the newest ones).
  static constexpr std::size_t kForgottenKept = 256;

  /// Inputs beyond these count as non-finite (no odometry frame or clock reaches them; beyond, squared
  /// distances and time steps overflow: a crumb 1e307 m away gave an infinite speed). s, m.
  static constexpr double kMaxAbsTimeS = 1e12;
  static constexpr double kMaxAbsPositionM = 1e6;

  explicit PathPlanner(const PlannerParams& params = PlannerParams());

  /// Validates (throws std::invalid_argument) and applies; the state is kept (a capacity change
  /// keeps the newest crumbs).
  void setParams(const PlannerParams& params);
  const PlannerParams& params() const { return params_; }

  /// Back to Idle; `t_start` is the module's start time, origin of t1 for the initial fill.
  void reset(double t_start);

  /// Process one breadcrumb (Sec 4.1): `crumb` in odom (see bodyToOdom), `follower` the follower's
  /// position in odom now (for forgetting and the initial line), `follower_yaw` its heading (used
  /// only when the first crumb lies on the follower).
  CrumbReport addCrumb(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower, double follower_yaw);

  /// Where the leader is at time t between breadcrumbs (the tracker's relative position every frame,
  /// in odom). With keep_follow_distance and a fit of real crumbs, the follow-distance cap is
  /// re-anchored one follow distance behind it, its progress since the newest crumb measured along
  /// the cubic's tangent there; the fit and the speed are untouched. A braking leader is then seen
  /// within a frame instead of a crumb interval. Returns whether the cap moved.
  /// With gate_leader the position first goes through the leader track's gate; a refused one is
  /// counted and changes nothing.
  bool observeLeader(double t, const Eigen::Vector2d& position);

  /// The tracker has no measurement of the leader at time t (target lost, a candidate not yet confirmed):
  /// path memory (docs/planner.md "Path memory on loss"). The first call of a loss fixes the stop point
  /// and the status becomes LostFollowingPath (LostStopped where nothing is remembered: before a second
  /// real crumb); later calls change nothing. lost_max_time_s = 0: ignored (no memory). The loss ends with the next crumb
  /// or leader position that passes the gates (LeaderTrack, and within lost_max_leader_speed_mps of the
  /// last seen position). Idle, non-finite t: nothing.
  void markLost(double t);
  bool lost() const { return lost_; }
  /// Arc length from the published point to the stop point while lost (0 otherwise), m.
  double lostRemainingM() const;
  /// Time since the loss began (0 when not lost), s, at the last cycle.
  double lostElapsedS() const
  {
    return lost_ && std::isfinite(last_cycle_t_) ? std::max(0.0, last_cycle_t_ - lost_t0_) : 0.0;
  }
  /// The follower's own speed now (its odometry), m/s: the time-headway spacing policy's v with
  /// headway_on_odometry (spacing_policy.h). Non-finite values are ignored; unused otherwise.
  void observeFollowerSpeed(double speed_mps);

  /// The desired gap along the leader's path, m: follow_distance_m with constant distance,
  /// follow_distance_m + time_headway_s * max(v, 0) with time headway, v the published point's speed
  /// (or the odometry speed with headway_on_odometry) low-passed at headway_speed_cutoff_hz.
  double followDistance() const;

  /// The filter of where the leader can be (gate_leader), fed by observeLeader and addCrumb.
  const LeaderTrack& leaderTrack() const { return track_; }

  /// One planner cycle at time t (Sec 4.2): staleness, the low-pass of Eq 4.7, propagation of the
  /// desired point by v_f dt of arc length (Eq 4.13). Time before the previous cycle resets; a
  /// non-finite t (or beyond kMaxAbsTimeS) returns the last output unchanged.
  Output propagate(double t);

  /// The state of the last cycle (or of the last crumb, if none since).
  const Output& output() const { return out_; }
  Status status() const { return status_; }

  const CubicPath& path() const { return path_; }
  const BreadcrumbBuffer& buffer() const { return buffer_; }
  const std::deque<Crumb>& forgotten() const { return forgotten_; }
  std::size_t crumbsAccepted() const { return accepted_; }

  double closestTau() const { return tau_closest_; }  ///< leader's point: closest to the newest crumb
  double followTau() const { return tau_follow_; }    ///< one follow distance behind it (last crumb)
  double desiredTau() const { return tau_desired_; }  ///< current desired point

  /// Eq 4.1: a body-frame (x forward, y left) crumb into odom given the follower pose.
  static Eigen::Vector2d bodyToOdom(const Eigen::Vector2d& follower, double yaw, const Eigen::Vector2d& body);

  /// Sec 4.1.5, Eq 4.9-4.12: n artificial crumbs evenly on the line from the first crumb through
  /// the follower out to `forget_distance` behind it, from that far point (k = 0) towards the first
  /// crumb (exclusive). Times: in the thesis's module time (first crumb at t1) they run evenly from
  /// -t1 at the far point towards t1; here absolute, i.e. t_first - 2 t1 + 2 t1 k / n.
  static std::vector<Crumb> initialFill(double t_first, const Eigen::Vector2d& first, const Eigen::Vector2d& follower,
                                        double follower_yaw, double forget_distance, double t1, int n);

private:
  // addCrumb's steps (Sec 4.1), in the order it runs them
  /// Usable (finite, in range), in order and where the vehicle ahead can be; false: report says why.
  bool admit(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower, double follower_yaw,
             CrumbReport* report);
  /// The first crumb: the artificial fill (Sec 4.1.5), the fit, the desired point one follow distance back.
  void initialize(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower, double follower_yaw,
                  CrumbReport* report);
  /// A crumb within the uniqueness radius of the last accepted one (Eq 4.8): dropped; the speed held
  /// for speed_hold_s, and with keep_follow_distance the cap re-anchored behind it.
  void holdNotUnique(double t, const Eigen::Vector2d& crumb, CrumbReport* report);
  /// A unique crumb: bufferAndFit, placeDesiredPoint, measureSpeed; it becomes the last accepted one.
  void acceptUnique(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower, double prev_rx_t,
                    CrumbReport* report);
  /// The crumb into the buffer (its long gap cut to max_crumb_gap_s), the forgotten ones out, the refit.
  Crumb bufferAndFit(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& follower, CrumbReport* report);
  /// Sec 4.1.3: the closest point to the newest crumb, the follow point, the desired and published points.
  void placeDesiredPoint(double t, const Eigen::Vector2d& crumb, const Eigen::Vector2d& prev_desired,
                         const Eigen::Vector2d& prev_out);
  /// Eq 4.6 on the closest points (after a stop measured from the last crumb received, if so set).
  void measureSpeed(double t, double prev_rx_t);
  void refit();
  /// Time headway: moves the follow point, the cap and the thesis's point by the change of the desired
  /// gap since they were placed (their leader anchors stay), so each lies followDistance() behind them.
  void applySpacing();
  /// brake_for_leader: the highest speed from which the published point, braking at decel_mps2, stops
  /// within room_m (to its limit) plus the braking leader's stopping distance; inf while the leader is
  /// not seen braking (LeaderTrack) or its estimate is stale.
  double leaderStopSpeed(double t, double room_m, double decel_mps2) const;
  void fillOutput(double t);
  /// A measurement at t of position p: false when the leader cannot be there after the loss (lost only).
  bool reacquirable(double t, const Eigen::Vector2d& p) const;
  /// An accepted measurement: ends a loss, remembers where the leader was seen.
  void seen(double t, const Eigen::Vector2d& p);
  /// Braking at max_point_accel_mps2 from the point's speed: where it comes to rest (tau), never past tau_max.
  double brakingTau(double tau_max) const;

  PlannerParams params_;
  BreadcrumbBuffer buffer_;
  CubicPath path_;
  std::deque<Crumb> forgotten_;
  Output out_;

  Status status_ = Status::Idle;
  double t_start_;                // NaN until known
  double last_cycle_t_;           // NaN before the first cycle
  double last_rx_t_ = 0.0;        // stamp of the last crumb received (unique or not)
  Crumb last_accepted_;           // last accepted real crumb (t: fit time, see time_offset_)
  double last_accepted_t_ = 0.0;  // its real stamp
  double time_offset_ = 0.0;      // real time minus fit time: the waits cut to max_crumb_gap_s
  std::size_t accepted_ = 0;      // real crumbs accepted since the reset
  LeaderTrack track_;             // where the leader can be (gate_leader)
  std::size_t crumbs_refused_ = 0, positions_refused_ = 0;

  Eigen::Vector2d prev_closest_ = Eigen::Vector2d::Zero();  // closest point at the last accepted crumb
  double prev_closest_t_ = 0.0;

  double v_stat_ = 0.0;       // v(i) of Eq 4.7 (held between crumbs)
  double v_stat_prev_ = 0.0;  // v(i-1)
  double v_f_ = 0.0;          // v_f(i-1)
  bool stopped_ = false;      // the speed input was zeroed by speed_hold_s: the leader stood (restart_speed_after_stop)
  double point_speed_ = 0.0;  // speed of the published point in the last cycle, m/s (signed)

  double t_oldest_ = 0.0;  // tau normalisation of the current cubic (time or chord length at tau 0)
  double t_span_ = 1.0;    // and its span (s or m)
  double tau_closest_ = 1.0;
  double tau_follow_ = 0.0;
  /// Highest tau a desired point at tau_from may advance to at time t (leader's point, follow-distance cap).
  double advanceLimit(double t, double tau_from) const;

  double tau_out_ = 0.0;    // the published (smoothed) desired point; tau_desired_ is the thesis's
  double tau_cap_ = 0.0;    // follow point of the latest crumb received (unique or not): keep_follow_distance
  double cap_t_ = 0.0;      // its stamp
  double cap_speed_ = 0.0;  // the leader's speed bound since then: after a unique crumb Eq 4.6's speed, after a
                            // non-unique one its mean speed since the last accepted crumb
  double tau_desired_ = 0.0;
  double path_angle_ = 0.0;  // last valid path angle (fallback where the derivative vanishes)

  // path memory on loss (markLost)
  bool lost_ = false;
  bool lost_limit_ = false;  // a memory limit was hit (or the point came to rest): it stays where it stops
  double lost_t0_ = 0.0;     // when the loss began, s
  double lost_moved_ = 0.0;  // arc the published point moved since, m
  double tau_stop_ = 0.0;    // where the point stops
  bool have_seen_ = false;
  Eigen::Vector2d last_seen_ = Eigen::Vector2d::Zero();  // last accepted leader measurement, odom, m
  double last_seen_t_ = 0.0;
  double follower_speed_ = 0.0;     // the follower's last observed speed, m/s (time headway)
  double headway_speed_ = 0.0;      // the low-passed speed the time headway uses, m/s
  double spacing_applied_m_ = 0.0;  // the gap tau_follow_, tau_cap_ and tau_desired_ were placed with, m
};

}  // namespace convoy_planner
