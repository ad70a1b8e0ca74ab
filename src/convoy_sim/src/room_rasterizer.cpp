#include "room_rasterizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace convoy_sim
{
namespace detail
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinSlope = 0.03;  // footprint: |d.n| is floored at this (grazing rays)

struct Store
{
  RowView& out;
  void operator()(int u, const Rgb& c, double t) const { out.set(u, c.r, c.g, c.b, static_cast<float>(t)); }
};

/// The nearest wall along a horizontal direction (dx, dy) from c: distance and wall id (-1: none).
inline void nearestWall(const Backdrop& b, const Eigen::Vector3d& c, double dx, double dy, double* tw, int* wall)
{
  *tw = kInf;
  *wall = -1;
  if (dx > 1e-12)
  {
    *tw = (b.max_x - c.x()) / dx;
    *wall = 0;
  }
  else if (dx < -1e-12)
  {
    *tw = (b.min_x - c.x()) / dx;
    *wall = 2;
  }
  double ty = kInf;
  int wy = -1;
  if (dy > 1e-12)
  {
    ty = (b.max_y - c.y()) / dy;
    wy = 1;
  }
  else if (dy < -1e-12)
  {
    ty = (b.min_y - c.y()) / dy;
    wy = 3;
  }
  if (ty < *tw)
  {
    *tw = ty;
    *wall = wy;
  }
}
/// Runs of columns [u, e] of one row along which the x key and the y key (each monotone along the
/// row, see RunKey) stay the same: emit(first, end, kx, ky) for [first, end). A run ends where
/// either key changes, found exactly (nextChange) from a guess of each axis's run length.
template <class KeyX, class KeyY, class GuessX, class GuessY, class Emit>
void runsAlongRow(int u, int e, KeyX&& key_x, KeyY&& key_y, GuessX&& guess_x, GuessY&& guess_y, Emit&& emit)
{
  using Key = decltype(key_x(u));
  auto change = [e](int k, const Key& key, double n, auto&& key_at, Key* next, bool* known) {
    return nextChange(k, e, key, n < e - k ? k + static_cast<int>(n) : e, key_at, next, known);
  };
  Key kx = key_x(u), ky = key_y(u), nx{}, ny{};
  bool nx_known = false, ny_known = false;
  int ex = change(u, kx, guess_x(u, kx), key_x, &nx, &nx_known);
  int ey = change(u, ky, guess_y(u, ky), key_y, &ny, &ny_known);
  while (true)
  {
    const int end = std::min(ex, ey);
    emit(u, end, kx, ky);
    if (end > e)
      return;
    u = end;
    if (ex == end)
    {
      kx = nx_known ? nx : key_x(u);
      ex = change(u, kx, guess_x(u, kx), key_x, &nx, &nx_known);
    }
    if (ey == end)
    {
      ky = ny_known ? ny : key_y(u);
      ey = change(u, ky, guess_y(u, ky), key_y, &ny, &ny_known);
    }
  }
}
}  // namespace

RoomRasterizer::RoomRasterizer(const PinholeCamera& camera, const Backdrop& room)
  : camera_(camera), room_(room), texture_(room)
{
  xs_.resize(camera_.width);
  ys_.resize(camera_.height);
  for (int u = 0; u < camera_.width; ++u)
    xs_[u] = (u - camera_.cx) / camera_.fx;
  for (int v = 0; v < camera_.height; ++v)
    ys_[v] = (v - camera_.cy) / camera_.fy;
  const std::size_t w = static_cast<std::size_t>(camera_.width);
  col_dx_.resize(w);
  col_dy_.resize(w);
  col_dxy2_.resize(w);
  col_tw_.resize(w);
  col_wall_den_.resize(w);
  col_fp_lo_.resize(w);
  col_fp_hi_.resize(w);
  col_floor_row_.resize(w);
  col_wall_row_.resize(w);
  col_top_.resize(w);
  wall_r_.resize(w);
  wall_g_.resize(w);
  wall_b_.resize(w);
  wall_depth_.resize(w);
  const std::size_t h = static_cast<std::size_t>(camera_.height);
  segments_.reserve(w * h / 8);  // a wall segment per 8 pixels: more than the rooms need
  row_first_segment_.resize(h);
  row_.resize(camera_.width);
  row_floor_count_.resize(h);
  row_floor_first_.resize(h);
  row_floor_last_.resize(h);
  row_dz_.resize(h);
  row_tg_.resize(h);
  row_tc_.resize(h);
  col_wall_.resize(w);
  col_line_.resize(w);
  patch_ids_.reserve(w * 4);
}

