#include <convoy_sim/render_types.h>

#include "convex_polygon.h"

#include <cmath>

namespace convoy_sim
{
PlateGroundTruth plateGroundTruth(const PinholeCamera& camera, const PlateSpec& ps, const FrameInput& in)
{
  PlateGroundTruth gt;
  gt.present = in.plate_present;
  if (!in.plate_present)
    return gt;
  gt.T_camera_plate = in.T_world_camera.inverse(Eigen::Isometry) * in.T_world_plate;
  const auto inner = detail::plateCorners(gt.T_camera_plate, 0.5 * ps.width_m, 0.5 * ps.height_m);
  const auto outer = detail::plateCorners(gt.T_camera_plate, 0.5 * ps.width_m + ps.border_m,
                                          0.5 * ps.height_m + ps.border_m);
  const Eigen::Vector3d p0 = gt.T_camera_plate.translation();
  const Eigen::Vector3d n = gt.T_camera_plate.linear().col(0);
  gt.front_facing = n.dot(p0) > 0.0;
  gt.in_front = true;
  for (const auto& c : outer)
    gt.in_front = gt.in_front && c.z() > detail::kNear;
  if (!gt.in_front)
    return gt;
  gt.inside_image = true;
  for (int i = 0; i < 4; ++i)
  {
    // as drawn: distorted corners (docs/sensing.md), the pinhole projection without distortion
    gt.inner_corners_px[i] = detail::distortClamped(camera, camera.project(inner[i]));
    gt.outer_corners_px[i] = detail::distortClamped(camera, camera.project(outer[i]));
    const Eigen::Vector2d& o = gt.outer_corners_px[i];
    gt.inside_image = gt.inside_image && o.x() >= -0.5 && o.x() <= camera.width - 0.5 && o.y() >= -0.5 &&
                      o.y() <= camera.height - 0.5;
  }
  // shoelace area and centroid of the inner quadrilateral (polygonArea without a vector: no allocation)
  double a2 = 0.0, cx = 0.0, cy = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    const Eigen::Vector2d& p0 = gt.inner_corners_px[i];
    const Eigen::Vector2d& p1 = gt.inner_corners_px[(i + 1) % 4];
    const double cr = p0.x() * p1.y() - p1.x() * p0.y();
    a2 += cr;
    cx += (p0.x() + p1.x()) * cr;
    cy += (p0.y() + p1.y()) * cr;
  }
  gt.inner_centroid_px = std::fabs(a2) > 0.0 ? Eigen::Vector2d(cx / (3.0 * a2), cy / (3.0 * a2))
                                             : Eigen::Vector2d(0, 0);
  gt.inner_area_px = std::fabs(0.5 * a2);
  gt.centre_px = detail::distortClamped(camera, camera.project(p0));
  return gt;
}

}  // namespace convoy_sim
