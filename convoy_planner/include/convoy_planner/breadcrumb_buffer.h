// FIFO ring buffer of breadcrumbs with forgetting by moving the oldest index (thesis Sec 4.1.2, Fig 4.3).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace convoy_planner
{
/// One breadcrumb in the odometry frame.
struct Crumb
{
  double t = 0.0;                               ///< time, s (the image stamp)
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  ///< position in odom, m
  bool artificial = false;                      ///< laid by the initialization (Sec 4.1.5), not measured
};

/// Fixed-capacity FIFO. Nothing is erased or shifted: forgetting moves the oldest index forward and
/// new crumbs wrap around the storage (Fig 4.3). Index 0 of at() is the oldest crumb kept.
class BreadcrumbBuffer
{
public:
  explicit BreadcrumbBuffer(std::size_t capacity = 1000);

  /// Append a crumb; when full the oldest is dropped first and false is returned (overflow).
  bool push(const Crumb& c);

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::size_t capacity() const { return storage_.size(); }
  /// Storage slot of the oldest crumb (the "pointer" of Sec 4.1.2).
  std::size_t oldestSlot() const { return head_; }

  const Crumb& at(std::size_t i) const { return storage_[(head_ + i) % storage_.size()]; }
  const Crumb& oldest() const { return at(0); }
  const Crumb& newest() const { return at(size_ - 1); }

  /// Forget the k oldest crumbs by moving the oldest index (k clamped to size()).
  void dropOldest(std::size_t k);

  /// Sec 4.1.2: find the crumb closest to the follower, then walk back in time from it; the first
  /// crumb farther than `forget_distance` from that closest crumb stays, all older ones are
  /// forgotten. Never leaves fewer than `min_keep` crumbs. Forgotten crumbs are appended to
  /// `forgotten` if given. Returns how many were forgotten. `max_search_arc` (> 0) limits the search
  /// for the closest crumb to this much path (along the crumbs, back from the newest): when the
  /// leader's path crosses itself, an old crumb at the follower's place is not where it is now.
  std::size_t forget(const Eigen::Vector2d& follower, double forget_distance, std::size_t min_keep,
                     std::vector<Crumb>* forgotten = nullptr, double max_search_arc = 0.0);

  void clear();
  /// Change the capacity keeping the newest crumbs that fit.
  void setCapacity(std::size_t capacity);

private:
  std::vector<Crumb> storage_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace convoy_planner
