#include "convoy_tracking/pan_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <convoy_common/validation.h>

namespace convoy_tracking
{
std::string PanControllerParams::validate() const
{
  using convoy_common::Range;
  // open at 0: a rate or limit that is divided by or must move something
  convoy_common::ParamErrors e;
  e.check("deadband_rad", deadband_rad, Range::closed(0.0, 0.5), "rad");
  e.check("max_rate_rps", max_rate_rps, Range::leftOpen(0.0, 10.0), "rad/s");
  e.check("limit_rad", limit_rad, Range::leftOpen(0.0, M_PI), "rad");
  e.check("search_rate_rps", search_rate_rps, Range::leftOpen(0.0, 10.0), "rad/s");
  e.check("search_delay_s", search_delay_s, Range::closed(0.0, 60.0), "s");
  e.check("max_step_s", max_step_s, Range::leftOpen(0.0, 10.0), "s");
  return e.str();
}

PanController::PanController(const PanControllerParams& params) : params_(params)
{
  const std::string err = params_.validate();
  if (!err.empty())
    throw std::invalid_argument("pan controller: " + err);
}

void PanController::reset()
{
  *this = PanController(params_);
}

double PanController::clampToLimits(double a) const
{
  return std::min(params_.limit_rad, std::max(-params_.limit_rad, a));
}

double PanController::toward(double from, double to, double max_step) const
{
  const double d = to - from;
  return std::abs(d) <= max_step ? to : from + std::copysign(max_step, d);
}

PanController::Output PanController::update(const Input& in)
{
  double dt = have_t_ ? in.t_s - last_t_ : 0.0;
  if (!(dt > 0.0))  // also NaN
    dt = 0.0;
  dt = std::min(dt, params_.max_step_s);
  if (std::isfinite(in.t_s) && (!have_t_ || in.t_s > last_t_))
  {
    last_t_ = in.t_s;
    have_t_ = true;
  }
  Output out;
  const bool tracking = in.tracking && std::isfinite(in.bearing_rad) && std::isfinite(in.pan_rad);
  if (tracking)
  {
    const double direction = in.pan_rad + in.bearing_rad;  // where the target is, in the body
    if (seen_ && dt > 0.0)
    {
      // the direction's rate, low-passed over ~0.3 s: which way to sweep when it goes
      const double rate = (direction - last_direction_) / dt, alpha = std::min(1.0, dt / 0.3);
      direction_rate_ += alpha * (rate - direction_rate_);
    }
    seen_ = true;
    sweeping_ = false;
    last_direction_ = direction;
    last_seen_t_ = last_t_;
    if (std::abs(in.bearing_rad) <= params_.deadband_rad)
      out.mode = Mode::Holding;
    else
    {
      command_ = toward(command_, clampToLimits(direction), params_.max_rate_rps * dt);
      out.mode = Mode::Centring;
    }
  }
  else if (!seen_)
    out.mode = Mode::Idle;
  else if (last_t_ - last_seen_t_ < params_.search_delay_s)
    out.mode = Mode::Holding;
  else
  {
    if (!sweeping_)
    {
      // start where it was last seen, heading on the way it went (or to its side of the body)
      sweeping_ = true;
      const double lead = direction_rate_ != 0.0 ? direction_rate_ : last_direction_;
      sweep_sign_ = lead < 0.0 ? -1.0 : 1.0;
      command_ = toward(command_, clampToLimits(last_direction_), params_.max_rate_rps * dt);
    }
    else
    {
      const double end = sweep_sign_ * params_.limit_rad;
      command_ = toward(command_, end, params_.search_rate_rps * dt);
      if (command_ == end)
        sweep_sign_ = -sweep_sign_;  // back the other way from the limit
    }
    out.mode = Mode::Searching;
  }
  command_ = clampToLimits(command_);
  out.command_rad = command_;
  return out;
}

}  // namespace convoy_tracking
