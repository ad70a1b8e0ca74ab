#include "convoy_tracking/moments.h"

#include <cmath>

namespace convoy_tracking
{
double signedArea(const std::vector<Eigen::Vector2d>& c)
{
  const size_t n = c.size();
  if (n < 3)
    return 0.0;
  double a = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d& p = c[i];
    const Eigen::Vector2d& q = c[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

ContourMoments computeMoments(const std::vector<Eigen::Vector2d>& c)
{
  ContourMoments m;
  const size_t n = c.size();
  if (n < 3)
    return m;
  for (const auto& p : c)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      return m;
  // Work about the first vertex (numerically better for large coordinates), shift back at the end.
  const Eigen::Vector2d o = c[0];
  double a = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (size_t i = 0; i < n; ++i)
  {
    const double x0 = c[i].x() - o.x(), y0 = c[i].y() - o.y();
    const double x1 = c[(i + 1) % n].x() - o.x(), y1 = c[(i + 1) % n].y() - o.y();
    const double cr = x0 * y1 - x1 * y0;
    a += cr;
    sx += (x0 + x1) * cr;
    sy += (y0 + y1) * cr;
    sxx += (x0 * x0 + x0 * x1 + x1 * x1) * cr;
    syy += (y0 * y0 + y0 * y1 + y1 * y1) * cr;
    sxy += (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0) * cr;
  }
  a *= 0.5;
  sx /= 6.0;
  sy /= 6.0;
  sxx /= 12.0;
  syy /= 12.0;
  sxy /= 24.0;
  m.signed_area = a;
  if (!(std::fabs(a) > 1e-12))
    return m;
  const double s = a < 0 ? -1.0 : 1.0;  // a reversed contour negates every moment
  a *= s;
  sx *= s;
  sy *= s;
  sxx *= s;
  syy *= s;
  sxy *= s;
  const double xc = sx / a, yc = sy / a;  // about o
  m.mu20 = sxx - xc * sx;
  m.mu02 = syy - yc * sy;
  m.mu11 = sxy - xc * sy;
  m.m00 = a;
  m.xc = xc + o.x();
  m.yc = yc + o.y();
  m.m10 = m.xc * a;
  m.m01 = m.yc * a;
  m.m20 = m.mu20 + a * m.xc * m.xc;
  m.m02 = m.mu02 + a * m.yc * m.yc;
  m.m11 = m.mu11 + a * m.xc * m.yc;
  // Eigen decomposition of the symmetric 2x2 inertia matrix (Eq 3.8), closed form.
  const double mean = 0.5 * (m.mu20 + m.mu02);
  const double d = std::hypot(0.5 * (m.mu20 - m.mu02), m.mu11);
  m.i1 = mean + d;
  m.i2 = std::max(0.0, mean - d);
  m.l = std::sqrt(3.0 * m.i1 / a);
  m.h = std::sqrt(3.0 * m.i2 / a);
  double phi = 0.5 * std::atan2(2.0 * m.mu11, m.mu20 - m.mu02);  // (-pi/2, pi/2]
  if (phi <= -M_PI / 2)
    phi += M_PI;
  m.phi = phi;
  m.valid = std::isfinite(m.xc) && std::isfinite(m.yc) && std::isfinite(m.l) && std::isfinite(m.h);
  return m;
}

}  // namespace convoy_tracking
