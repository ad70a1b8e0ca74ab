// The target plate and its border drawn into a radiance layer (private to convoy_sim_render):
// exact pixel coverage of the projected quadrilaterals (so the rendered area and centroid are the
// analytic ones), blended over what the layer holds, hidden per pixel by anything nearer.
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
class PlateRasterizer
{
public:
  PlateRasterizer(const PinholeCamera& camera, const PlateSpec& plate);

  /// Pixels the plate (with its border) can cover; empty when it is behind the camera or out of view.
  PixelRect bounds(const Eigen::Isometry3d& T_camera_plate) const;
  /// Draws the plate at T_camera_plate over the pixels of `rect` (from bounds()).
  void draw(const Eigen::Isometry3d& T_camera_plate, const PixelRect& rect, RadianceLayer* layer) const;

private:
  PinholeCamera camera_;
  PlateSpec plate_;
  std::vector<double> xs_, ys_;  ///< (u - cx) / fx per column, (v - cy) / fy per row
};

}  // namespace detail
}  // namespace convoy_sim
