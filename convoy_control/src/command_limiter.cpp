#include "convoy_control/command_limiter.h"

#include <algorithm>
#include <cmath>

namespace convoy_control
{
bool CommandLimiter::apply(double* v, double* omega, double dt, double speed_cap)
{
  bool clipped = false;
  // 1. velocity limits (optionally keeping the commanded curvature omega / v: a governed follower
  // slows down on its path rather than cutting the curve)
  const double v_hi = std::isnan(speed_cap) ? 0.0 : std::clamp(speed_cap, 0.0, limits_.max_speed_mps);
  const double v_lo = -limits_.max_reverse_speed_mps;
  double scale = 1.0;
  if (*v > v_hi)
    scale = std::min(scale, v_hi / *v);
  if (*v < v_lo)
    scale = std::min(scale, v_lo / *v);
  if (std::abs(*omega) > limits_.max_turn_rate_radps)
    scale = std::min(scale, limits_.max_turn_rate_radps / std::abs(*omega));
  if (scale < 1.0)
  {
    clipped = true;
    if (limits_.preserve_curvature)
    {
      *v *= scale;
      *omega *= scale;
    }
    *v = std::clamp(*v, v_lo, v_hi);
    *omega = std::clamp(*omega, -limits_.max_turn_rate_radps, limits_.max_turn_rate_radps);
  }
  // 2. acceleration limits against the last command (no elapsed time: no change allowed)
  if (!(dt > 0.0) || !std::isfinite(dt))
    dt = 0.0;
  {
    const double dv = limits_.max_accel_mps2 * dt;
    const double dw = limits_.max_angular_accel_radps2 * dt;
    const double v_acc = std::clamp(*v, last_v_ - dv, last_v_ + dv);
    const double w_acc = std::clamp(*omega, last_omega_ - dw, last_omega_ + dw);
    clipped = clipped || v_acc != *v || w_acc != *omega;
    *v = v_acc;
    *omega = w_acc;
  }
  last_v_ = *v;
  last_omega_ = *omega;
  return clipped;
}

}  // namespace convoy_control
