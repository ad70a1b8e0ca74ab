// Exact pixel coverage of polygons (ROS-free: Eigen + std), exposed for tests: the renderers
// anti-alias the plate with the same computation.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace convoy_sim
{
/// Area of the part of the convex polygon `poly` (px, either orientation, at most 12 vertices)
/// that lies inside the pixel square centred on (u, v).
double pixelCoverage(const std::vector<Eigen::Vector2d>& poly, double u, double v);
/// Signed shoelace area (positive for clockwise-on-screen, i.e. counter-clockwise in (u, v) maths
/// orientation with v down) and area centroid of a simple polygon.
double polygonArea(const std::vector<Eigen::Vector2d>& poly, Eigen::Vector2d* centroid = nullptr);

}  // namespace convoy_sim
