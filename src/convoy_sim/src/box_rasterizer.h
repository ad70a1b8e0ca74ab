// Boxes (obstacles, vehicle bodies) drawn into a radiance layer with depth test (private to
// convoy_sim_render). Each face turned towards the camera is projected (clipped to the near plane)
// and filled row by row over its span; a pixel whose centre is within kEdgeEps of a face edge is
// decided by the reference renderer's ray/slab test instead, so the pixels drawn, their depth and
// their colour are those of the reference (which tests every pixel of the box's bounding rectangle
// with six divisions).
#pragma once

#include <convoy_sim/render_camera.h>
#include <convoy_sim/render_scene.h>

#include "radiance_layer.h"

#include <Eigen/Geometry>
#include <vector>

namespace convoy_sim
{
namespace detail
{
class BoxRasterizer
{
public:
  explicit BoxRasterizer(const PinholeCamera& camera);

  /// Pixels the box can cover seen from T_world_camera (empty when the camera is inside it or it
  /// is out of view).
  PixelRect bounds(const BoxObstacle& box, const Eigen::Isometry3d& T_world_camera) const;
  /// Draws the box into `layer` where it is nearer than the layer's depth, inside `clip`.
  void draw(const BoxObstacle& box, const Eigen::Isometry3d& T_world_camera, const PixelRect& clip,
            RadianceLayer* layer) const;

private:
  PinholeCamera camera_;
  std::vector<double> xs_, ys_;  ///< (u - cx) / fx per column, (v - cy) / fy per row
};

}  // namespace detail
}  // namespace convoy_sim
