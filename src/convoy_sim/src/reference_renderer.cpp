// The reference renderer: the first implementation of the simulated camera, unchanged except for
// the class name and the pieces now shared with Renderer (see reference_renderer.h).
#include <convoy_sim/reference_renderer.h>

#include "convex_polygon.h"
#include "counter_noise.h"

#include <algorithm>
#include <ctime>
#include <cmath>
#include <limits>

namespace convoy_sim
{
namespace
{
constexpr float kInf = std::numeric_limits<float>::infinity();

// CPU time of the calling thread (what a frame costs, whatever else runs on the machine)
struct Clock
{
  using time_point = double;
  static double now()
  {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
  }
};
double msSince(double t0)
{
  return Clock::now() - t0;
}

using detail::EdgePoly;
using detail::kNear;
using detail::mix64;
using detail::plateCorners;
using detail::Poly;
using detail::projectClipped;

// ---- procedural textures ------------------------------------------------------------------------
// floor() without a libm call (|x| < 2^62, which world coordinates in metres / tile sizes are)
inline std::int64_t ifloor(double x)
{
  const auto i = static_cast<std::int64_t>(x);
  return i - (x < static_cast<double>(i));
}
inline float hash01(std::int64_t i, std::int64_t j, std::uint64_t salt)
{
  const std::uint64_t h = mix64(static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^
                                (static_cast<std::uint64_t>(j) + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full ^ salt);
  return static_cast<float>((h >> 40) * (1.0 / 16777216.0));
}

// Darkness 0..1 of periodic lines of width `w` (period `p`) at `x`, box-filtered over a footprint `fp`.
inline float lines(double x, double p, double w, double fp)
{
  if (fp >= p)
    return static_cast<float>(w / p);
  const double m = std::fabs(x - p * static_cast<double>(ifloor(x * (1.0 / p) + 0.5)));
  const double ww = std::max(w, fp);
  return m < 0.5 * ww ? static_cast<float>(w / ww) : 0.f;
}

inline Rgb scale(const Rgb& c, float k)
{
  return { c.r * k, c.g * k, c.b * k };
}

Rgb floorColour(const Backdrop& b, const Eigen::Vector3d& p, double fp)
{
  const double tile = b.tile_m, inv_tile = 1.0 / tile;
  const std::int64_t ti = ifloor(p.x() * inv_tile);
  const std::int64_t tj = ifloor(p.y() * inv_tile);
  float var = 0.9f + 0.18f * hash01(ti, tj, 17);
  if (fp > tile)
    var = 0.99f;
  // speckle inside a tile at a 5 cm scale (only where it is resolved)
  if (fp < 0.05)
    var *= 0.96f + 0.08f * hash01(ifloor(p.x() * 20.0), ifloor(p.y() * 20.0), 99);
  const float grout = std::max(lines(p.x(), tile, 0.012, fp), lines(p.y(), tile, 0.012, fp));
  const Rgb base{ 163.f, 156.f, 142.f };
  return scale(base, var * (1.f - 0.5f * grout));
}

Rgb wallColour(const Backdrop& b, int wall, const Eigen::Vector3d& p, double fp)
{
  const double s = (wall % 2 == 0) ? p.y() : p.x();
  const double z = p.z();
  static const float shade[4] = { 0.97f, 0.9f, 0.82f, 0.88f };
  for (auto it = b.patches.rbegin(); it != b.patches.rend(); ++it)
  {
    if (it->wall == wall && s >= it->s0 && s <= it->s1 && z >= it->z0 && z <= it->z1)
    {
      float k = shade[wall];
      if (it->stripes && std::fmod(z - it->z0, 0.1) < 0.05)
        k *= 0.7f;
      return scale(it->colour, k);
    }
  }
  if (z < 0.12)
    return scale(Rgb{ 72.f, 66.f, 60.f }, shade[wall]);
  // one door per wall, 2 m right of the wall's middle
  const double lo = (wall % 2 == 0) ? b.min_y : b.max_x;
  const double hi = (wall % 2 == 0) ? b.max_y : b.min_x;
  const double door = 0.5 * (lo + hi) + 2.0;
  if (std::fabs(s - door) < 0.45 && z < 2.05)
  {
    const float frame = (std::fabs(s - door) > 0.40 || z > 2.0) ? 0.6f : 1.f;
    return scale(Rgb{ 120.f, 86.f, 58.f }, shade[wall] * frame);
  }
  const float seam = lines(s, 1.2, 0.012, fp);
  const float rail = lines(z - 1.0, 10.0, 0.05, fp);
  const Rgb paint{ 212.f, 210.f, 200.f };
  Rgb c = scale(paint, shade[wall] * (1.f - 0.3f * seam));
  if (rail > 0.f)
  {
    const Rgb wood{ 150.f, 120.f, 90.f };
    c = { c.r + rail * (wood.r - c.r), c.g + rail * (wood.g - c.g), c.b + rail * (wood.b - c.b) };
  }
  return c;
}

Rgb ceilingColour(const Eigen::Vector3d& p, double fp)
{
  const float grid = std::max(lines(p.x(), 1.2, 0.02, fp), lines(p.y(), 1.2, 0.02, fp));
  return scale(Rgb{ 228.f, 228.f, 224.f }, 1.f - 0.25f * grid);
}

}  // namespace

// ================================================================================================
ReferenceRenderer::ReferenceRenderer(const PinholeCamera& camera, const Scene& scene) : camera_(camera), scene_(scene)
{
  camera_.validate();
  scene_.validate();
  const std::size_t n = static_cast<std::size_t>(camera_.width) * camera_.height;
  static_rgb_.resize(3 * n);
  static_depth_.resize(n);
  work_rgb_.resize(3 * n);
  work_depth_.resize(n);
  detail::gaussTable();  // build the table now, not in the first frame
}

PlateGroundTruth ReferenceRenderer::render(const FrameInput& in, std::uint8_t* data, int width, int height,
                                           std::size_t step)
{
  checkFrameArguments(camera_, in, data, width, height, step);

  auto t0 = Clock::now();
  stats_ = RenderStats();
  const bool same_pose = cache_valid_ && cached_pose_.matrix() == in.T_world_camera.matrix();
  if (!same_pose)
  {
    renderStatic(in.T_world_camera);
    cached_pose_ = in.T_world_camera;
    cache_valid_ = true;
    stats_.static_ms = msSince(t0);
  }
  stats_.static_cached = same_pose;

  t0 = Clock::now();
  // moving things are drawn into work_* over a copy of the static layer, only where they can be
  const PlateGroundTruth gt = groundTruth(in);
  std::vector<PixelRect> box_rects;
  PixelRect dirty;
  for (const auto& b : in.vehicle_boxes)
  {
    box_rects.push_back(boxRect(b, in.T_world_camera));
    dirty.unite(box_rects.back());
  }
  const PixelRect plate_rect = in.plate_present ? plateRect(gt.T_camera_plate) : PixelRect();
  dirty.unite(plate_rect);
  // other plates, farthest first
  std::vector<std::pair<double, Eigen::Isometry3d>> others;
  const Eigen::Isometry3d T_cam_world = in.T_world_camera.inverse(Eigen::Isometry);
  for (const auto& T_wp : in.other_plates_in_world)
  {
    const Eigen::Isometry3d T_cp = T_cam_world * T_wp;
    others.emplace_back(T_cp.translation().z(), T_cp);
  }
  std::sort(others.begin(), others.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<PixelRect> other_rects;
  for (const auto& o : others)
  {
    other_rects.push_back(plateRect(o.second));
    dirty.unite(other_rects.back());
  }
  if (!dirty.empty())
  {
    const int W = camera_.width;
    for (int v = dirty.v0; v <= dirty.v1; ++v)
    {
      const std::size_t a = static_cast<std::size_t>(v) * W + dirty.u0, n = dirty.u1 - dirty.u0 + 1;
      std::copy(static_rgb_.begin() + 3 * a, static_rgb_.begin() + 3 * (a + n), work_rgb_.begin() + 3 * a);
      std::copy(static_depth_.begin() + a, static_depth_.begin() + a + n, work_depth_.begin() + a);
    }
  }
  for (std::size_t k = 0; k < in.vehicle_boxes.size(); ++k)
    renderBox(in.vehicle_boxes[k], in.T_world_camera, box_rects[k], work_rgb_.data(), work_depth_.data());
  for (std::size_t k = 0; k < others.size(); ++k)
    if (!other_rects[k].empty() && others[k].first > gt.T_camera_plate.translation().z())
      renderPlate(others[k].second, other_rects[k]);
  if (!plate_rect.empty())
    renderPlate(gt.T_camera_plate, plate_rect);
  for (std::size_t k = 0; k < others.size(); ++k)
    if (!other_rects[k].empty() && !(others[k].first > gt.T_camera_plate.translation().z()))
      renderPlate(others[k].second, other_rects[k]);
  stats_.dynamic_ms = msSince(t0);

  t0 = Clock::now();
  writeOutput(in, dirty, data, step);
  stats_.output_ms = msSince(t0);
  return gt;
}

void ReferenceRenderer::renderStatic(const Eigen::Isometry3d& T)
{
  const Backdrop& b = scene_.backdrop;
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d c = T.translation();
  const int W = camera_.width, H = camera_.height;
  const double fpx = 1.0 / std::min(camera_.fx, camera_.fy);
  const bool inside_room = c.x() > b.min_x && c.x() < b.max_x && c.y() > b.min_y && c.y() < b.max_y && c.z() > 0.0 &&
                           c.z() < b.wall_height;
  for (int v = 0; v < H; ++v)
  {
    const Eigen::Vector3d row = R.col(2) + R.col(1) * ((v - camera_.cy) / camera_.fy);
    for (int u = 0; u < W; ++u)
    {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      float* px = &static_rgb_[3 * i];
      if (!b.textured)
      {
        px[0] = b.plain_colour.r;
        px[1] = b.plain_colour.g;
        px[2] = b.plain_colour.b;
        static_depth_[i] = kInf;
        continue;
      }
      const Eigen::Vector3d d = row + R.col(0) * ((u - camera_.cx) / camera_.fx);
      // pixel footprint on a surface of normal n at depth t: ~ t |d|^2 / (f |d.n|) (|d| >= 1 here)
      const double dn2 = d.squaredNorm();
      double tg = std::numeric_limits<double>::infinity();
      if (d.z() < -1e-12)
      {
        tg = -c.z() / d.z();
        // a floor point inside the room is nearer than every wall (the room is convex): skip the walls
        const double gx = c.x() + tg * d.x(), gy = c.y() + tg * d.y();
        if (inside_room && gx > b.min_x && gx < b.max_x && gy > b.min_y && gy < b.max_y)
        {
          const Rgb col = scale(floorColour(b, Eigen::Vector3d(gx, gy, 0.0), tg * dn2 * fpx / std::max(-d.z(), 0.03)),
                                0.92f);
          px[0] = col.r;
          px[1] = col.g;
          px[2] = col.b;
          static_depth_[i] = static_cast<float>(tg);
          continue;
        }
      }
      double tw = std::numeric_limits<double>::infinity();
      int wall = -1;
      if (inside_room)
      {
        if (d.x() > 1e-12)
        {
          tw = (b.max_x - c.x()) / d.x();
          wall = 0;
        }
        else if (d.x() < -1e-12)
        {
          tw = (b.min_x - c.x()) / d.x();
          wall = 2;
        }
        double ty = std::numeric_limits<double>::infinity();
        int wy = -1;
        if (d.y() > 1e-12)
        {
          ty = (b.max_y - c.y()) / d.y();
          wy = 1;
        }
        else if (d.y() < -1e-12)
        {
          ty = (b.min_y - c.y()) / d.y();
          wy = 3;
        }
        if (ty < tw)
        {
          tw = ty;
          wall = wy;
        }
      }
      Rgb col = b.plain_colour;
      double t = std::numeric_limits<double>::infinity();
      if (tg <= tw && std::isfinite(tg))
      {
        t = tg;
        col = floorColour(b, c + t * d, t * dn2 * fpx / std::max(std::fabs(d.z()), 0.03));
        col = scale(col, 0.92f);
      }
      else if (wall >= 0)
      {
        const double zw = c.z() + tw * d.z();
        if (zw <= b.wall_height)
        {
          t = tw;
          col = wallColour(b, wall, c + t * d,
                           t * dn2 * fpx / std::max(std::fabs(wall % 2 == 0 ? d.x() : d.y()), 0.03));
        }
        else if (d.z() > 1e-12)
        {
          t = (b.wall_height - c.z()) / d.z();
          col = ceilingColour(c + t * d, t * dn2 * fpx / std::max(d.z(), 0.03));
        }
      }
      px[0] = col.r;
      px[1] = col.g;
      px[2] = col.b;
      static_depth_[i] = static_cast<float>(t);
    }
  }
  for (const auto& box : scene_.obstacles)
    renderBox(box, T, boxRect(box, T), static_rgb_.data(), static_depth_.data());
}

void ReferenceRenderer::PixelRect::unite(const PixelRect& o)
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

ReferenceRenderer::PixelRect ReferenceRenderer::boxRect(const BoxObstacle& box, const Eigen::Isometry3d& T) const
{
  const Eigen::Vector3d centre(box.x, box.y, box.z_min + 0.5 * box.height);
  const Eigen::Matrix3d Rb = Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d half(0.5 * box.size_x, 0.5 * box.size_y, 0.5 * box.height);
  PixelRect r;
  if (((Rb.transpose() * (T.translation() - centre)).array().abs() <= half.array()).all())
    return r;  // camera inside the box: ignored
  const Eigen::Isometry3d T_cam_world = T.inverse(Eigen::Isometry);
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (int k = 0; k < 8; ++k)
  {
    const Eigen::Vector3d corner_box((k & 1 ? 1 : -1) * half.x(), (k & 2 ? 1 : -1) * half.y(),
                                     (k & 4 ? 1 : -1) * half.z());
    const Eigen::Vector3d pc = T_cam_world * (centre + Rb * corner_box);
    if (pc.z() <= kNear)
      return PixelRect{ 0, 0, camera_.width - 1, camera_.height - 1 };  // a corner behind the camera: test everything
    const Eigen::Vector2d uv = camera_.project(pc);
    umin = std::min(umin, uv.x());
    umax = std::max(umax, uv.x());
    vmin = std::min(vmin, uv.y());
    vmax = std::max(vmax, uv.y());
  }
  if (umax < -1.0 || vmax < -1.0 || umin > camera_.width || vmin > camera_.height)
    return r;
  r.u0 = std::max(0, static_cast<int>(std::floor(umin)));
  r.u1 = std::min(camera_.width - 1, static_cast<int>(std::ceil(umax)));
  r.v0 = std::max(0, static_cast<int>(std::floor(vmin)));
  r.v1 = std::min(camera_.height - 1, static_cast<int>(std::ceil(vmax)));
  return r;
}

void ReferenceRenderer::renderBox(const BoxObstacle& box, const Eigen::Isometry3d& T, const PixelRect& rect, float* rgb,
                                  float* depth) const
{
  if (rect.empty())
    return;
  // Box frame: centre at mid-height, axes along its yaw.
  const Eigen::Vector3d centre(box.x, box.y, box.z_min + 0.5 * box.height);
  const Eigen::Matrix3d Rb = Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d half(0.5 * box.size_x, 0.5 * box.size_y, 0.5 * box.height);
  // camera -> box frame
  const Eigen::Matrix3d Rcb = Rb.transpose() * T.linear();  // optical-frame direction -> box frame
  const Eigen::Vector3d o = Rb.transpose() * (T.translation() - centre);
  static const float face_shade[6] = { 0.86f, 0.66f, 0.76f, 0.58f, 1.0f, 0.5f };  // +x -x +y -y +z -z
  const float tint = 0.92f +
                     0.16f * hash01(static_cast<std::int64_t>(box.x * 100), static_cast<std::int64_t>(box.y * 100), 5);
  for (int v = rect.v0; v <= rect.v1; ++v)
  {
    for (int u = rect.u0; u <= rect.u1; ++u)
    {
      const Eigen::Vector3d d = Rcb * camera_.ray(u, v);
      double tmin = -1e300, tmax = 1e300;
      int face = -1;
      bool miss = false;
      for (int a = 0; a < 3 && !miss; ++a)
      {
        if (std::fabs(d[a]) < 1e-15)
        {
          if (std::fabs(o[a]) > half[a])
            miss = true;
          continue;
        }
        double t1 = (-half[a] - o[a]) / d[a], t2 = (half[a] - o[a]) / d[a];
        int f = 2 * a + 1;  // entering through the - face
        if (t1 > t2)
        {
          std::swap(t1, t2);
          f = 2 * a;  // entering through the + face
        }
        if (t1 > tmin)
        {
          tmin = t1;
          face = f;
        }
        tmax = std::min(tmax, t2);
        if (tmin > tmax)
          miss = true;
      }
      if (miss || tmin <= kNear || face < 0)
        continue;
      const std::size_t i = static_cast<std::size_t>(v) * camera_.width + u;
      if (tmin >= depth[i])
        continue;
      depth[i] = static_cast<float>(tmin);
      // darker 2 cm bands along the box's edges
      const Eigen::Vector3d p = o + tmin * d;
      const int axis = face / 2;
      float edge = 1.f;
      for (int a = 0; a < 3; ++a)
        if (a != axis && half[a] - std::fabs(p[a]) < 0.02)
          edge = 0.72f;
      const float k = face_shade[face] * edge * tint;
      rgb[3 * i] = box.colour.r * k;
      rgb[3 * i + 1] = box.colour.g * k;
      rgb[3 * i + 2] = box.colour.b * k;
    }
  }
}

ReferenceRenderer::PixelRect ReferenceRenderer::plateRect(const Eigen::Isometry3d& T_camera_plate) const
{
  const PlateSpec& ps = scene_.plate;
  const Poly outer = projectClipped(
      camera_, plateCorners(T_camera_plate, 0.5 * ps.width_m + ps.border_m, 0.5 * ps.height_m + ps.border_m));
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

void ReferenceRenderer::renderPlate(const Eigen::Isometry3d& Tcp, const PixelRect& rect)
{
  const PlateSpec& ps = scene_.plate;
  EdgePoly outer, inner;
  outer.build(
      projectClipped(camera_, plateCorners(Tcp, 0.5 * ps.width_m + ps.border_m, 0.5 * ps.height_m + ps.border_m)));
  inner.build(projectClipped(camera_, plateCorners(Tcp, 0.5 * ps.width_m, 0.5 * ps.height_m)));
  if (!outer.valid)
    return;
  const Eigen::Vector3d p0 = Tcp.translation();
  const Eigen::Vector3d n = Tcp.linear().col(0);
  const double np0 = n.dot(p0);
  const bool front_facing = np0 > 0.0;  // the camera is on the coloured side (see groundTruth)
  const Rgb fill = front_facing ? ps.colour : ps.back_colour;
  const Rgb edge = front_facing ? ps.border_colour : ps.back_colour;
  for (int v = rect.v0; v <= rect.v1; ++v)
  {
    for (int u = rect.u0; u <= rect.u1; ++u)
    {
      const double co = outer.cover(u, v);
      if (co <= 0.0)
        continue;
      const double ci = std::min(co, inner.cover(u, v));
      const std::size_t i = static_cast<std::size_t>(v) * camera_.width + u;
      // depth of the plate plane along this pixel's ray; nearer geometry hides the plate
      const double nr = n.dot(camera_.ray(u, v));
      const double t = std::fabs(nr) > 1e-15 ? np0 / nr : kInf;
      if (!(t > 0.0) || work_depth_[i] < t)
        continue;
      float* px = &work_rgb_[3 * i];
      const float a_bg = static_cast<float>(1.0 - co), a_edge = static_cast<float>(co - ci),
                  a_in = static_cast<float>(ci);
      px[0] = a_bg * px[0] + a_edge * edge.r + a_in * fill.r;
      px[1] = a_bg * px[1] + a_edge * edge.g + a_in * fill.g;
      px[2] = a_bg * px[2] + a_edge * edge.b + a_in * fill.b;
      if (co >= 0.5)
        work_depth_[i] = static_cast<float>(t);
    }
  }
}

void ReferenceRenderer::writeOutput(const FrameInput& in, const PixelRect& dirty, std::uint8_t* data,
                                    std::size_t step) const
{
  const int W = camera_.width, H = camera_.height;
  const float gain = static_cast<float>(in.gain);
  const float sigma = static_cast<float>(in.noise_std);
  const float* g = detail::gaussTable();
  const std::uint64_t frame_key = mix64(scene_.noise_seed * 0x9E3779B97F4A7C15ull + 0x1234567ull) ^
                                  mix64(in.frame_index + 0x5851F42D4C957F2Dull);
  auto clampRound = [](float x) { return static_cast<std::uint8_t>(std::min(255.f, std::max(0.f, x)) + 0.5f); };
  // pixels [a, b) of row v from `src` (a row of RGB floats indexed by column)
  auto span = [&](int v, int a, int b, const float* src, std::uint8_t* out) {
    if (sigma > 0.f)
    {
      // counter-based: the noise of pixel (u, v) depends only on (seed, frame, v, u)
      const std::uint64_t row_key = mix64(frame_key ^ (static_cast<std::uint64_t>(v) * 0xD1B54A32D192ED03ull));
      for (int u = a; u < b; ++u)
      {
        const std::uint64_t bits = mix64(row_key + static_cast<std::uint64_t>(u) * 0x9E3779B97F4A7C15ull);
        out[4 * u] = clampRound(src[3 * u] * gain + sigma * g[bits & 0xFFFFu]);
        out[4 * u + 1] = clampRound(src[3 * u + 1] * gain + sigma * g[(bits >> 16) & 0xFFFFu]);
        out[4 * u + 2] = clampRound(src[3 * u + 2] * gain + sigma * g[(bits >> 32) & 0xFFFFu]);
        out[4 * u + 3] = 255;
      }
    }
    else
    {
      for (int u = a; u < b; ++u)
      {
        out[4 * u] = clampRound(src[3 * u] * gain);
        out[4 * u + 1] = clampRound(src[3 * u + 1] * gain);
        out[4 * u + 2] = clampRound(src[3 * u + 2] * gain);
        out[4 * u + 3] = 255;
      }
    }
  };
  for (int v = 0; v < H; ++v)
  {
    std::uint8_t* out = data + static_cast<std::size_t>(v) * step;
    const std::size_t row = 3 * static_cast<std::size_t>(v) * W;
    const float* st = &static_rgb_[row];
    if (dirty.empty() || v < dirty.v0 || v > dirty.v1)
      span(v, 0, W, st, out);
    else
    {
      span(v, 0, dirty.u0, st, out);
      span(v, dirty.u0, dirty.u1 + 1, &work_rgb_[row], out);
      span(v, dirty.u1 + 1, W, st, out);
    }
  }
}

}  // namespace convoy_sim
