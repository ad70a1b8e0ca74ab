// Boxes (obstacles, vehicle bodies) drawn into radiance rows with depth test (private to
// convoy_sim_render). Each face turned towards the camera is projected (clipped to the near plane)
// and filled row by row over its span; a pixel whose centre is within kEdgeEps of a face edge is
// decided by the reference renderer's ray/slab test instead, so the pixels drawn, their depth and
// their colour are those of the reference (which tests every pixel of the box's bounding rectangle
// with six divisions).
#pragma once

#include <convoy_sim/render_camera.h>
#include <convoy_sim/render_scene.h>

#include "convex_polygon.h"
#include "radiance_layer.h"

#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace convoy_sim
{
namespace detail
{
class BoxRasterizer
{
public:
  explicit BoxRasterizer(const PinholeCamera& camera);

  /// One face of a box turned towards the camera, projected.
  struct Face
  {
    int f = 0;            ///< 0..5: +x -x +y -y +z -z
    EdgePoly poly;        ///< its image (px), clipped to the near plane
    int v0 = 0, v1 = -1;  ///< rows it may cover
    double plane = 0.0;   ///< (+-half - o) along its axis: the ray's t is plane / d[axis]
    Rgb plain, banded;    ///< its colour away from and on the 2 cm edge bands
  };
  /// A box seen from a camera pose: what drawRow() needs, computed once per frame.
  struct Prepared
  {
    BoxObstacle box;
    Eigen::Vector3d half, o;  ///< half sizes; the camera in the box frame
    Eigen::Matrix3d Rcb;      ///< optical-frame direction -> box frame
    float tint = 1.f;
    bool camera_inside = false;
    std::array<Face, 3> faces;  ///< at most three faces of a box are turned towards a camera outside it
    int n_faces = 0;
    PixelRect bounds;  ///< pixels it can cover (empty: none)
  };
  Prepared prepare(const BoxObstacle& box, const Eigen::Isometry3d& T_world_camera) const;
  /// Moves the principal point's row (px), as RoomRasterizer::setPrincipalRow.
  void setPrincipalRow(double cy);

  /// Pixels the box can cover seen from T_world_camera (empty when the camera is inside it or it
  /// is out of view).
  PixelRect bounds(const BoxObstacle& box, const Eigen::Isometry3d& T_world_camera) const
  {
    return prepare(box, T_world_camera).bounds;
  }
  /// Draws row v of the box into `row`, columns u0..u1, where it is nearer than the row's depth.
  void drawRow(const Prepared& box, int v, int u0, int u1, RowView row) const;
  /// Draws the box into `layer` where it is nearer than the layer's depth, inside `clip`.
  void draw(const BoxObstacle& box, const Eigen::Isometry3d& T_world_camera, const PixelRect& clip,
            RadianceLayer* layer) const;

private:
  PinholeCamera camera_;
  std::vector<double> xs_, ys_;  ///< (u - cx) / fx per column, (v - cy) / fy per row
};

}  // namespace detail
}  // namespace convoy_sim
