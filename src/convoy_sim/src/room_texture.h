// The procedural surface colours of the lab room (private to convoy_sim_render): tiled floor,
// painted walls with skirting, seams, a rail, a door and the distractor patches, a ceiling grid.
// Inline: Renderer evaluates them per pixel. The formulas are those of the reference renderer
// (reference_renderer.cpp), arranged so that what does not change along a row or a column of a
// level camera is computed once (WallColumn), floor() of a coordinate and the hash of a floor cell
// are not recomputed while neighbouring pixels stay in the same cell (FloorMemo), and the footprint
// is computed only where it matters (Footprint); the values are the same to the bit.
#pragma once

#include <convoy_sim/render_scene.h>

#include "counter_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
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
inline Rgb scale(const Rgb& c, float k)
{
  return { c.r * k, c.g * k, c.b * k };
}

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

/// A pixel's texture footprint fp (m) with bounds lo <= fp <= hi known for a whole row or column;
/// the exact value is computed (once) only when a threshold lies between the bounds, so that the
/// decisions below are those of the exact footprint.
template <class Exact>
class Footprint
{
public:
  Footprint(double lo, double hi, Exact exact) : lo_(lo), hi_(hi), exact_(exact) {}
  double value() const
  {
    if (!known_)
    {
      value_ = exact_();
      known_ = true;
    }
    return value_;
  }
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  bool above(double x) const { return lo_ > x ? true : (hi_ <= x ? false : value() > x); }  ///< fp > x
  bool below(double x) const { return hi_ < x ? true : (lo_ >= x ? false : value() < x); }  ///< fp < x
  /// lineDarkness(m, p, w, fp)
  float lines(double m, double p, double w) const
  {
    if (hi_ < p)
    {
      if (m >= 0.5 * std::max(w, hi_))
        return 0.f;
      if (hi_ <= w)
        return m < 0.5 * w ? 1.f : 0.f;  // max(w, fp) = w: w / w
    }
    return lineDarkness(m, p, w, value());
  }

private:
  double lo_, hi_;
  Exact exact_;
  mutable double value_ = 0.0;
  mutable bool known_ = false;
};
/// A footprint known exactly.
inline auto exactFootprint(double fp)
{
  auto same = [fp] { return fp; };
  return Footprint<decltype(same)>(fp, fp, same);
}

/// floor(y) remembered with the interval [k, k + 1) it holds on: neighbouring pixels mostly fall in
/// the same interval, and two comparisons are cheaper than the conversions of ifloor().
struct FloorMemo
{
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  std::int64_t k = 0;
  /// floor(y); true when it differs from the previous call's
  bool update(double y)
  {
    if (y >= lo && y < hi)
      return false;
    k = ifloor(y);
    lo = static_cast<double>(k);
    hi = static_cast<double>(k + 1);
    return true;
  }
};

/// Periodic lines along one axis: the distance to the nearest line centre, lineDistance(x, p,
/// 1 / p), with the nearest centre remembered.
struct LineMemo
{
  FloorMemo centre;
  double pk = 0.0;  ///< p * k: the centre
  double distance(double x_over_p, double x, double p)
  {
    if (centre.update(x_over_p + 0.5))
      pk = p * static_cast<double>(centre.k);
    return std::fabs(x - pk);
  }
};

/// What the floor texture remembers along a row (its values do not depend on it).
struct FloorMemos
{
  FloorMemo tile_x, tile_y, speckle_x, speckle_y;
  LineMemo grout_x, grout_y;
  float tile_value = 0.f, speckle_value = 0.f;
};

/// What a texture decides at a pixel, for filling runs of pixels: every component is a monotone
/// function of the pixel's position along a row (floor) or a column (wall), so two pixels with
/// equal keys have every pixel between them equal to them, and the same colour. `constant` is
/// false where the colour depends on more than the key (the exact footprint, stripes).
struct RunKey
{
  std::int64_t k[6] = { 0, 0, 0, 0, 0, 0 };
  std::uint64_t bits = 0;
  bool constant = true;
  bool operator==(const RunKey& o) const
  {
    return constant == o.constant && bits == o.bits && k[0] == o.k[0] && k[1] == o.k[1] && k[2] == o.k[2] &&
           k[3] == o.k[3] && k[4] == o.k[4] && k[5] == o.k[5];
  }
  bool operator!=(const RunKey& o) const { return !(*this == o); }
};

