// Where the vehicle ahead can be (ROS-free): a constant-acceleration Kalman filter on the leader's
// measured positions in the odometry frame (the tracker's relative position of every frame, put
// into odom with the follower's odometry at the image stamp), with an innovation gate.
//
//   LeaderTrack track(params);
//   if (!track.update(t, p)) ...   // a measurement farther than the gate from where the leader can be: refused
//   track.speed(), track.accelAlong()   // the leader's speed and its acceleration along its heading
//
// A measurement is refused when its normalised innovation squared (NIS, 2 degrees of freedom)
// exceeds gate_nis: the predicted position's uncertainty (grown by the jerk noise since the last
// accepted measurement) plus the measurement noise decide how far the leader can have gone. So an
// identity swap (a plate 1 m further on, one frame later) is refused, while the same leader
// braking or turning is not. A refused measurement leaves the track as it was; after reinit_s
// without an accepted one the next measurement starts a new track.
//
// Measurements may arrive out of order (a breadcrumb waits for tf while later frames' leader
// positions are taken): one up to late_s older than the newest is gated against the track as it
// was at its time (the newest stored state before it, predicted to it) and decided without
// changing the track; the decision per stamp is remembered, so a frame offered twice gets one answer.
#pragma once

#include <convoy_common/validation.h>

#include <Eigen/Core>
#include <deque>
#include <string>
#include <utility>

namespace convoy_planner
{
struct LeaderTrackParams
{
  double sigma_m = 0.03;         ///< measurement noise of a leader position in odom, m, (0, 10]; never below the
                                 ///< true noise, or true measurements get refused
  double jerk_sigma_mps3 = 0.5;  ///< white jerk of the leader (the process noise), m/s^3, (0, 1000]
  double gate_nis =
      16.0;  ///< innovation gate, normalised squared (chi-square, 2 dof: 16 ~ 0.03 % false refusals), (0, 1e6]
  double reinit_s = 5.0;  ///< no accepted measurement for this long: the next one starts a new track, s, (0, 3600]
  double init_speed_sigma_mps = 1.0;   ///< prior std of the leader's velocity at a new track, m/s, (0, 100]
  double init_accel_sigma_mps2 = 1.0;  ///< prior std of its acceleration, m/s^2, (0, 100]
  double late_s = 1.0;  ///< how much older than the newest accepted one a measurement may be and still be
                        ///< gated (out of order), s, (0, 60]; older ones are refused

  /// Empty when valid, else every bad field as "name = value unit: allowed range unit" ('; '-separated).
  std::string validate() const;

  /// Every parameter once, f(name, field, unit, range), under the planner's ROS names (leader_*).
  template <typename F>
  void forEachParam(F&& f)
  {
    using convoy_common::Range;
    f("leader_sigma_m", sigma_m, "m", Range::leftOpen(0.0, 10.0));
    f("leader_jerk_sigma_mps3", jerk_sigma_mps3, "m/s^3", Range::leftOpen(0.0, 1000.0));
    f("leader_gate_nis", gate_nis, "", Range::leftOpen(0.0, 1e6));
    f("leader_reinit_s", reinit_s, "s", Range::leftOpen(0.0, 3600.0));
    f("leader_init_speed_sigma_mps", init_speed_sigma_mps, "m/s", Range::leftOpen(0.0, 100.0));
    f("leader_init_accel_sigma_mps2", init_accel_sigma_mps2, "m/s^2", Range::leftOpen(0.0, 100.0));
    f("leader_late_s", late_s, "s", Range::leftOpen(0.0, 60.0));
  }
};

class LeaderTrack
{
public:
  explicit LeaderTrack(const LeaderTrackParams& params = LeaderTrackParams());

  void setParams(const LeaderTrackParams& params);
  const LeaderTrackParams& params() const { return params_; }
  void reset();

  /// One measured position p (odom, m) at time t (s). Returns whether it was accepted (a new track
  /// accepts its first measurement). The same t twice returns the first decision without a second
  /// update (a breadcrumb and the leader position of one frame are one measurement). A time before
  /// the last accepted one is gated against the track as it was then (params().late_s) and does
  /// not change the track; a non-finite input is refused.
  bool update(double t, const Eigen::Vector2d& p);

  bool initialized() const { return initialized_; }
  double time() const { return t_; }                             ///< of the last accepted measurement, s
  Eigen::Vector2d position() const { return x_.head<2>(); }      ///< filtered, at time(), m
  Eigen::Vector2d velocity() const { return x_.segment<2>(2); }  ///< m/s
  Eigen::Vector2d acceleration() const { return x_.tail<2>(); }  ///< m/s^2
  double speed() const { return velocity().norm(); }             ///< m/s
  /// Acceleration along the velocity (negative: braking), m/s^2; 0 while the speed is below 1 cm/s.
  double accelAlong() const;
  /// Predicted position at time t (>= time()), m.
  Eigen::Vector2d predict(double t) const;
  /// NIS of the last measurement offered (accepted or not).
  double lastNis() const { return last_nis_; }
  std::size_t accepted() const { return accepted_; }
  std::size_t refused() const { return refused_; }

private:
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  void start(double t, const Eigen::Vector2d& p);
  static Mat6 transition(double dt);
  Mat6 processNoise(double dt) const;
  /// NIS of p at time t against the state (x, P) at time t0 <= t.
  double nis(double t0, const Vec6& x, const Mat6& P, double t, const Eigen::Vector2d& p) const;
  bool decideLate(double t, const Eigen::Vector2d& p);
  bool remember(double t, bool decision);

  struct Snapshot
  {
    double t;
    Vec6 x;
    Mat6 P;
  };

  LeaderTrackParams params_;
  bool initialized_ = false;
  double t_ = 0.0;
  Vec6 x_ = Vec6::Zero();  // [px, py, vx, vy, ax, ay]
  Mat6 P_ = Mat6::Identity();
  std::deque<Snapshot> history_;                   // the track after each accepted measurement, newest last
  std::deque<std::pair<double, bool>> decisions_;  // recent stamps offered and what was decided
  double last_nis_ = 0.0;
  std::size_t accepted_ = 0, refused_ = 0;
};

}  // namespace convoy_planner
