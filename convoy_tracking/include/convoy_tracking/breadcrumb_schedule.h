// Which snake states become breadcrumbs (ROS-free). A breadcrumb is the first snake state stamped
// at or after each point k / rate_hz (k >= 1) of the image-stamp grid: the crumbs come at the rate
// (Table 6.1: 1 Hz) and each is a camera frame's own measurement, however late the state arrives,
// so the same images always give the same crumbs.
//
//   BreadcrumbSchedule s(1.0);
//   if (s.due(state.header.stamp.toNSec())) publish(crumbFrom(state));
#pragma once

#include <cstdint>

namespace convoy_tracking
{
class BreadcrumbSchedule
{
public:
  /// rate_hz > 0 (throws std::invalid_argument otherwise).
  explicit BreadcrumbSchedule(double rate_hz);

  /// Changes the rate; the next crumb is the first state at or after the new grid's next point.
  void setRate(double rate_hz);

  /// True when a state stamped `stamp_ns` (ns, >= 0) is a breadcrumb; the schedule then moves to the
  /// next grid point after it. A stamp earlier than the previous one (time went backwards) restarts
  /// the grid at that stamp.
  bool due(std::int64_t stamp_ns);

  std::int64_t periodNs() const { return period_ns_; }
  /// The grid point the next breadcrumb waits for, ns.
  std::int64_t nextNs() const { return next_ns_; }

private:
  std::int64_t ceilToGrid(std::int64_t t_ns) const;

  std::int64_t period_ns_ = 1000000000;
  std::int64_t next_ns_ = 1000000000;
  std::int64_t last_ns_ = -1;
};

}  // namespace convoy_tracking
