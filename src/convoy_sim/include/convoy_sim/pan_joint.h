// The simulated camera pan joint (ROS-free: std only; docs/pan.md): a position-commanded joint that
// slews at a constant rate to its target and stays within +-limit, as the Canon VC-C4 does when p2os
// sends it an absolute pan. Keeps the angle as a function of time, so the renderer can take the pan
// at the exposure's instant and the tf at the image stamp.
//
//   convoy_sim::PanJoint pan(convoy_sim::PanJoint::Limits{ 98 * M_PI / 180, 90 * M_PI / 180 });
//   pan.command(t_apply_s, target_rad);   // commands in time order
//   double a = pan.angleAt(t_s);          // rad, CCW seen from above (REP-103: + turns the camera left)
#pragma once

#include <deque>

namespace convoy_sim
{
class PanJoint
{
public:
  struct Limits
  {
    double limit_rad = 0.0;     ///< the angle stays in [-limit_rad, limit_rad], rad (> 0)
    double max_rate_rps = 0.0;  ///< slew rate, rad/s (> 0)
  };

  /// Throws std::invalid_argument when a limit is not positive and finite. Starts at angle 0.
  explicit PanJoint(const Limits& limits);

  /// From t_s on, slew towards target_rad (clamped to the limits; a non-finite target is refused).
  /// Returns false (and changes nothing) for a command older than the newest one or non-finite.
  bool command(double t_s, double target_rad);
  /// The angle at t_s, rad. Before the first command: 0. Exact (piecewise linear in time).
  double angleAt(double t_s) const;
  /// The target in force at t_s, rad.
  double targetAt(double t_s) const;
  /// Forgets commands superseded before t_s (angleAt stays exact for times >= t_s).
  void forgetBefore(double t_s);
  const Limits& limits() const { return limits_; }

private:
  struct Segment
  {
    double t0;      ///< s: start of this command
    double a0;      ///< rad: the angle at t0
    double target;  ///< rad: clamped
  };
  const Segment* segmentAt(double t_s) const;

  Limits limits_;
  std::deque<Segment> segments_;  ///< in time order
};

}  // namespace convoy_sim