/// The key bits (4) of Footprint::lines(m, p, w) at signed offset d = x - centre from the nearest
/// line centre (m = |d|): the side, surely out of the band, inside the band of width w, and
/// "varying" where m is in reach of the band and the value needs each pixel's exact footprint.
/// False when the bounds are too loose to say even that (fp_hi >= p > fp_lo).
constexpr std::uint64_t kLineVarying = 8;
inline bool lineKey(double d, double p, double w, double fp_lo, double fp_hi, std::uint64_t* bits4)
{
  *bits4 = 0;
  if (fp_lo >= p)
    return true;  // w / p everywhere
  if (!(fp_hi < p))
    return false;
  const double m = std::fabs(d);
  const bool out = m >= 0.5 * std::max(w, fp_hi);
  const bool varying = !out && !(fp_hi <= w);  // in the band, w / fp: depends on the exact footprint
  *bits4 = (d >= 0.0 ? 4u : 0u) | (out ? 2u : 0u) | (!varying && m < 0.5 * w ? 1u : 0u) | (varying ? kLineVarying : 0u);
  return true;
}

/// The first i in (u, b] with key_at(i) != key, or b + 1, for keys monotone in the sense of RunKey
/// (the pixels with key form an interval from u). guess: a predicted last pixel with key. If
/// `next` is given it receives key_at(result) when that was probed (and *next_known says so).
template <class Key, class KeyAt>
int nextChange(int u, int b, const Key& key, int guess, KeyAt&& key_at, Key* next = nullptr, bool* next_known = nullptr)
{
  int good = u, bad = b + 1;  // key_at(good) == key; key_at(bad) != key or bad == b + 1
  Key bad_key{};
  bool bad_known = false;
  auto probe = [&](int i) {
    const Key k = key_at(i);
    if (k == key)
      good = i;
    else
    {
      bad = i;
      bad_key = k;
      bad_known = true;
    }
  };
  const int g = std::min(b, std::max(u, guess));
  if (g > u)
    probe(g);
  if (bad == b + 1 && good < b)
    probe(good + 1);  // a good guess is the last pixel of the run: the next one differs
  for (int step = 2; bad == b + 1 && good < b; step *= 2)
    probe(std::min(b, good + step));
  while (bad - good > 1)
    probe(good + (bad - good) / 2);
  if (next)
  {
    *next = bad_key;
    *next_known = bad_known && bad <= b;
  }
  return bad;
}

/// Calls emit(first, last, key) for runs [first, last] covering [a, b] such that key(first) ==
/// key(last) (so every pixel of the run has that key) and key(first).constant, and single(u) for
/// the pixels left over. key(i) must be monotone in the sense of RunKey. guess(u) predicts the last
/// pixel of the run from u and its key (any value: a wrong guess costs probes, not correctness); the search
/// probes there and one past, then gallops and bisects: 2 keys per run when the guess is right.
template <class KeyAt, class Guess, class Emit, class Single>
void forEachRun(int a, int b, KeyAt&& key_at, Guess&& guess, Emit&& emit, Single&& single)
{
  int u = a;
  while (u <= b)
  {
    const RunKey key = key_at(u);
    if (!key.constant)
    {
      single(u);
      ++u;
      continue;
    }
    const int good = nextChange(u, b, key, guess(u, key), key_at) - 1;
    emit(u, good, key);
    u = good + 1;
  }
}

/// Pixels from position x, moving by `step` per pixel, until it first reaches one of the values
/// `at` (infinity when it reaches none).
inline double pixelsUntil(double x, double step, std::initializer_list<double> at)
{
  double best = std::numeric_limits<double>::infinity();
  const double inv = 1.0 / step;
  for (double b : at)
  {
    const double n = (b - x) * inv;
    if (n > 0.0 && n < best)
      best = n;
  }
  return best;
}

class RoomTexture
{
public:
  static constexpr double kSpeckleCellsPerM = 20.0;  ///< 5 cm speckle inside a tile
  static constexpr double kFloorShade = 0.92;        ///< applied by the caller (floor lighting)

  explicit RoomTexture(const Backdrop& room) : room_(room), inv_tile_(1.0 / room.tile_m) {}

