#include "convoy_control/tustin_low_pass.h"

#include <cmath>

namespace convoy_control
{
TustinLowPass::TustinLowPass(double cutoff_hz) : cutoff_hz_(cutoff_hz) {}

double TustinLowPass::update(double u, double dt)
{
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(u))
    return y_;
  const double wc_dt = 2.0 * M_PI * cutoff_hz_ * dt;
  y_ = (y_ * (2.0 - wc_dt) + wc_dt * (u + u_prev_)) / (2.0 + wc_dt);
  u_prev_ = u;
  return y_;
}

}  // namespace convoy_control