void RoomRasterizer::setPrincipalRow(double cy)
{
  if (cy == camera_.cy)
    return;
  camera_.cy = cy;
  for (int v = 0; v < camera_.height; ++v)
    ys_[v] = (v - camera_.cy) / camera_.fy;
}

bool RoomRasterizer::isLevel(const Eigen::Matrix3d& R)
{
  // optical x has no vertical component, optical y no horizontal one
  return R(2, 0) == 0.0 && R(0, 1) == 0.0 && R(1, 1) == 0.0;
}

void RoomRasterizer::render(const Eigen::Isometry3d& T, RowSink& sink)
{
  RowView rv = row_.view();
  if (!room_.textured)
  {
    const Rgb& c = room_.plain_colour;
    for (int v = 0; v < camera_.height; ++v)
    {
      std::fill_n(rv.r, camera_.width, c.r);
      std::fill_n(rv.g, camera_.width, c.g);
      std::fill_n(rv.b, camera_.width, c.b);
      std::fill_n(rv.z, camera_.width, kInfDepth);
      sink.row(v, rv);
    }
    return;
  }
  if (isLevel(T.linear()) && T.linear()(2, 1) < 0.0)  // level and upright
    renderLevel(T, rv, sink);
  else
    renderGeneral(T, rv, sink);
}

