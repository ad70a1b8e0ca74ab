#include "plate_rasterizer.h"

#include "convex_polygon.h"

#include <cmath>

namespace convoy_sim
{
namespace detail
{
PlateRasterizer::PlateRasterizer(const PinholeCamera& camera, const PlateSpec& plate) : camera_(camera), plate_(plate)
{
  xs_.resize(camera_.width);
  ys_.resize(camera_.height);
  for (int u = 0; u < camera_.width; ++u)
    xs_[u] = (u - camera_.cx) / camera_.fx;
  for (int v = 0; v < camera_.height; ++v)
    ys_[v] = (v - camera_.cy) / camera_.fy;
}

Poly PlateRasterizer::project(const std::array<Eigen::Vector3d, 4>& corners) const
{
  Poly q = projectClipped(camera_, corners);
  if (!camera_.distortion.none())
    for (int k = 0; k < q.n; ++k)
      q.p[k] = distortClamped(camera_, q.p[k]);
  return q;
}

PixelRect PlateRasterizer::bounds(const Eigen::Isometry3d& T_camera_plate) const
{
  const PlateSpec& ps = plate_;
  const Poly outer = project(
      plateCorners(T_camera_plate, 0.5 * ps.width_m + ps.border_m, 0.5 * ps.height_m + ps.border_m));
  PixelRect r;
  if (outer.n < 3)
    return r;
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (int k = 0; k < outer.n; ++k)
  {
    umin = std::min(umin, outer.p[k].x());
    umax = std::max(umax, outer.p[k].x());
    vmin = std::min(vmin, outer.p[k].y());
    vmax = std::max(vmax, outer.p[k].y());
  }
  if (!(umax >= -0.5 && vmax >= -0.5 && umin <= camera_.width - 0.5 && vmin <= camera_.height - 0.5))
    return r;  // outside the image (or not finite)
  r.u0 = std::max(0, static_cast<int>(std::floor(umin)));
  r.u1 = std::min(camera_.width - 1, static_cast<int>(std::ceil(umax)));
  r.v0 = std::max(0, static_cast<int>(std::floor(vmin)));
  r.v1 = std::min(camera_.height - 1, static_cast<int>(std::ceil(vmax)));
  return r;
}

void PlateRasterizer::draw(const Eigen::Isometry3d& Tcp, const PixelRect& rect, RadianceLayer* layer,
                           const Eigen::Vector3d& lamp) const
{
  const PlateSpec& ps = plate_;
  EdgePoly outer, inner;
  outer.build(project(plateCorners(Tcp, 0.5 * ps.width_m + ps.border_m, 0.5 * ps.height_m + ps.border_m)));
  inner.build(project(plateCorners(Tcp, 0.5 * ps.width_m, 0.5 * ps.height_m)));
  if (!outer.valid || rect.empty())
    return;
  const Eigen::Vector3d p0 = Tcp.translation();
  const Eigen::Vector3d n = Tcp.linear().col(0);
  const double np0 = n.dot(p0);
  const bool front_facing = np0 > 0.0;  // the camera is on the coloured side (see plateGroundTruth)
  const Rgb fill = front_facing ? ps.colour : ps.back_colour;
  const bool glossy = front_facing && ps.gloss_strength > 0.0;
  // a point lamp: the highlight's peak falls with the square of the lamp's distance (taken at the
  // plate's centre; the plate is small against it)
  const double lamp_r2 = std::max((lamp - p0).squaredNorm(), 1e-6);
  const double gloss_peak = ps.gloss_strength * ps.gloss_distance_m * ps.gloss_distance_m / lamp_r2;
  const Rgb edge = front_facing ? ps.border_colour : ps.back_colour;
  for (int v = rect.v0; v <= rect.v1; ++v)
  {
    for (int u = rect.u0; u <= rect.u1; ++u)
    {
      const double co = outer.cover(u, v);
      if (co <= 0.0)
        continue;
      const double ci = std::min(co, inner.cover(u, v));
      const std::size_t i = layer->index(u, v);
      // depth of the plate plane along this pixel's ray; nearer geometry hides the plate
      const double nr = n.dot(Eigen::Vector3d(xs_[u], ys_[v], 1.0));
      const double t = std::fabs(nr) > 1e-15 ? np0 / nr : static_cast<double>(kInfDepth);
      if (!(t > 0.0) || layer->z[i] < t)
        continue;
      const float a_bg = static_cast<float>(1.0 - co), a_edge = static_cast<float>(co - ci),
                  a_in = static_cast<float>(ci);
      layer->r[i] = a_bg * layer->r[i] + a_edge * edge.r + a_in * fill.r;
      layer->g[i] = a_bg * layer->g[i] + a_edge * edge.g + a_in * fill.g;
      layer->b[i] = a_bg * layer->b[i] + a_edge * edge.b + a_in * fill.b;
      if (glossy)
      {
        // Blinn-Phong highlight of the lamp at the plate's point under this pixel's centre
        const Eigen::Vector3d p = t * Eigen::Vector3d(xs_[u], ys_[v], 1.0);
        const Eigen::Vector3d h = (lamp - p).normalized() - p.normalized();
        const double c = std::max(0.0, -n.dot(h) / std::max(h.norm(), 1e-12));
        const float spec = static_cast<float>(co * gloss_peak * std::pow(c, ps.gloss_exponent));
        layer->r[i] += spec;
        layer->g[i] += spec;
        layer->b[i] += spec;
      }
      if (co >= 0.5)
        layer->z[i] = static_cast<float>(t);
    }
  }
}

}  // namespace detail
}  // namespace convoy_sim
