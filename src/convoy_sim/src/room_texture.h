// The procedural surface colours of the lab room (private to convoy_sim_render): tiled floor,
// painted walls with skirting, seams, a rail, a door and the distractor patches, a ceiling grid.
// Inline: Renderer evaluates them per pixel. The formulas are those of the reference renderer
// (reference_renderer.cpp), arranged so that what does not change along a row or a column of a
// level camera is computed once (WallColumn) and hashes are not recomputed for the pixels of one
// floor cell (CellMemo); the values are the same to the bit.
#pragma once

#include <convoy_sim/render_scene.h>

#include "counter_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace convoy_sim
{
namespace detail
{
/// floor() without a libm call (|x| < 2^62, which world coordinates in metres / tile sizes are).
inline std::int64_t ifloor(double x)
{
  const auto i = static_cast<std::int64_t>(x);
  return i - (x < static_cast<double>(i));
}
/// Uniform [0, 1) hash of an integer cell.
inline float hash01(std::int64_t i, std::int64_t j, std::uint64_t salt)
{
  const std::uint64_t h = mix64(static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^
                                (static_cast<std::uint64_t>(j) + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full ^ salt);
  return static_cast<float>((h >> 40) * (1.0 / 16777216.0));
}
inline Rgb scale(const Rgb& c, float k) { return { c.r * k, c.g * k, c.b * k }; }

/// Periodic lines of width w and period p: the distance of x to the nearest line centre.
inline double lineDistance(double x, double p, double inv_p)
{
  return std::fabs(x - p * static_cast<double>(ifloor(x * inv_p + 0.5)));
}
/// Darkness 0..1 of those lines at distance m from a centre, box-filtered over a footprint fp.
inline float lineDarkness(double m, double p, double w, double fp)
{
  if (fp >= p)
    return static_cast<float>(w / p);
  const double ww = std::max(w, fp);
  return m < 0.5 * ww ? static_cast<float>(w / ww) : 0.f;
}

/// The hash of the last integer cell looked up (neighbouring pixels mostly share their cell).
struct CellMemo
{
  std::int64_t i = std::numeric_limits<std::int64_t>::min();
  std::int64_t j = 0;
  float value = 0.f;
};

class RoomTexture
{
public:
  static constexpr double kSpeckleCellsPerM = 20.0;  ///< 5 cm speckle inside a tile
  static constexpr double kFloorShade = 0.92;        ///< applied by the caller (floor lighting)

  explicit RoomTexture(const Backdrop& room) : room_(room), inv_tile_(1.0 / room.tile_m) {}

  /// Floor colour at (x, y) for a pixel footprint fp (m).
  Rgb floor(double x, double y, double fp, CellMemo& tile, CellMemo& speckle) const
  {
    const double t = room_.tile_m;
    const std::int64_t ti = ifloor(x * inv_tile_);
    const std::int64_t tj = ifloor(y * inv_tile_);
    if (ti != tile.i || tj != tile.j)
      tile = { ti, tj, 0.9f + 0.18f * hash01(ti, tj, 17) };
    float var = tile.value;
    if (fp > t)
      var = 0.99f;
    // speckle inside a tile at a 5 cm scale (only where it is resolved)
    if (fp < 0.05)
    {
      const std::int64_t si = ifloor(x * kSpeckleCellsPerM), sj = ifloor(y * kSpeckleCellsPerM);
      if (si != speckle.i || sj != speckle.j)
        speckle = { si, sj, 0.96f + 0.08f * hash01(si, sj, 99) };
      var *= speckle.value;
    }
    const float grout = std::max(lineDarkness(lineDistance(x, t, inv_tile_), t, 0.012, fp),
                                 lineDarkness(lineDistance(y, t, inv_tile_), t, 0.012, fp));
    const Rgb base{ 163.f, 156.f, 142.f };
    return scale(base, var * (1.f - 0.5f * grout));
  }

  /// Ceiling colour at (x, y).
  static Rgb ceiling(double x, double y, double fp)
  {
    constexpr double kInvGrid = 1.0 / 1.2;
    const float grid =
        std::max(lineDarkness(lineDistance(x, 1.2, kInvGrid), 1.2, 0.02, fp), lineDarkness(lineDistance(y, 1.2, kInvGrid), 1.2, 0.02, fp));
    return scale(Rgb{ 228.f, 228.f, 224.f }, 1.f - 0.25f * grid);
  }

  /// What one vertical line on a wall has in common over its height.
  struct WallColumn
  {
    int wall = 0;            ///< 0: x = max_x, 1: y = max_y, 2: x = min_x, 3: y = min_y
    double s = 0.0;          ///< position along the wall, m
    double door_dist = 0.0;  ///< |s - door centre|, m
    double seam_dist = 0.0;  ///< distance to the nearest panel seam, m
    int first_patch = 0;     ///< patches containing s, topmost first: ids[first_patch .. first_patch + n_patches)
    int n_patches = 0;
  };
  /// Fills `col` for the line at `s` on `wall`; appends its patch ids to `ids`.
  void wallColumn(int wall, double s, std::vector<int>* ids, WallColumn* col) const
  {
    col->wall = wall;
    col->s = s;
    const double lo = (wall % 2 == 0) ? room_.min_y : room_.max_x;
    const double hi = (wall % 2 == 0) ? room_.max_y : room_.min_x;
    const double door = 0.5 * (lo + hi) + 2.0;  // one door per wall, 2 m right of the wall's middle
    col->door_dist = std::fabs(s - door);
    col->seam_dist = lineDistance(s, 1.2, 1.0 / 1.2);
    col->first_patch = static_cast<int>(ids->size());
    for (int k = static_cast<int>(room_.patches.size()) - 1; k >= 0; --k)  // later patches are painted on top
    {
      const WallPatch& p = room_.patches[k];
      if (p.wall == wall && s >= p.s0 && s <= p.s1)
        ids->push_back(k);
    }
    col->n_patches = static_cast<int>(ids->size()) - col->first_patch;
  }
  /// Wall colour at height z on the line `col` (ids: the vector given to wallColumn).
  Rgb wall(const WallColumn& col, const int* ids, double z, double fp) const
  {
    static const float shade[4] = { 0.97f, 0.9f, 0.82f, 0.88f };
    const float k_wall = shade[col.wall];
    for (int n = 0; n < col.n_patches; ++n)
    {
      const WallPatch& p = room_.patches[ids[col.first_patch + n]];
      if (z >= p.z0 && z <= p.z1)
      {
        float k = k_wall;
        if (p.stripes && std::fmod(z - p.z0, 0.1) < 0.05)
          k *= 0.7f;
        return scale(p.colour, k);
      }
    }
    if (z < 0.12)
      return scale(Rgb{ 72.f, 66.f, 60.f }, k_wall);
    if (col.door_dist < 0.45 && z < 2.05)
    {
      const float frame = (col.door_dist > 0.40 || z > 2.0) ? 0.6f : 1.f;
      return scale(Rgb{ 120.f, 86.f, 58.f }, k_wall * frame);
    }
    const float seam = lineDarkness(col.seam_dist, 1.2, 0.012, fp);
    const float rail = lineDarkness(lineDistance(z - 1.0, 10.0, 1.0 / 10.0), 10.0, 0.05, fp);
    const Rgb paint{ 212.f, 210.f, 200.f };
    Rgb c = scale(paint, k_wall * (1.f - 0.3f * seam));
    if (rail > 0.f)
    {
      const Rgb wood{ 150.f, 120.f, 90.f };
      c = { c.r + rail * (wood.r - c.r), c.g + rail * (wood.g - c.g), c.b + rail * (wood.b - c.b) };
    }
    return c;
  }

private:
  Backdrop room_;
  double inv_tile_;
};

}  // namespace detail
}  // namespace convoy_sim
