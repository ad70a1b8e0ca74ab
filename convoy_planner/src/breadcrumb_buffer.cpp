#include "convoy_planner/breadcrumb_buffer.h"

#include <algorithm>
#include <limits>

namespace convoy_planner
{
BreadcrumbBuffer::BreadcrumbBuffer(std::size_t capacity) : storage_(std::max<std::size_t>(capacity, 1)) {}

bool BreadcrumbBuffer::push(const Crumb& c)
{
  bool ok = true;
  if (size_ == storage_.size())
  {
    dropOldest(1);
    ok = false;
  }
  storage_[(head_ + size_) % storage_.size()] = c;
  ++size_;
  return ok;
}

void BreadcrumbBuffer::dropOldest(std::size_t k)
{
  k = std::min(k, size_);
  head_ = (head_ + k) % storage_.size();
  size_ -= k;
}

std::size_t BreadcrumbBuffer::forget(const Eigen::Vector2d& follower, double forget_distance, std::size_t min_keep,
                                     std::vector<Crumb>* forgotten, double max_search_arc)
{
  if (size_ <= min_keep)
  {
    return 0;
  }
  // closest crumb to the follower, searching from the newest (rho_i of Fig 4.3)
  std::size_t closest = size_ - 1;
  double best = std::numeric_limits<double>::infinity();
  double arc = 0.0;  // along the crumbs, back from the newest
  for (std::size_t i = size_; i-- > 0;)
  {
    if (i + 1 < size_)
    {
      arc += (at(i + 1).p - at(i).p).norm();
    }
    if (max_search_arc > 0.0 && arc > max_search_arc)
    {
      break;  // a path that crossed itself: older crumbs near the follower are not where it is now
    }
    const double d2 = (at(i).p - follower).squaredNorm();
    if (d2 < best)
    {
      best = d2;
      closest = i;
    }
  }
  // back in time from it (s_i of Fig 4.3): the first crumb beyond d stays, older ones go
  const double d2max = forget_distance * forget_distance;
  std::size_t first_kept = 0;
  for (std::size_t j = closest; j-- > 0;)
  {
    if ((at(j).p - at(closest).p).squaredNorm() > d2max)
    {
      first_kept = j;
      break;
    }
  }
  std::size_t k = std::min(first_kept, size_ - min_keep);
  if (forgotten)
  {
    for (std::size_t i = 0; i < k; ++i)
    {
      forgotten->push_back(at(i));
    }
  }
  dropOldest(k);
  return k;
}

void BreadcrumbBuffer::clear()
{
  head_ = 0;
  size_ = 0;
}

void BreadcrumbBuffer::setCapacity(std::size_t capacity)
{
  capacity = std::max<std::size_t>(capacity, 1);
  if (capacity == storage_.size())
  {
    return;
  }
  const std::size_t keep = std::min(size_, capacity);
  std::vector<Crumb> next(capacity);
  for (std::size_t i = 0; i < keep; ++i)
  {
    next[i] = at(size_ - keep + i);
  }
  storage_.swap(next);
  head_ = 0;
  size_ = keep;
}

}  // namespace convoy_planner
