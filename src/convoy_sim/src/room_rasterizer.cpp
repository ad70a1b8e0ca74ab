#include "room_rasterizer.h"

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
  RadianceLayer* out;
  void operator()(std::size_t i, const Rgb& c, double t) const
  {
    out->set(i, c.r, c.g, c.b, static_cast<float>(t));
  }
};

/// The nearest wall along a horizontal direction (dx, dy) from c: distance and wall id (-1: none).
inline void nearestWall(const Backdrop& b, const Eigen::Vector3d& c, double dx, double dy, double* tw, int* wall)
{
  *tw = kInf;
  *wall = -1;
  if (dx > 1e-12) { *tw = (b.max_x - c.x()) / dx; *wall = 0; }
  else if (dx < -1e-12) { *tw = (b.min_x - c.x()) / dx; *wall = 2; }
  double ty = kInf;
  int wy = -1;
  if (dy > 1e-12) { ty = (b.max_y - c.y()) / dy; wy = 1; }
  else if (dy < -1e-12) { ty = (b.min_y - c.y()) / dy; wy = 3; }
  if (ty < *tw) { *tw = ty; *wall = wy; }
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
  col_dx_.resize(w); col_dy_.resize(w); col_dxy2_.resize(w); col_tw_.resize(w); col_wall_den_.resize(w);
  col_wall_.resize(w);
  col_line_.resize(w);
  patch_ids_.reserve(w * 4);
}

bool RoomRasterizer::isLevel(const Eigen::Matrix3d& R)
{
  // optical x has no vertical component, optical y no horizontal one
  return R(2, 0) == 0.0 && R(0, 1) == 0.0 && R(1, 1) == 0.0;
}

void RoomRasterizer::render(const Eigen::Isometry3d& T, RadianceLayer* out)
{
  if (!room_.textured)
  {
    const Rgb& c = room_.plain_colour;
    std::fill(out->r.begin(), out->r.end(), c.r);
    std::fill(out->g.begin(), out->g.end(), c.g);
    std::fill(out->b.begin(), out->b.end(), c.b);
    std::fill(out->z.begin(), out->z.end(), kInfDepth);
    return;
  }
  if (isLevel(T.linear()))
    renderLevel(T, out);
  else
    renderGeneral(T, out);
}

void RoomRasterizer::renderLevel(const Eigen::Isometry3d& T, RadianceLayer* out)
{
  const Backdrop& b = room_;
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d c = T.translation();
  const int W = camera_.width, H = camera_.height;
  const double fpx = 1.0 / std::min(camera_.fx, camera_.fy);
  const bool inside_room = c.x() > b.min_x && c.x() < b.max_x && c.y() > b.min_y && c.y() < b.max_y &&
                           c.z() > 0.0 && c.z() < b.wall_height;
  const Store store{ out };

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
    if (wall >= 0)
    {
      col_wall_den_[u] = std::max(std::fabs(wall % 2 == 0 ? dx : dy), kMinSlope);
      const double s = (wall % 2 == 0) ? c.y() + col_tw_[u] * dy : c.x() + col_tw_[u] * dx;
      texture_.wallColumn(wall, s, &patch_ids_, &col_line_[u]);
    }
  }
  const int* ids = patch_ids_.data();

  CellMemo tile, speckle;
  for (int v = 0; v < H; ++v)
  {
    // Per row: the ray's vertical component (R(2,0) = 0), so the floor and ceiling distances.
    const double dz = R(2, 2) + R(2, 1) * ys_[v];
    const double dz2 = dz * dz;
    const bool down = dz < -1e-12, up = dz > 1e-12;
    const double tg = down ? -c.z() / dz : kInf;
    const double floor_den = std::max(std::fabs(dz), kMinSlope);
    const double tc = up ? (b.wall_height - c.z()) / dz : kInf;
    const double ceil_den = std::max(dz, kMinSlope);
    const std::size_t row = static_cast<std::size_t>(v) * W;
    for (int u = 0; u < W; ++u)
    {
      const std::size_t i = row + u;
      const double dx = col_dx_[u], dy = col_dy_[u];
      const double dn2 = col_dxy2_[u] + dz2;
      if (down)
      {
        // a floor point inside the room is nearer than every wall (the room is convex)
        const double gx = c.x() + tg * dx, gy = c.y() + tg * dy;
        if (inside_room && gx > b.min_x && gx < b.max_x && gy > b.min_y && gy < b.max_y)
        {
          const double fp = tg * dn2 * fpx / floor_den;
          store(i, scale(texture_.floor(gx, gy, fp, tile, speckle), RoomTexture::kFloorShade), tg);
          continue;
        }
      }
      const double tw = col_tw_[u];
      const int wall = col_wall_[u];
      if (tg <= tw && std::isfinite(tg))
      {
        const double fp = tg * dn2 * fpx / floor_den;
        store(i, scale(texture_.floor(c.x() + tg * dx, c.y() + tg * dy, fp, tile, speckle), RoomTexture::kFloorShade), tg);
      }
      else if (wall >= 0)
      {
        const double zw = c.z() + tw * dz;
        if (zw <= b.wall_height)
          store(i, texture_.wall(col_line_[u], ids, zw, tw * dn2 * fpx / col_wall_den_[u]), tw);
        else if (up)
          store(i, RoomTexture::ceiling(c.x() + tc * dx, c.y() + tc * dy, tc * dn2 * fpx / ceil_den), tc);
        else
          store(i, b.plain_colour, kInf);
      }
      else
        store(i, b.plain_colour, kInf);
    }
  }
}

void RoomRasterizer::renderGeneral(const Eigen::Isometry3d& T, RadianceLayer* out)
{
  const Backdrop& b = room_;
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d c = T.translation();
  const int W = camera_.width, H = camera_.height;
  const double fpx = 1.0 / std::min(camera_.fx, camera_.fy);
  const bool inside_room = c.x() > b.min_x && c.x() < b.max_x && c.y() > b.min_y && c.y() < b.max_y &&
                           c.z() > 0.0 && c.z() < b.wall_height;
  const Store store{ out };
  CellMemo tile, speckle;
  RoomTexture::WallColumn line;
  for (int v = 0; v < H; ++v)
  {
    const Eigen::Vector3d row = R.col(2) + R.col(1) * ys_[v];
    for (int u = 0; u < W; ++u)
    {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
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
          store(i, scale(texture_.floor(gx, gy, fp, tile, speckle), RoomTexture::kFloorShade), tg);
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
        store(i, scale(texture_.floor(c.x() + tg * d.x(), c.y() + tg * d.y(), fp, tile, speckle), RoomTexture::kFloorShade), tg);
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
          store(i, texture_.wall(line, patch_ids_.data(), zw, fp), tw);
        }
        else if (d.z() > 1e-12)
        {
          const double t = (b.wall_height - c.z()) / d.z();
          store(i, RoomTexture::ceiling(c.x() + t * d.x(), c.y() + t * d.y(), t * dn2 * fpx / std::max(d.z(), kMinSlope)), t);
        }
        else
          store(i, b.plain_colour, kInf);
      }
      else
        store(i, b.plain_colour, kInf);
    }
  }
}

}  // namespace detail
}  // namespace convoy_sim
