#include <convoy_sim/pixel_coverage.h>

#include "convex_polygon.h"

#include <cmath>
#include <stdexcept>

namespace convoy_sim
{
double pixelCoverage(const std::vector<Eigen::Vector2d>& poly, double u, double v)
{
  detail::Poly q;
  for (const auto& p : poly)
  {
    if (q.n >= 12)
      throw std::invalid_argument("pixelCoverage: at most 12 vertices");
    q.p[q.n++] = p;
  }
  return detail::coverage(q, u, v);
}

double polygonArea(const std::vector<Eigen::Vector2d>& poly, Eigen::Vector2d* centroid)
{
  double a2 = 0.0, cx = 0.0, cy = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d& p0 = poly[i];
    const Eigen::Vector2d& p1 = poly[(i + 1) % n];
    const double cr = p0.x() * p1.y() - p1.x() * p0.y();
    a2 += cr;
    cx += (p0.x() + p1.x()) * cr;
    cy += (p0.y() + p1.y()) * cr;
  }
  if (centroid)
    *centroid = std::fabs(a2) > 0.0 ? Eigen::Vector2d(cx / (3.0 * a2), cy / (3.0 * a2)) : Eigen::Vector2d(0, 0);
  return 0.5 * a2;
}

}  // namespace convoy_sim