  /// What the floor colour at a point is made of: the tile's shade and the grout of each axis.
  struct FloorParts
  {
    float var, grout_x, grout_y;
  };
  static Rgb floorColour(const FloorParts& f)
  {
    const Rgb base{ 163.f, 156.f, 142.f };
    return scale(base, f.var * (1.f - 0.5f * std::max(f.grout_x, f.grout_y)));
  }
  /// The grout of one axis at distance m from its nearest line, for the exact footprint fp.
  float grout(double m, double fp) const { return lineDarkness(m, room_.tile_m, 0.012, fp); }

  /// Floor colour at (x, y) for a pixel footprint fp (m).
  template <class Exact>
  Rgb floor(double x, double y, const Footprint<Exact>& fp, FloorMemos& m) const
  {
    return floorColour(floorParts(x, y, fp, m));
  }
  template <class Exact>
  FloorParts floorParts(double x, double y, const Footprint<Exact>& fp, FloorMemos& m) const
  {
    const double t = room_.tile_m;
    const double xt = x * inv_tile_, yt = y * inv_tile_;
    if (m.tile_x.update(xt) | m.tile_y.update(yt))
      m.tile_value = 0.9f + 0.18f * hash01(m.tile_x.k, m.tile_y.k, 17);
    float var = m.tile_value;
    if (fp.above(t))
      var = 0.99f;
    // speckle inside a tile at a 5 cm scale (only where it is resolved)
    if (fp.below(0.05))
    {
      if (m.speckle_x.update(x * kSpeckleCellsPerM) | m.speckle_y.update(y * kSpeckleCellsPerM))
        m.speckle_value = 0.96f + 0.08f * hash01(m.speckle_x.k, m.speckle_y.k, 99);
      var *= m.speckle_value;
    }
    return { var, fp.lines(m.grout_x.distance(xt, x, t), t, 0.012), fp.lines(m.grout_y.distance(yt, y, t), t, 0.012) };
  }

  /// Whether the footprint bounds of a floor row decide what floor() decides with the footprint
  /// (the far-tile shade, the speckle, how to compute the grout); if not, its pixels are drawn one
  /// by one.
  bool floorRowDecided(double fp_lo, double fp_hi) const
  {
    const double t = room_.tile_m;
    return (fp_lo > t || fp_hi <= t) && (fp_hi < 0.05 || fp_lo >= 0.05) && (fp_lo >= t || fp_hi < t);
  }

  /// The part of floor()'s decisions that depends on one coordinate p (x or y) of the point, on a
  /// row whose bounds decide the rest (floorRowDecided): tile, speckle cell, nearest grout line,
  /// and the grout's key bits (lineKey). Each is monotone in p, and p in the column along a row,
  /// so pixels between two with equal keys have that key.
  struct AxisKey
  {
    std::int64_t tile = 0, speckle = 0, line = 0;
    std::uint64_t bits = 0;
    bool operator==(const AxisKey& o) const
    {
      return tile == o.tile && speckle == o.speckle && line == o.line && bits == o.bits;
    }
    bool operator!=(const AxisKey& o) const { return !(*this == o); }
    /// the grout of this axis depends on each pixel's exact footprint
    bool varying() const { return (bits & kLineVarying) != 0; }
  };
  AxisKey floorAxisKey(double p, double fp_lo, double fp_hi) const
  {
    AxisKey key;
    const double t = room_.tile_m, pt = p * inv_tile_;
    key.tile = ifloor(pt);
    if (fp_hi < 0.05)
      key.speckle = ifloor(p * kSpeckleCellsPerM);
    key.line = ifloor(pt + 0.5);
    lineKey(p - t * static_cast<double>(key.line), t, 0.012, fp_lo, fp_hi, &key.bits);
    return key;
  }
  /// The hash shades of the last tile and speckle cell looked up (floorPartsOf).
  struct CellShades
  {
    std::int64_t tile_x = std::numeric_limits<std::int64_t>::min(), tile_y = 0, speckle_x = 0, speckle_y = 0;
    bool speckle_known = false;
    float tile = 0.f, speckle = 0.f;
  };
  /// floorParts() of any point of a run with keys kx, ky on a row that floorRowDecided(): the same
  /// values, taken from the keys (a varying axis's grout is left to the caller, per pixel).
  FloorParts floorPartsOf(const AxisKey& kx, const AxisKey& ky, double fp_lo, double fp_hi, CellShades& m) const
  {
    const double t = room_.tile_m;
    if (kx.tile != m.tile_x || ky.tile != m.tile_y)
    {
      m.tile_x = kx.tile;
      m.tile_y = ky.tile;
      m.tile = 0.9f + 0.18f * hash01(kx.tile, ky.tile, 17);
    }
    float var = m.tile;
    if (fp_lo > t)  // decided: fp_lo > t or fp_hi <= t
      var = 0.99f;
    if (fp_hi < 0.05)  // decided: fp_hi < 0.05 or fp_lo >= 0.05
    {
      if (!m.speckle_known || kx.speckle != m.speckle_x || ky.speckle != m.speckle_y)
      {
        m.speckle_x = kx.speckle;
        m.speckle_y = ky.speckle;
        m.speckle_known = true;
        m.speckle = 0.96f + 0.08f * hash01(kx.speckle, ky.speckle, 99);
      }
      var *= m.speckle;
    }
    // Footprint::lines decided by the bounds: w / p all along (fp_lo >= p), 0 out of the band,
    // else (fp_hi <= w) inside it, where max(w, fp) = w: w / w
    auto grout = [&](const AxisKey& k) {
      if (fp_lo >= t)
        return static_cast<float>(0.012 / t);
      return (k.bits & 2u) || k.varying() ? 0.f : 1.f;
    };
    return { var, grout(kx), grout(ky) };
  }

