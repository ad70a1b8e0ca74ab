// Convex polygons in pixel coordinates and their exact coverage of pixel squares (private to
// convoy_sim_render; the public entry points are pixelCoverage() and polygonArea() of
// pixel_coverage.h). Inline: the renderers call these per pixel.
#pragma once

#include <convoy_sim/render_camera.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace convoy_sim
{
namespace detail
{
constexpr double kNear = 1e-3;  ///< m, the near plane of every projected polygon

/// A small polygon of fixed capacity (no allocation).
struct Poly
{
  static constexpr int kMax = 24;
  Eigen::Vector2d p[kMax];
  int n = 0;
};

/// Keeps the part of `in` with sign * (coord(axis) - bound) >= 0 (one Sutherland-Hodgman step).
inline void clipAxis(const Poly& in, Poly& out, int axis, double bound, double sign)
{
  out.n = 0;
  if (in.n == 0)
    return;
  for (int i = 0; i < in.n; ++i)
  {
    const Eigen::Vector2d& a = in.p[i];
    const Eigen::Vector2d& b = in.p[(i + 1) % in.n];
    const double da = sign * (a[axis] - bound);
    const double db = sign * (b[axis] - bound);
    if (da >= 0.0)
      out.p[out.n++] = a;
    if ((da >= 0.0) != (db >= 0.0))
    {
      const double t = da / (da - db);
      out.p[out.n++] = a + t * (b - a);
    }
    if (out.n >= Poly::kMax - 1)
      break;
  }
}

/// Signed shoelace area.
inline double shoelace(const Poly& q)
{
  double a = 0.0;
  for (int i = 0; i < q.n; ++i)
  {
    const Eigen::Vector2d& p0 = q.p[i];
    const Eigen::Vector2d& p1 = q.p[(i + 1) % q.n];
    a += p0.x() * p1.y() - p1.x() * p0.y();
  }
  return 0.5 * a;
}

/// Exact area of the part of `poly` inside the pixel square centred on (u, v).
inline double coverage(const Poly& poly, double u, double v)
{
  Poly a, b;
  clipAxis(poly, a, 0, u - 0.5, +1.0);
  clipAxis(a, b, 0, u + 0.5, -1.0);
  clipAxis(b, a, 1, v - 0.5, +1.0);
  clipAxis(a, b, 1, v + 0.5, -1.0);
  return std::fabs(shoelace(b));
}

/// A convex polygon in px with its edges' inward unit normals, for the fast inside/outside test.
struct EdgePoly
{
  Poly poly;
  double a[Poly::kMax], b[Poly::kMax], c[Poly::kMax];  // a*u + b*v + c = signed distance (inside > 0)
  bool valid = false;

  void build(const Poly& q)
  {
    poly = q;
    valid = q.n >= 3 && std::fabs(shoelace(q)) > 1e-12;
    if (!valid)
      return;
    const double orient = shoelace(q) > 0.0 ? 1.0 : -1.0;
    for (int i = 0; i < q.n; ++i)
    {
      const Eigen::Vector2d& p0 = q.p[i];
      const Eigen::Vector2d& p1 = q.p[(i + 1) % q.n];
      Eigen::Vector2d e = p1 - p0;
      const double len = e.norm();
      if (len < 1e-12)
      {
        a[i] = 0.0;
        b[i] = 0.0;
        c[i] = 1.0;  // degenerate edge: never excludes
        continue;
      }
      // For orient > 0 (shoelace > 0) the interior is on the left of e in (u, v) maths orientation.
      a[i] = -orient * e.y() / len;
      b[i] = orient * e.x() / len;
      c[i] = -(a[i] * p0.x() + b[i] * p0.y());
    }
  }
  /// Exact area of the pixel (u, v) inside the polygon: 0 or 1 from the signed distances of the
  /// pixel centre when the pixel is clearly outside or inside, the clipped area otherwise.
  double cover(double u, double v) const
  {
    if (!valid)
      return 0.0;
    constexpr double kHalfDiag = 0.70710678118654757;
    bool all_in = true;
    for (int i = 0; i < poly.n; ++i)
    {
      const double d = a[i] * u + b[i] * v + c[i];
      if (d < -kHalfDiag)
        return 0.0;
      if (d < kHalfDiag)
        all_in = false;
    }
    return all_in ? 1.0 : std::min(1.0, coverage(poly, u, v));
  }
};

/// Clips a 3-D quadrilateral (camera frame) to z >= kNear and projects it.
inline Poly projectClipped(const PinholeCamera& cam, const std::array<Eigen::Vector3d, 4>& pts)
{
  Eigen::Vector3d buf[8];
  int n = 0;
  for (int i = 0; i < 4; ++i)
  {
    const Eigen::Vector3d& a = pts[i];
    const Eigen::Vector3d& b = pts[(i + 1) % 4];
    const double da = a.z() - kNear, db = b.z() - kNear;
    if (da >= 0.0)
      buf[n++] = a;
    if ((da >= 0.0) != (db >= 0.0))
      buf[n++] = a + (da / (da - db)) * (b - a);
  }
  Poly out;
  for (int i = 0; i < n; ++i)
    out.p[out.n++] = cam.project(buf[i]);
  return out;
}

/// PinholeCamera::distortPixel for a point anywhere: beyond 1.25 times the image corner's radius
/// (where a radial polynomial may turn over and fold the image) the radial factor of that radius is
/// kept, so a polygon reaching far outside the image stays a sensible polygon.
inline Eigen::Vector2d distortClamped(const PinholeCamera& cam, const Eigen::Vector2d& ideal)
{
  const double x = (ideal.x() - cam.cx) / cam.fx, y = (ideal.y() - cam.cy) / cam.fy;
  const double cu = std::max(cam.cx, cam.width - cam.cx) / cam.fx, cv = std::max(cam.cy, cam.height - cam.cy) / cam.fy;
  const double r_max = 1.25 * std::sqrt(cu * cu + cv * cv), r = std::sqrt(x * x + y * y);
  if (r <= r_max)
    return cam.distortPixel(ideal);
  const Eigen::Vector2d edge = cam.distortion.apply({ x * r_max / r, y * r_max / r });
  const double s = r / r_max;
  return { cam.fx * edge.x() * s + cam.cx, cam.fy * edge.y() * s + cam.cy };
}

/// Plate corners in the frame of T: top-left, top-right, bottom-right, bottom-left seen from the
/// front (see PlateGroundTruth).
inline std::array<Eigen::Vector3d, 4> plateCorners(const Eigen::Isometry3d& T, double half_w, double half_h)
{
  return { T * Eigen::Vector3d(0.0, half_w, half_h), T * Eigen::Vector3d(0.0, -half_w, half_h),
           T * Eigen::Vector3d(0.0, -half_w, -half_h), T * Eigen::Vector3d(0.0, half_w, -half_h) };
}

}  // namespace detail
}  // namespace convoy_sim
