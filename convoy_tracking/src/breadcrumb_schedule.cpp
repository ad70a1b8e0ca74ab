#include "convoy_tracking/breadcrumb_schedule.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace convoy_tracking
{
BreadcrumbSchedule::BreadcrumbSchedule(double rate_hz)
{
  setRate(rate_hz);
  next_ns_ = period_ns_;  // k = 1: the first crumb one period after time zero, like a timer started then
}

void BreadcrumbSchedule::setRate(double rate_hz)
{
  if (!(std::isfinite(rate_hz) && rate_hz > 0.0 && rate_hz <= 1e6))
    throw std::invalid_argument("breadcrumb_rate_hz = " + std::to_string(rate_hz) + ": must be in (0, 1e6] Hz");
  period_ns_ = std::max<std::int64_t>(1, std::llround(1e9 / rate_hz));
  if (last_ns_ >= 0)
    next_ns_ = ceilToGrid(last_ns_ + 1);
}

std::int64_t BreadcrumbSchedule::ceilToGrid(std::int64_t t_ns) const
{
  const std::int64_t k = (t_ns + period_ns_ - 1) / period_ns_;
  return std::max<std::int64_t>(1, k) * period_ns_;
}

bool BreadcrumbSchedule::due(std::int64_t stamp_ns)
{
  if (stamp_ns < 0)
    return false;
  if (last_ns_ >= 0 && stamp_ns < last_ns_)
    next_ns_ = ceilToGrid(stamp_ns);  // time went backwards (a restarted clock or bag): a new grid from here
  last_ns_ = stamp_ns;
  if (stamp_ns < next_ns_)
    return false;
  next_ns_ = (stamp_ns / period_ns_ + 1) * period_ns_;
  return true;
}

}  // namespace convoy_tracking
