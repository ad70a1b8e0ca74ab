#include "convoy_control/braking_governor.h"

#include <algorithm>
#include <cmath>

namespace convoy_control
{
double governedSpeed(double range_m, double leader_speed_mps, const GovernorParams& p)
{
  if (!std::isfinite(range_m) || !(p.decel_mps2 > 0.0))
    return 0.0;
  const double v_l = std::isfinite(leader_speed_mps) ? std::max(0.0, leader_speed_mps) : 0.0;
  const double leader_stop = p.leader_decel_mps2 > 0.0 && std::isfinite(p.leader_decel_mps2)
                                 ? v_l * v_l / (2.0 * p.leader_decel_mps2)
                                 : 0.0;
  const double free = range_m - p.min_range_m + leader_stop;
  if (!(free > 0.0))
    return 0.0;
  const double a = p.decel_mps2, tau = std::max(0.0, p.latency_s);
  return a * (std::sqrt(tau * tau + 2.0 * free / a) - tau);
}

}  // namespace convoy_control