void RoomRasterizer::renderLevel(const Eigen::Isometry3d& T, RowView& rv, RowSink& sink)
{
  const Backdrop& b = room_;
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d c = T.translation();
  const int W = camera_.width, H = camera_.height;
  const double fpx = 1.0 / std::min(camera_.fx, camera_.fy);
  const bool inside_room = c.x() > b.min_x && c.x() < b.max_x && c.y() > b.min_y && c.y() < b.max_y && c.z() > 0.0 &&
                           c.z() < b.wall_height;
  const Store store{ rv };

  // Per row: the ray's vertical component (R(2,0) = 0), so the floor and ceiling distances. With
  // R(2,1) < 0 it decreases down the image: everything below that depends on it is monotone in v.
  double dz2_lo = kInf, dz2_hi = 0.0;
  for (int v = 0; v < H; ++v)
  {
    const double dz = R(2, 2) + R(2, 1) * ys_[v];
    row_dz_[v] = dz;
    row_tg_[v] = dz < -1e-12 ? -c.z() / dz : kInf;
    row_tc_[v] = dz > 1e-12 ? (b.wall_height - c.z()) / dz : kInf;
    dz2_lo = std::min(dz2_lo, dz * dz);
    dz2_hi = std::max(dz2_hi, dz * dz);
  }
  // Footprint bounds: fp = t * dn2 * fpx / den grows with dn2 = dxy2 + dz2 (each rounded operation is
  // monotone), so the extremes of dxy2 over the columns and of dz2 over the rows bound every pixel's fp.
  // Per column: the ray's horizontal direction is that of every row (R(0,1) = R(1,1) = 0).
  const Eigen::Vector3d row0 = R.col(2) + R.col(1) * ys_[0];
  patch_ids_.clear();
  for (int u = 0; u < W; ++u)
  {
    const double dx = row0.x() + R(0, 0) * xs_[u];
    const double dy = row0.y() + R(1, 0) * xs_[u];
    col_dx_[u] = dx;
    col_dy_[u] = dy;
    col_dxy2_[u] = dx * dx + dy * dy;
    col_tw_[u] = kInf;
    col_wall_[u] = -1;
    if (inside_room)
      nearestWall(b, c, dx, dy, &col_tw_[u], &col_wall_[u]);
    const int wall = col_wall_[u];
    const double tw = col_tw_[u];
    if (wall >= 0)
    {
      col_wall_den_[u] = std::max(std::fabs(wall % 2 == 0 ? dx : dy), kMinSlope);
      const double s = (wall % 2 == 0) ? c.y() + tw * dy : c.x() + tw * dx;
      texture_.wallColumn(wall, s, &patch_ids_, &col_line_[u]);
      const double den = col_wall_den_[u];
      col_fp_lo_[u] = tw * (col_dxy2_[u] + dz2_lo) * fpx / den;
      col_fp_hi_[u] = tw * (col_dxy2_[u] + dz2_hi) * fpx / den;
    }
    // The column from the top: ceiling (or nothing), wall, floor. Each test of the reference's
    // per-pixel order is monotone in v, so its first true row splits the column exactly.
    auto firstRow = [H](auto&& test) {
      int lo = 0, hi = H;  // first v in [0, H) with test(v), H if none
      while (lo < hi)
      {
        const int mid = lo + (hi - lo) / 2;
        if (test(mid))
          hi = mid;
        else
          lo = mid + 1;
      }
      return lo;
    };
    const int v_inside = firstRow([&](int v) {
      if (!(row_dz_[v] < -1e-12) || !inside_room)
        return false;
      const double gx = c.x() + row_tg_[v] * dx, gy = c.y() + row_tg_[v] * dy;
      return gx > b.min_x && gx < b.max_x && gy > b.min_y && gy < b.max_y;
    });
    const int v_nearer = firstRow([&](int v) { return row_tg_[v] <= tw && std::isfinite(row_tg_[v]); });
    col_floor_row_[u] = std::min(v_inside, v_nearer);
    col_wall_row_[u] = wall < 0 ? H : firstRow([&](int v) { return c.z() + tw * row_dz_[v] <= b.wall_height; });
  }
  // per row: how many columns are floor, the first and the last (the floor of a row grows downwards)
  std::fill(row_floor_count_.begin(), row_floor_count_.end(), 0);
  std::fill(row_floor_first_.begin(), row_floor_first_.end(), W);
  std::fill(row_floor_last_.begin(), row_floor_last_.end(), -1);
  for (int u = 0; u < W; ++u)
  {
    const int r = col_floor_row_[u];
    if (r >= H)
      continue;
    ++row_floor_count_[r];
    row_floor_first_[r] = std::min(row_floor_first_[r], u);
    row_floor_last_[r] = std::max(row_floor_last_[r], u);
  }
  for (int v = 1; v < H; ++v)
  {
    row_floor_count_[v] += row_floor_count_[v - 1];
    row_floor_first_[v] = std::min(row_floor_first_[v], row_floor_first_[v - 1]);
    row_floor_last_[v] = std::max(row_floor_last_[v], row_floor_last_[v - 1]);
  }
  const int* ids = patch_ids_.data();
  const auto [dxy2_lo, dxy2_hi] = std::minmax_element(col_dxy2_.begin(), col_dxy2_.end());

  // Walls, a column at a time: runs of rows with one colour (z decreases down the column), kept as
  // segments (first row, colour) per column, and as events "column u changes colour at row v".
  LineMemo rail;
  const double z_step = R(2, 1) / camera_.fy;  // the change of dz from one row to the next
  segments_.clear();
  std::fill(row_first_segment_.begin(), row_first_segment_.end(), -1);
  int last_top = 0;
  for (int u = 0; u < W; ++u)
  {
    const int floor_row = col_floor_row_[u];
    const int top = col_wall_[u] >= 0 ? std::min(col_wall_row_[u], floor_row) : floor_row;
    col_top_[u] = top;
    last_top = std::max(last_top, top);
    if (top >= floor_row)
      continue;
    const double tw = col_tw_[u], den = col_wall_den_[u], lo = col_fp_lo_[u], hi = col_fp_hi_[u];
    const RoomTexture::WallColumn& line = col_line_[u];
    auto colourAt = [&](int v) {
      const double dz = row_dz_[v], dn2 = col_dxy2_[u] + dz * dz;
      return texture_.wall(line, ids, c.z() + tw * dz, Footprint(lo, hi, [&] { return tw * dn2 * fpx / den; }), rail);
    };
    auto segment = [&](int first, const Rgb& colour) {
      segments_.push_back({ u, row_first_segment_[first], colour });
      row_first_segment_[first] = static_cast<int>(segments_.size()) - 1;
    };
    forEachRun(
        top, floor_row - 1, [&](int v) { return texture_.wallKey(line, ids, c.z() + tw * row_dz_[v], lo, hi); },
        [&](int v, const RunKey& key) {
          const double z = c.z() + tw * row_dz_[v];
          const double n = texture_.wallRunLength(line, ids, key, z, z_step * tw, hi);
          return n < H ? v + static_cast<int>(n) : H;
        },
        [&](int first, int, const RunKey&) { segment(first, colourAt(first)); },
        [&](int v) { segment(v, colourAt(v)); });
    wall_depth_[u] = static_cast<float>(tw);
  }

  // Row by row: every column's current wall colour, then the ceiling (or nothing) above the wall
  // and runs of floor columns below it drawn over it.
  FloorMemos memo;
  RoomTexture::CellShades shades;
  const int first_floor_row = *std::min_element(col_floor_row_.begin(), col_floor_row_.end());
  auto drawRow = [&](int v) {
    for (int k = row_first_segment_[v]; k >= 0; k = segments_[k].next)
    {
      const Segment& sg = segments_[k];
      wall_r_[sg.column] = sg.colour.r;
      wall_g_[sg.column] = sg.colour.g;
      wall_b_[sg.column] = sg.colour.b;
    }
    // the columns' wall colours, but where the floor covers the row (one span [first, last])
    const bool one_span = row_floor_count_[v] > 0 &&
                          row_floor_count_[v] == row_floor_last_[v] - row_floor_first_[v] + 1;
    auto copyWall = [&](int a, int e) {
      std::copy(wall_r_.data() + a, wall_r_.data() + e, rv.r + a);
      std::copy(wall_g_.data() + a, wall_g_.data() + e, rv.g + a);
      std::copy(wall_b_.data() + a, wall_b_.data() + e, rv.b + a);
      std::copy(wall_depth_.data() + a, wall_depth_.data() + e, rv.z + a);
    };
    if (one_span)
    {
      copyWall(0, row_floor_first_[v]);
      copyWall(row_floor_last_[v] + 1, W);
    }
    else
      copyWall(0, W);
    const double dz = row_dz_[v], dz2 = dz * dz;
    if (v < last_top)
    {
      // above the walls: the ceiling (where the column has a wall and the ray goes up) or nothing;
      // the ceiling in runs of one colour between its grid lines, like the floor below
      const double tc = row_tc_[v], ceil_den = std::max(dz, kMinSlope);
      const bool up = dz > 1e-12;
      const double c_lo = tc * (*dxy2_lo + dz2) * fpx / ceil_den, c_hi = tc * (*dxy2_hi + dz2) * fpx / ceil_den;
      const bool decided = RoomTexture::ceilingRowDecided(c_lo, c_hi);
      const float tcf = static_cast<float>(tc);
      auto px = [&](int u) { return c.x() + tc * col_dx_[u]; };
      auto py = [&](int u) { return c.y() + tc * col_dy_[u]; };
      auto exactAt = [&](int u) { return tc * (col_dxy2_[u] + dz2) * fpx / ceil_den; };
      for (int u = 0; u < W;)
      {
        if (v >= col_top_[u])
        {
          ++u;
          continue;
        }
        if (!(col_wall_[u] >= 0 && up))
        {
          store(u, b.plain_colour, kInf);
          ++u;
          continue;
        }
        int e = u;
        while (e + 1 < W && v < col_top_[e + 1] && col_wall_[e + 1] >= 0)
          ++e;
        if (!decided)
        {
          for (int k = u; k <= e; ++k)
            store(k, RoomTexture::ceiling(px(k), py(k), exactAt(k)), tc);
          u = e + 1;
          continue;
        }
        using AxisKey = RoomTexture::AxisKey;
        auto keyX = [&](int k) { return RoomTexture::ceilingAxisKey(px(k), c_lo, c_hi); };
        auto keyY = [&](int k) { return RoomTexture::ceilingAxisKey(py(k), c_lo, c_hi); };
        const double sx = tc * R(0, 0) / camera_.fx, sy = tc * R(1, 0) / camera_.fx;
        runsAlongRow(
            u, e, keyX, keyY,
            [&](int k, const AxisKey& key) { return RoomTexture::ceilingAxisRunLength(key, px(k), sx, c_hi); },
            [&](int k, const AxisKey& key) { return RoomTexture::ceilingAxisRunLength(key, py(k), sy, c_hi); },
            [&](int first, int end, const AxisKey& kx, const AxisKey& ky) {
              float grid_x = RoomTexture::ceilingGrid(kx, c_lo), grid_y = RoomTexture::ceilingGrid(ky, c_lo);
              const double cx = 1.2 * static_cast<double>(kx.line), cy = 1.2 * static_cast<double>(ky.line);
              for (int k = first; k < end; ++k)
              {
                if (kx.varying() || ky.varying())
                {
                  const double fp = exactAt(k);
                  if (kx.varying())
                    grid_x = lineDarkness(std::fabs(px(k) - cx), 1.2, 0.02, fp);
                  if (ky.varying())
                    grid_y = lineDarkness(std::fabs(py(k) - cy), 1.2, 0.02, fp);
                }
                const Rgb col = RoomTexture::ceilingColour(grid_x, grid_y);
                rv.set(k, col.r, col.g, col.b, tcf);
              }
            });
        u = e + 1;
      }
    }
    if (v < first_floor_row)
      return;
    const double tg = row_tg_[v];
    const double floor_den = std::max(std::fabs(dz), kMinSlope);
    const double floor_lo = tg * (*dxy2_lo + dz2) * fpx / floor_den, floor_hi = tg * (*dxy2_hi + dz2) * fpx / floor_den;
    // the floor point moves by about (sx, sy) per column
    const double sx = tg * R(0, 0) / camera_.fx, sy = tg * R(1, 0) / camera_.fx;
    auto gx = [&](int u) { return c.x() + tg * col_dx_[u]; };
    auto gy = [&](int u) { return c.y() + tg * col_dy_[u]; };
    auto floorPartsAt = [&](int u) {
      const double dn2 = col_dxy2_[u] + dz2;
      return texture_.floorParts(gx(u), gy(u),
                                 Footprint(floor_lo, floor_hi, [&] { return tg * dn2 * fpx / floor_den; }), memo);
    };
    const bool decided = texture_.floorRowDecided(floor_lo, floor_hi);
    const float tgf = static_cast<float>(tg);
    // the floor's columns in this row: one span when they are contiguous, else found by a scan
    for (int u = one_span ? row_floor_first_[v] : 0; u < W;)
    {
      if (v < col_floor_row_[u])
      {
        ++u;
        continue;
      }
      int e = u;
      if (one_span)
        e = row_floor_last_[v];
      else
        while (e + 1 < W && v >= col_floor_row_[e + 1])
          ++e;
      if (!decided)
      {
        for (int k = u; k <= e; ++k)
          store(k, scale(RoomTexture::floorColour(floorPartsAt(k)), RoomTexture::kFloorShade), tg);
        u = one_span ? W : e + 1;
        continue;
      }
      // Runs: the x part and the y part of the floor's decisions change independently along the
      // row; a run ends where either does (found exactly, one axis at a time).
      using AxisKey = RoomTexture::AxisKey;
      runsAlongRow(
          u, e, [&](int k) { return texture_.floorAxisKey(gx(k), floor_lo, floor_hi); },
          [&](int k) { return texture_.floorAxisKey(gy(k), floor_lo, floor_hi); },
          [&](int k, const AxisKey& key) { return texture_.floorAxisRunLength(key, gx(k), sx, floor_hi); },
          [&](int k, const AxisKey& key) { return texture_.floorAxisRunLength(key, gy(k), sy, floor_hi); },
          [&](int first, int end, const AxisKey& kx, const AxisKey& ky) {
            RoomTexture::FloorParts parts = texture_.floorPartsOf(kx, ky, floor_lo, floor_hi, shades);
            if (!kx.varying() && !ky.varying())
            {
              const Rgb col = scale(RoomTexture::floorColour(parts), RoomTexture::kFloorShade);
              for (int k = first; k < end; ++k)
                rv.set(k, col.r, col.g, col.b, tgf);
              return;
            }
            // an axis's grout depends on each pixel's exact footprint; the rest is the run's
            const double cx = b.tile_m * static_cast<double>(kx.line), cy = b.tile_m * static_cast<double>(ky.line);
            for (int k = first; k < end; ++k)
            {
              const double fp = tg * (col_dxy2_[k] + dz2) * fpx / floor_den;
              if (kx.varying())
                parts.grout_x = texture_.grout(std::fabs(gx(k) - cx), fp);
              if (ky.varying())
                parts.grout_y = texture_.grout(std::fabs(gy(k) - cy), fp);
              const Rgb col = scale(RoomTexture::floorColour(parts), RoomTexture::kFloorShade);
              rv.set(k, col.r, col.g, col.b, tgf);
            }
          });
      u = one_span ? W : e + 1;
    }
  };
  for (int v = 0; v < H; ++v)
  {
    drawRow(v);
    sink.row(v, rv);
  }
}