  /// The ceiling's version of floorAxisKey: its grid lines (1.2 m apart, 2 cm wide) along one axis.
  static AxisKey ceilingAxisKey(double p, double fp_lo, double fp_hi)
  {
    AxisKey key;
    key.line = ifloor(p * (1.0 / 1.2) + 0.5);
    lineKey(p - 1.2 * static_cast<double>(key.line), 1.2, 0.02, fp_lo, fp_hi, &key.bits);
    return key;
  }
  /// Whether the bounds of a ceiling row decide how to compute the grid (else: pixel by pixel).
  static bool ceilingRowDecided(double fp_lo, double fp_hi) { return fp_lo >= 1.2 || fp_hi < 1.2; }
  /// ceiling() of a run with keys kx, ky (a varying axis's grid darkness is the caller's, per pixel).
  static float ceilingGrid(const AxisKey& k, double fp_lo)
  {
    if (fp_lo >= 1.2)
      return static_cast<float>(0.02 / 1.2);
    return (k.bits & 2u) || k.varying() ? 0.f : 1.f;
  }
  static Rgb ceilingColour(float grid_x, float grid_y)
  {
    return scale(Rgb{ 228.f, 228.f, 224.f }, 1.f - 0.25f * std::max(grid_x, grid_y));
  }
  /// Pixels until ceilingAxisKey() may change (a prediction, for the search).
  static double ceilingAxisRunLength(const AxisKey& key, double p, double step, double fp_hi)
  {
    if (step == 0.0)
      return std::numeric_limits<double>::infinity();
    const double C = 1.2 * static_cast<double>(key.line), out = 0.5 * std::max(0.02, fp_hi), in = 0.01;
    return pixelsUntil(p, step, { C - out, C - in, C, C + in, C + out, C - 0.6, C + 0.6 });
  }

  /// Pixels until floorAxisKey() may change from `key` at p moving by `step` per pixel: the nearest
  /// cell edge, line centre or band edge ahead (a prediction, for the search).
  double floorAxisRunLength(const AxisKey& key, double p, double step, double fp_hi) const
  {
    if (step == 0.0)
      return std::numeric_limits<double>::infinity();
    const double t = room_.tile_m, out = 0.5 * std::max(0.012, fp_hi), in = 0.006;
    const double C = t * static_cast<double>(key.line);
    const double n = pixelsUntil(p, step, { C - out, C - in, C, C + in, C + out, C - 0.5 * t, C + 0.5 * t });
    const double cell = fp_hi < 0.05 ? 1.0 / kSpeckleCellsPerM : t;
    const double k = static_cast<double>(fp_hi < 0.05 ? key.speckle : key.tile);
    return std::min(n, pixelsUntil(p, step, { cell * k, cell * (k + 1.0) }));
  }

