#include "box_rasterizer.h"

#include "convex_polygon.h"
#include "room_texture.h"

#include <cmath>

namespace convoy_sim
{
namespace detail
{
namespace
{
/// px: a pixel centre nearer than this to a face edge is decided by the slab test. Far above the
/// rounding of either computation (~1e-12 px), far below a pixel.
constexpr double kEdgeEps = 1e-4;
const float kFaceShade[6] = { 0.86f, 0.66f, 0.76f, 0.58f, 1.0f, 0.5f };  // +x -x +y -y +z -z

/// The box with the camera in its frame (centre at mid-height, axes along its yaw).
struct BoxView
{
  Eigen::Vector3d centre, half, o;  ///< o: camera position in the box frame
  Eigen::Matrix3d Rb, Rcb;          ///< box -> world; optical-frame direction -> box frame
  Eigen::Isometry3d T_cam_world;
  bool camera_inside = false;

  BoxView(const BoxObstacle& box, const Eigen::Isometry3d& T)
  {
    centre = Eigen::Vector3d(box.x, box.y, box.z_min + 0.5 * box.height);
    Rb = Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    half = Eigen::Vector3d(0.5 * box.size_x, 0.5 * box.size_y, 0.5 * box.height);
    Rcb = Rb.transpose() * T.linear();
    o = Rb.transpose() * (T.translation() - centre);
    camera_inside = (o.array().abs() <= half.array()).all();
    T_cam_world = T.inverse(Eigen::Isometry);
  }
  /// Face f (0..5: +x -x +y -y +z -z) is turned towards the camera.
  bool faces(int f) const
  {
    const int a = f / 2;
    return f % 2 == 0 ? o[a] > half[a] : o[a] < -half[a];
  }
  /// Its corners in the camera frame, in cyclic order.
  std::array<Eigen::Vector3d, 4> corners(int f) const
  {
    const int a = f / 2, b = (a + 1) % 3, c = (a + 2) % 3;
    const double sb[4] = { -1, 1, 1, -1 }, sc[4] = { -1, -1, 1, 1 };
    std::array<Eigen::Vector3d, 4> out;
    for (int k = 0; k < 4; ++k)
    {
      Eigen::Vector3d p;
      p[a] = (f % 2 == 0 ? 1.0 : -1.0) * half[a];
      p[b] = sb[k] * half[b];
      p[c] = sc[k] * half[c];
      out[k] = T_cam_world * (centre + Rb * p);
    }
    return out;
  }
};

/// The reference renderer's ray/box test: entry distance and face of the ray d (box frame).
inline bool slabHit(const Eigen::Vector3d& o, const Eigen::Vector3d& half, const Eigen::Vector3d& d, double* t_entry,
                    int* face_entry)
{
  double tmin = -1e300, tmax = 1e300;
  int face = -1;
  for (int a = 0; a < 3; ++a)
  {
    if (std::fabs(d[a]) < 1e-15)
    {
      if (std::fabs(o[a]) > half[a])
        return false;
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
      return false;
  }
  if (tmin <= kNear || face < 0)
    return false;
  *t_entry = tmin;
  *face_entry = face;
  return true;
}

/// Writes the hit at distance t through `face` into pixel u of the row if it is nearer than what is there.
inline void shadeHit(const BoxObstacle& box, const Eigen::Vector3d& o, const Eigen::Vector3d& half, float tint,
                     const Eigen::Vector3d& d, double t, int face, int u, RowView& row)
{
  if (t >= row.z[u])
    return;
  // darker 2 cm bands along the box's edges
  const Eigen::Vector3d p = o + t * d;
  const int axis = face / 2;
  float edge = 1.f;
  for (int a = 0; a < 3; ++a)
    if (a != axis && half[a] - std::fabs(p[a]) < 0.02)
      edge = 0.72f;
  const float k = kFaceShade[face] * edge * tint;
  row.set(u, box.colour.r * k, box.colour.g * k, box.colour.b * k, static_cast<float>(t));
}

/// The u-interval where every edge's signed distance exceeds `thr` on row v (lo > hi: none).
inline void spanAbove(const EdgePoly& ep, double v, double thr, double* lo, double* hi)
{
  *lo = -1e300;
  *hi = 1e300;
  for (int k = 0; k < ep.poly.n; ++k)
  {
    const double a = ep.a[k], rest = ep.b[k] * v + ep.c[k];
    if (std::fabs(a) < 1e-9)
    {
      if (!(rest > thr))  // |a u| < 1e-5 px for any image: below kEdgeEps
      {
        *lo = 1e300;
        return;
      }
      continue;
    }
    const double u = (thr - rest) / a;
    if (a > 0.0)
      *lo = std::max(*lo, u);
    else
      *hi = std::min(*hi, u);
  }
}
}  // namespace

BoxRasterizer::BoxRasterizer(const PinholeCamera& camera) : camera_(camera)
{
  xs_.resize(camera_.width);
  ys_.resize(camera_.height);
  for (int u = 0; u < camera_.width; ++u)
    xs_[u] = (u - camera_.cx) / camera_.fx;
  for (int v = 0; v < camera_.height; ++v)
    ys_[v] = (v - camera_.cy) / camera_.fy;
}

void BoxRasterizer::setPrincipalRow(double cy)
{
  if (cy == camera_.cy)
    return;
  camera_.cy = cy;
  for (int v = 0; v < camera_.height; ++v)
    ys_[v] = (v - camera_.cy) / camera_.fy;
}

BoxRasterizer::Prepared BoxRasterizer::prepare(const BoxObstacle& box, const Eigen::Isometry3d& T) const
{
  const BoxView bv(box, T);
  Prepared p;
  p.box = box;
  p.half = bv.half;
  p.o = bv.o;
  p.Rcb = bv.Rcb;
  p.camera_inside = bv.camera_inside;
  p.tint = 0.92f + 0.16f * hash01(static_cast<std::int64_t>(box.x * 100), static_cast<std::int64_t>(box.y * 100), 5);
  if (bv.camera_inside)
    return p;
  const PixelRect image{ 0, 0, camera_.width - 1, camera_.height - 1 };
  for (int f = 0; f < 6; ++f)
  {
    if (!bv.faces(f))
      continue;
    Face face;
    face.f = f;
    face.poly.build(projectClipped(camera_, bv.corners(f)));
    const Poly& q = face.poly.poly;
    if (q.n < 3)
      continue;
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
    for (int k = 0; k < q.n; ++k)
    {
      umin = std::min(umin, q.p[k].x());
      umax = std::max(umax, q.p[k].x());
      vmin = std::min(vmin, q.p[k].y());
      vmax = std::max(vmax, q.p[k].y());
    }
    if (!(umax >= -1.0 && vmax >= -1.0 && umin <= camera_.width && vmin <= camera_.height))
      continue;  // out of view (or not finite)
    const PixelRect fr{ static_cast<int>(std::floor(std::max(umin, -1.0))) - 1,
                        static_cast<int>(std::floor(std::max(vmin, -1.0))) - 1,
                        static_cast<int>(std::ceil(std::min(umax, camera_.width + 1.0))) + 1,
                        static_cast<int>(std::ceil(std::min(vmax, camera_.height + 1.0))) + 1 };
    p.bounds.unite(fr.intersect(image));
    if (!face.poly.valid)
      continue;  // seen edge-on: its pixels are near an edge of a neighbouring face
    face.v0 = std::max(0, fr.v0);
    face.v1 = std::min(camera_.height - 1, fr.v1);
    const int a = f / 2;
    face.plane = (f % 2 == 0 ? bv.half[a] : -bv.half[a]) - bv.o[a];
    const float k_plain = kFaceShade[f] * 1.f * p.tint, k_edge = kFaceShade[f] * 0.72f * p.tint;
    face.plain = { box.colour.r * k_plain, box.colour.g * k_plain, box.colour.b * k_plain };
    face.banded = { box.colour.r * k_edge, box.colour.g * k_edge, box.colour.b * k_edge };
    p.faces[p.n_faces++] = face;
  }
  return p;
}

void BoxRasterizer::drawRow(const Prepared& p, int v, int cu0, int cu1, RowView row) const
{
  if (p.camera_inside || cu1 < cu0)
    return;
  for (int n = 0; n < p.n_faces; ++n)
  {
    const Face& face = p.faces[n];
    if (v < face.v0 || v > face.v1)
      continue;
    double lo_c, hi_c, lo_i, hi_i;
    spanAbove(face.poly, v, -kEdgeEps, &lo_c, &hi_c);
    if (lo_c > hi_c)
      continue;
    spanAbove(face.poly, v, kEdgeEps, &lo_i, &hi_i);
    const int u0 = std::max(cu0, static_cast<int>(std::ceil(std::max(lo_c, cu0 - 1.0))));
    const int u1 = std::min(cu1, static_cast<int>(std::floor(std::min(hi_c, cu1 + 1.0))));
    // this face's constants: the axis it is normal to and the other two (see shadeHit)
    const int a = face.f / 2, b1 = (a + 1) % 3, b2 = (a + 2) % 3;
    const double o1 = p.o[b1], o2 = p.o[b2], h1 = p.half[b1], h2 = p.half[b2];
    for (int u = u0; u <= u1; ++u)
    {
      const Eigen::Vector3d d = p.Rcb * Eigen::Vector3d(xs_[u], ys_[v], 1.0);
      if (u > lo_i && u < hi_i)
      {
        // inside this face: its plane is where the ray enters (the reference's t of this face)
        const double t = face.plane / d[a];
        if (!(t > kNear) || t >= row.z[u])
          continue;
        // darker 2 cm bands along the box's edges (shadeHit for this face)
        const bool edge = h1 - std::fabs(o1 + t * d[b1]) < 0.02 || h2 - std::fabs(o2 + t * d[b2]) < 0.02;
        const Rgb& col = edge ? face.banded : face.plain;
        row.set(u, col.r, col.g, col.b, static_cast<float>(t));
      }
      else
      {
        double t;
        int hit;
        if (slabHit(p.o, p.half, d, &t, &hit))
          shadeHit(p.box, p.o, p.half, p.tint, d, t, hit, u, row);
      }
    }
  }
}

void BoxRasterizer::draw(const BoxObstacle& box, const Eigen::Isometry3d& T, const PixelRect& clip,
                         RadianceLayer* layer) const
{
  const Prepared p = prepare(box, T);
  const PixelRect r = clip.intersect(p.bounds);
  for (int v = r.v0; v <= r.v1; ++v)
    drawRow(p, v, r.u0, r.u1, layer->row(v));
}

}  // namespace detail
}  // namespace convoy_sim
