#include <convoy_sim/pan_joint.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace convoy_sim
{
PanJoint::PanJoint(const Limits& limits) : limits_(limits)
{
  if (!(limits.limit_rad > 0.0 && std::isfinite(limits.limit_rad)))
    throw std::invalid_argument("pan joint: limit " + std::to_string(limits.limit_rad) + " rad must be > 0");
  if (!(limits.max_rate_rps > 0.0 && std::isfinite(limits.max_rate_rps)))
    throw std::invalid_argument("pan joint: max rate " + std::to_string(limits.max_rate_rps) + " rad/s must be > 0");
}

const PanJoint::Segment* PanJoint::segmentAt(double t) const
{
  const Segment* found = nullptr;
  for (auto it = segments_.rbegin(); it != segments_.rend(); ++it)
    if (it->t0 <= t)
    {
      found = &*it;
      break;
    }
  return found;
}

double PanJoint::angleAt(double t) const
{
  const Segment* s = segmentAt(t);
  if (!s)
    return segments_.empty() ? 0.0 : segments_.front().a0;
  const double gap = s->target - s->a0, reach = limits_.max_rate_rps * (t - s->t0);
  return std::abs(gap) <= reach ? s->target : s->a0 + std::copysign(reach, gap);
}

double PanJoint::targetAt(double t) const
{
  const Segment* s = segmentAt(t);
  return s ? s->target : angleAt(t);
}

bool PanJoint::command(double t, double target)
{
  if (!std::isfinite(t) || !std::isfinite(target) || (!segments_.empty() && t < segments_.back().t0))
    return false;
  const double a = angleAt(t);
  const double clamped = std::min(limits_.limit_rad, std::max(-limits_.limit_rad, target));
  if (!segments_.empty() && segments_.back().t0 == t)
    segments_.back() = Segment{ t, a, clamped };
  else
    segments_.push_back(Segment{ t, a, clamped });
  return true;
}

void PanJoint::forgetBefore(double t)
{
  while (segments_.size() > 1 && segments_[1].t0 <= t)
    segments_.pop_front();
}

}  // namespace convoy_sim
