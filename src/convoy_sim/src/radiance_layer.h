// A frame of scene radiance before the sensor (private to convoy_sim_render): planar float
// channels (sRGB grey levels 0..255, before gain and noise) and the depth along the optical axis,
// one plane each, pixel (u, v) at index v * width + u. Planar so that the per-pixel loops over a
// row (sensor output, copies) run over contiguous floats and vectorise.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace convoy_sim
{
namespace detail
{
constexpr float kInfDepth = std::numeric_limits<float>::infinity();

/// Inclusive pixel rectangle; empty when u1 < u0 or v1 < v0.
struct PixelRect
{
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;
  bool empty() const { return u1 < u0 || v1 < v0; }
  void unite(const PixelRect& o)
  {
    if (o.empty())
      return;
    if (empty())
    {
      *this = o;
      return;
    }
    u0 = std::min(u0, o.u0);
    v0 = std::min(v0, o.v0);
    u1 = std::max(u1, o.u1);
    v1 = std::max(v1, o.v1);
  }
  PixelRect intersect(const PixelRect& o) const
  {
    PixelRect r{ std::max(u0, o.u0), std::max(v0, o.v0), std::min(u1, o.u1), std::min(v1, o.v1) };
    return r;
  }
};

/// One row of radiance planes (indexed by column).
struct RowView
{
  float* r;
  float* g;
  float* b;
  float* z;
  void set(int u, float cr, float cg, float cb, float depth)
  {
    r[u] = cr;
    g[u] = cg;
    b[u] = cb;
    z[u] = depth;
  }
};

/// A row of radiance the width of the image (the static scene is produced a row at a time).
struct RadianceRow
{
  std::vector<float> r, g, b, z;
  void resize(int w)
  {
    r.assign(w, 0.f);
    g.assign(w, 0.f);
    b.assign(w, 0.f);
    z.assign(w, kInfDepth);
  }
  RowView view() { return { r.data(), g.data(), b.data(), z.data() }; }
};

struct RadianceLayer
{
  int width = 0;
  int height = 0;
  std::vector<float> r, g, b;  ///< colour planes, grey levels
  std::vector<float> z;        ///< depth along the optical axis, m (kInfDepth: nothing there)

  void resize(int w, int h)
  {
    width = w;
    height = h;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    r.assign(n, 0.f);
    g.assign(n, 0.f);
    b.assign(n, 0.f);
    z.assign(n, kInfDepth);
  }
  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width + u; }
  RowView row(int v)
  {
    const std::size_t i = index(0, v);
    return { r.data() + i, g.data() + i, b.data() + i, z.data() + i };
  }
  /// Copies columns [u0, u1] of `src` into row v.
  void copyRow(int v, const RowView& src, int u0, int u1)
  {
    if (u1 < u0)
      return;
    const std::size_t i = index(u0, v), n = static_cast<std::size_t>(u1 - u0 + 1);
    std::copy_n(src.r + u0, n, r.data() + i);
    std::copy_n(src.g + u0, n, g.data() + i);
    std::copy_n(src.b + u0, n, b.data() + i);
    std::copy_n(src.z + u0, n, z.data() + i);
  }
  void set(std::size_t i, float cr, float cg, float cb, float depth)
  {
    r[i] = cr;
    g[i] = cg;
    b[i] = cb;
    z[i] = depth;
  }
  /// Copies the pixels of `rect` from `src` (same size).
  void copyRect(const RadianceLayer& src, const PixelRect& rect)
  {
    if (rect.empty())
      return;
    const std::size_t n = static_cast<std::size_t>(rect.u1 - rect.u0 + 1);
    for (int v = rect.v0; v <= rect.v1; ++v)
    {
      const std::size_t a = index(rect.u0, v);
      std::copy_n(src.r.data() + a, n, r.data() + a);
      std::copy_n(src.g.data() + a, n, g.data() + a);
      std::copy_n(src.b.data() + a, n, b.data() + a);
      std::copy_n(src.z.data() + a, n, z.data() + a);
    }
  }
};

}  // namespace detail
}  // namespace convoy_sim
