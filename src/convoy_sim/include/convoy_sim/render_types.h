// What goes into one rendered frame and what comes out of it, shared by every renderer
// (renderer.h, reference_renderer.h). ROS-free: Eigen + std.
#pragma once

#include <convoy_sim/render_camera.h>
#include <convoy_sim/render_scene.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace convoy_sim
{
/// One frame to render.
struct FrameInput
{
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  ///< optical frame in the world
  bool plate_present = true;                                          ///< false: no plate in the scene
  Eigen::Isometry3d T_world_plate = Eigen::Isometry3d::Identity();   ///< plate frame P in the world
  /// Boxes that move with the vehicle carrying the plate (its body, the plate's mast; see
  /// leaderBody()); rendered every frame, occluding like obstacles. Empty: the plate floats.
  std::vector<BoxObstacle> vehicle_boxes;
  /// Plates of other vehicles in view (a convoy: the vehicles ahead of the one tracked), same
  /// PlateSpec, drawn exactly like the main plate and occluded the same way; no ground truth.
  std::vector<Eigen::Isometry3d> other_plates_in_world;
  double gain = 1.0;             ///< lighting gain, multiplies the image (>= 0)
  double noise_std = 0.0;        ///< Gaussian sensor noise std, grey levels (>= 0)
  std::uint64_t frame_index = 0; ///< selects the noise of this frame
};

/// Analytic truth of the plate in one frame (nothing here is measured from the image).
struct PlateGroundTruth
{
  bool present = false;       ///< the frame had a plate
  bool in_front = false;      ///< every outer corner is in front of the camera (z > 1 mm)
  bool front_facing = false;  ///< the camera sees the coloured face (not the back)
  bool inside_image = false;  ///< every outer corner projects inside [-0.5, w-0.5] x [-0.5, h-0.5]
  /// Inner plate corners (px) in the order top-left, top-right, bottom-right, bottom-left as seen
  /// from the front: P-frame (0, +w/2, +h/2), (0, -w/2, +h/2), (0, -w/2, -h/2), (0, +w/2, -h/2).
  /// Valid when in_front.
  std::array<Eigen::Vector2d, 4> inner_corners_px;
  std::array<Eigen::Vector2d, 4> outer_corners_px;  ///< same for the outer edge of the border
  double inner_area_px = 0.0;              ///< area of the projected inner quadrilateral, px^2 (whole, not clipped to the image)
  Eigen::Vector2d inner_centroid_px{ 0, 0 };  ///< its area centroid (what a region tracker measures)
  Eigen::Vector2d centre_px{ 0, 0 };       ///< projection of the plate centre (differs slightly in perspective)
  Eigen::Isometry3d T_camera_plate = Eigen::Isometry3d::Identity();  ///< plate frame in the optical frame
};

/// Timings of the last render(): CPU time of the calling thread, ms, for the benchmark.
struct RenderStats
{
  /// Static scene (the copy out of the cache when it was reused). While the camera moves, Renderer
  /// sends each static row to the sensor as it is drawn, so this includes the output of the pixels
  /// outside the moving things' rectangle.
  double static_ms = 0.0;
  double dynamic_ms = 0.0;  ///< body and plate
  double output_ms = 0.0;   ///< gain, noise, write to the buffer (of what static_ms does not include)
  bool static_cached = false;
};

/// The analytic truth of the plate of `in` seen through `camera` (what Renderer::groundTruth gives).
PlateGroundTruth plateGroundTruth(const PinholeCamera& camera, const PlateSpec& plate, const FrameInput& in);

/// The checks every renderer's render() makes before it writes anything: throws
/// std::invalid_argument for a null `data`, a size other than the camera's, step < 4 * width,
/// non-finite poses, a negative or non-finite gain or noise, or an invalid vehicle box.
void checkFrameArguments(const PinholeCamera& camera, const FrameInput& in, const std::uint8_t* data, int width,
                         int height, std::size_t step);

}  // namespace convoy_sim
