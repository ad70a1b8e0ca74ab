// Point-to-segment and point-to-polyline distances in the plane, ROS-free (Eigen only).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <limits>
#include <vector>

namespace convoy_common
{
/// Distance (m) from q to the segment [a, b]; a zero-length segment is the point a.
inline double pointSegmentDistance(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (q - (a + u * ab)).norm();
}

/// Distance (m) from q to the polyline through `points` (a single point: the distance to it);
/// +inf for no points.
inline double pointPolylineDistance(const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& points)
{
  if (points.size() == 1)
    return (q - points[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < points.size(); ++i)
    best = std::min(best, pointSegmentDistance(q, points[i - 1], points[i]));
  return best;
}

}  // namespace convoy_common
