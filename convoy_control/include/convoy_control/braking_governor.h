// Braking governor (issue 16): the fastest forward speed that still lets the follower stop short of
// the vehicle ahead, from the range measured in this camera frame.
//
// With range r to the vehicle ahead (its plate, from the follower's base_link), the follower's own
// deceleration a, the loop latency tau and a leader that may brake at b_L from its speed v_L (its
// stopping distance v_L^2 / (2 b_L)), the free distance is D = r - r_min + v_L^2 / (2 b_L); a follower
// at v covers v tau + v^2 / (2 a) before it stands, so the governor allows
//   v <= a (sqrt(tau^2 + 2 D / a) - tau)       (0 when D <= 0)
// The same rule whether the leader brakes gently or stops dead (b_L -> inf).
//
// brakingLeaderSpeed is the rule once the leader is seen braking (its deceleration estimated every
// frame, LeaderTrack): b_L is the estimate, and the follower stands at stop_range_m (the follow
// distance) behind where the leader will stand, not at the safety bound min_range_m.
// ROS-free.
#pragma once

namespace convoy_control
{
struct GovernorParams
{
  double min_range_m = 0.8;  ///< range to the plate ahead it must stand at, m (0.8: ~0.29 m between Pioneer bodies)
  double decel_mps2 = 0.3;   ///< the follower's own braking, m/s^2 (> 0: its max_accel_mps2)
  double leader_decel_mps2 = 1.0;  ///< the worst braking assumed of the vehicle ahead, m/s^2 (> 0; inf: it stops dead)
  double latency_s = 0.1;          ///< frame to command at the wheels, s (>= 0)
  double stop_range_m = 1.0;       ///< range to the plate to stand at behind a leader seen braking, m (the planner's
                                   ///< follow distance d0: follower.launch passes its follow_distance)
};

/// The fastest speed from which a follower at decel_mps2 after latency_s stands within free_m, m/s:
/// a (sqrt(tau^2 + 2 D / a) - tau), 0 when free_m <= 0, decel_mps2 <= 0 or an input is NaN.
double stoppingSpeed(double free_m, double decel_mps2, double latency_s);

/// The speed limit, m/s (>= 0). range_m: measured range (non-finite: 0, stop); leader_speed_mps:
/// the vehicle ahead's speed estimate (non-finite or < 0: 0, no credit).
double governedSpeed(double range_m, double leader_speed_mps, const GovernorParams& p);

/// The speed limit behind a leader seen braking, m/s: governedSpeed with min_range_m = stop_range_m and the
/// leader's braking = -leader_accel_mps2 (its estimate). +inf while that braking is below
/// kMinLeaderBrakingMps2 or not finite (not braking: governedSpeed's worst case alone holds).
double brakingLeaderSpeed(double range_m, double leader_speed_mps, double leader_accel_mps2, const GovernorParams& p);
/// A leader decelerating less than this is not braking (its estimate's noise at cruise), m/s^2.
constexpr double kMinLeaderBrakingMps2 = 0.05;

}  // namespace convoy_control