  /// Ceiling colour at (x, y).
  static Rgb ceiling(double x, double y, double fp)
  {
    constexpr double kInvGrid = 1.0 / 1.2;
    const float grid = std::max(lineDarkness(lineDistance(x, 1.2, kInvGrid), 1.2, 0.02, fp),
                                lineDarkness(lineDistance(y, 1.2, kInvGrid), 1.2, 0.02, fp));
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
  template <class Exact>
  Rgb wall(const WallColumn& col, const int* ids, double z, const Footprint<Exact>& fp, LineMemo& rail_memo) const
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
    const float seam = fp.lines(col.seam_dist, 1.2, 0.012);
    const double zr = z - 1.0;
    const float rail = fp.lines(rail_memo.distance(zr * (1.0 / 10.0), zr, 10.0), 10.0, 0.05);
    const Rgb paint{ 212.f, 210.f, 200.f };
    Rgb c = scale(paint, k_wall * (1.f - 0.3f * seam));
    if (rail > 0.f)
    {
      const Rgb wood{ 150.f, 120.f, 90.f };
      c = { c.r + rail * (wood.r - c.r), c.g + rail * (wood.g - c.g), c.b + rail * (wood.b - c.b) };
    }
    return c;
  }

  /// The key of wall() at height z on the line `col` (see RunKey), fp_lo..fp_hi the footprint
  /// bounds of the line: which patches contain z (both ends of each, so a patch inside a run
  /// cannot be missed), skirting, door and frame, the rail's side and band.
  RunKey wallKey(const WallColumn& col, const int* ids, double z, double fp_lo, double fp_hi) const
  {
    // bits: patch n at 2n, 2n + 1 (n < 28); skirting 56; door 57, frame 58; rail 59..62
    // k[0]: the patch that shows (-1: none), k[1]: the nearest rail centre
    RunKey key;
    key.k[0] = -1;
    if (col.n_patches > 28)
    {
      key.constant = false;
      return key;
    }
    for (int n = 0; n < col.n_patches; ++n)
    {
      const WallPatch& p = room_.patches[ids[col.first_patch + n]];
      const bool above_bottom = z >= p.z0, below_top = z <= p.z1;
      key.bits |= (above_bottom ? 2ull : 0ull) << (2 * n) | (below_top ? 1ull : 0ull) << (2 * n);
      if (key.k[0] < 0 && above_bottom && below_top)
        key.k[0] = n;
    }
    if (key.k[0] >= 0)
    {
      key.constant = !room_.patches[ids[col.first_patch + key.k[0]]].stripes;
      return key;
    }
    const bool skirting = z < 0.12;
    key.bits |= (skirting ? 1ull : 0ull) << 56;
    if (skirting)
      return key;
    if (col.door_dist < 0.45)
    {
      const bool door = z < 2.05;
      key.bits |= (door ? 1ull : 0ull) << 57 | (z > 2.0 ? 1ull : 0ull) << 58;
      if (door)
        return key;
    }
    std::uint64_t seam = 0, rail = 0;
    const double zr = z - 1.0;
    key.k[1] = ifloor(zr * (1.0 / 10.0) + 0.5);
    key.constant = lineKey(col.seam_dist, 1.2, 0.012, fp_lo, fp_hi, &seam) &&  // the same all down the line
                   lineKey(zr - 10.0 * static_cast<double>(key.k[1]), 10.0, 0.05, fp_lo, fp_hi, &rail) &&
                   !(seam & kLineVarying) && !(rail & kLineVarying);
    key.bits |= rail << 59;
    return key;
  }

  /// Rows until wallKey() may change from `key` at height z moving by `step` per row: the nearest
  /// patch edge, skirting, door or rail edge ahead (a prediction, for the search).
  double wallRunLength(const WallColumn& col, const int* ids, const RunKey& key, double z, double step,
                       double fp_hi) const
  {
    double n = pixelsUntil(z, step, { 0.12, 2.0, 2.05 });
    for (int k = 0; k < col.n_patches; ++k)
    {
      const WallPatch& p = room_.patches[ids[col.first_patch + k]];
      n = std::min(n, pixelsUntil(z, step, { p.z0, p.z1 }));
    }
    const double C = 1.0 + 10.0 * static_cast<double>(key.k[1]), out = 0.5 * std::max(0.05, fp_hi);
    return std::min(n, pixelsUntil(z, step, { C - out, C - 0.025, C, C + 0.025, C + out }));
  }

private:
  Backdrop room_;
  double inv_tile_;
};

}  // namespace detail
}  // namespace convoy_sim
