#include "convoy_control/braking_governor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace convoy_control
{
double stoppingSpeed(double free_m, double decel_mps2, double latency_s)
{
  if (!(free_m > 0.0) || !(decel_mps2 > 0.0) || std::isnan(latency_s))
    return 0.0;
  const double a = decel_mps2, tau = std::max(0.0, latency_s);
  return a * (std::sqrt(tau * tau + 2.0 * free_m / a) - tau);
}

double governedSpeed(double range_m, double leader_speed_mps, const GovernorParams& p)
{
  if (!std::isfinite(range_m))
    return 0.0;
  const double v_l = std::isfinite(leader_speed_mps) ? std::max(0.0, leader_speed_mps) : 0.0;
  const double leader_stop = p.leader_decel_mps2 > 0.0 && std::isfinite(p.leader_decel_mps2)
                                 ? v_l * v_l / (2.0 * p.leader_decel_mps2)
                                 : 0.0;
  return stoppingSpeed(range_m - p.min_range_m + leader_stop, p.decel_mps2, p.latency_s);
}

double brakingLeaderSpeed(double range_m, double leader_speed_mps, double leader_accel_mps2, const GovernorParams& p)
{
  const double braking = -leader_accel_mps2;
  if (!std::isfinite(braking) || !(braking >= kMinLeaderBrakingMps2))
    return std::numeric_limits<double>::infinity();
  GovernorParams q = p;
  q.min_range_m = p.stop_range_m;
  q.leader_decel_mps2 = braking;
  return governedSpeed(range_m, leader_speed_mps, q);
}

}  // namespace convoy_control