void RoomRasterizer::renderGeneral(const Eigen::Isometry3d& T, RowView& rv, RowSink& sink)
{
  const Backdrop& b = room_;
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d c = T.translation();
  const int W = camera_.width, H = camera_.height;
  const double fpx = 1.0 / std::min(camera_.fx, camera_.fy);
  const bool inside_room = c.x() > b.min_x && c.x() < b.max_x && c.y() > b.min_y && c.y() < b.max_y && c.z() > 0.0 &&
                           c.z() < b.wall_height;
  const Store store{ rv };
  FloorMemos memo;
  LineMemo rail;
  RoomTexture::WallColumn line;
  for (int v = 0; v < H; ++v)
  {
    const Eigen::Vector3d row = R.col(2) + R.col(1) * ys_[v];
    for (int u = 0; u < W; ++u)
    {
      const int i = u;
      const Eigen::Vector3d d = row + R.col(0) * xs_[u];
      const double dn2 = d.squaredNorm();
      double tg = kInf;
      if (d.z() < -1e-12)
      {
        tg = -c.z() / d.z();
        const double gx = c.x() + tg * d.x(), gy = c.y() + tg * d.y();
        if (inside_room && gx > b.min_x && gx < b.max_x && gy > b.min_y && gy < b.max_y)
        {
          const double fp = tg * dn2 * fpx / std::max(-d.z(), kMinSlope);
          store(i, scale(texture_.floor(gx, gy, exactFootprint(fp), memo), RoomTexture::kFloorShade), tg);
          continue;
        }
      }
      double tw = kInf;
      int wall = -1;
      if (inside_room)
        nearestWall(b, c, d.x(), d.y(), &tw, &wall);
      if (tg <= tw && std::isfinite(tg))
      {
        const double fp = tg * dn2 * fpx / std::max(std::fabs(d.z()), kMinSlope);
        store(i,
              scale(texture_.floor(c.x() + tg * d.x(), c.y() + tg * d.y(), exactFootprint(fp), memo),
                    RoomTexture::kFloorShade),
              tg);
      }
      else if (wall >= 0)
      {
        const double zw = c.z() + tw * d.z();
        if (zw <= b.wall_height)
        {
          const double s = (wall % 2 == 0) ? c.y() + tw * d.y() : c.x() + tw * d.x();
          patch_ids_.clear();
          texture_.wallColumn(wall, s, &patch_ids_, &line);
          const double fp = tw * dn2 * fpx / std::max(std::fabs(wall % 2 == 0 ? d.x() : d.y()), kMinSlope);
          store(i, texture_.wall(line, patch_ids_.data(), zw, exactFootprint(fp), rail), tw);
        }
        else if (d.z() > 1e-12)
        {
          const double t = (b.wall_height - c.z()) / d.z();
          store(i,
                RoomTexture::ceiling(c.x() + t * d.x(), c.y() + t * d.y(), t * dn2 * fpx / std::max(d.z(), kMinSlope)),
                t);
        }
        else
          store(i, b.plain_colour, kInf);
      }
      else
        store(i, b.plain_colour, kInf);
    }
    sink.row(v, rv);
  }
}

}  // namespace detail
}  // namespace convoy_sim
