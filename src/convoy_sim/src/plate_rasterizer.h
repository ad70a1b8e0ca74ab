// The target plate and its border drawn into a radiance layer (private to convoy_sim_render):
// exact pixel coverage of the projected quadrilaterals (so the rendered area and centroid are the
// analytic ones), blended over what the layer holds, hidden per pixel by anything nearer.
// With lens distortion (PinholeCamera::distortion) the corners of each quadrilateral are distorted
// and joined by straight edges (docs/sensing.md: the edges' own bending is under 0.1 px for a plate
// at the image's edge); with gloss (PlateSpec::gloss_strength) the lamp's highlight is added.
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
class PlateRasterizer
{
public:
  PlateRasterizer(const PinholeCamera& camera, const PlateSpec& plate);

  /// Pixels the plate (with its border) can cover; empty when it is behind the camera or out of view.
  PixelRect bounds(const Eigen::Isometry3d& T_camera_plate) const;
  /// Draws the plate at T_camera_plate over the pixels of `rect` (from bounds()); the glare of a
  /// glossy plate comes from the lamp at `lamp_in_camera` (optical frame, m).
  void draw(const Eigen::Isometry3d& T_camera_plate, const PixelRect& rect, RadianceLayer* layer,
            const Eigen::Vector3d& lamp_in_camera = Eigen::Vector3d::Zero()) const;

private:
  /// projectClipped() of the corners, then distorted (the ideal projection without distortion).
  Poly project(const std::array<Eigen::Vector3d, 4>& corners) const;

  PinholeCamera camera_;
  PlateSpec plate_;
  std::vector<double> xs_, ys_;  ///< (u - cx) / fx per column, (v - cy) / fy per row
};

}  // namespace detail
}  // namespace convoy_sim
