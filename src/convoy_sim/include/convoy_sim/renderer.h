// The simulated camera's renderer (ROS-free: Eigen + std). Renders an RGBA frame of the scene of
// render_scene.h through the pinhole camera of render_camera.h straight into a caller's buffer, and
// gives the analytic ground truth of the same frame.
//
//   convoy_sim::Renderer r(camera, scene);            // throws std::invalid_argument on bad input
//   convoy_sim::FrameInput in;                        // camera and plate poses, gain, noise, frame index
//   convoy_sim::PlateGroundTruth gt = r.render(in, msg.data.data(), w, h, msg.step);
//
// Image model, in order: the static scene (room, obstacles; cached while the camera does not move),
// the optional leader body box, the plate and its border (exact pixel coverage of the projected
// quadrilaterals, so area and centroid match the analytic projection; occluded per pixel by anything
// nearer), then value * gain, then additive Gaussian noise (std in grey levels, per channel, from a
// counter-based RNG: deterministic per (scene.noise_seed, frame_index)), rounded and clamped to 0..255.
// Alpha is 255. Not thread-safe (one Renderer per thread); render() allocates nothing after the first frame.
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

/// Timings of the last render() (steady clock), for the benchmark.
struct RenderStats
{
  double static_ms = 0.0;   ///< static scene (0 when the cache was reused)
  double dynamic_ms = 0.0;  ///< body and plate
  double output_ms = 0.0;   ///< gain, noise, write to the buffer
  bool static_cached = false;
};

class Renderer
{
public:
  /// Validates camera and scene (std::invalid_argument naming the field on error).
  Renderer(const PinholeCamera& camera, const Scene& scene);

  /// Renders into `data` (RGBA8, row r at data + r * step). width/height must equal the camera's
  /// and step >= 4 * width; otherwise, or for a null `data`, non-finite poses or a negative
  /// gain/noise, throws std::invalid_argument and writes nothing.
  PlateGroundTruth render(const FrameInput& in, std::uint8_t* data, int width, int height, std::size_t step);

  /// The analytic truth of a frame without rendering it.
  PlateGroundTruth groundTruth(const FrameInput& in) const;

  const PinholeCamera& camera() const { return camera_; }
  const Scene& scene() const { return scene_; }
  const RenderStats& lastStats() const { return stats_; }
  /// Forget the cached static layer (call after editing the scene by hand; not needed otherwise).
  void invalidateCache() { cache_valid_ = false; }

private:
  struct PixelRect  ///< inclusive pixel rectangle; empty when u1 < u0
  {
    int u0 = 0, v0 = 0, u1 = -1, v1 = -1;
    bool empty() const { return u1 < u0 || v1 < v0; }
    void unite(const PixelRect& o);
  };
  void renderStatic(const Eigen::Isometry3d& T_world_camera);
  PixelRect boxRect(const BoxObstacle& box, const Eigen::Isometry3d& T_world_camera) const;
  void renderBox(const BoxObstacle& box, const Eigen::Isometry3d& T_world_camera, const PixelRect& rect, float* rgb,
                 float* depth) const;
  PixelRect plateRect(const Eigen::Isometry3d& T_camera_plate) const;
  void renderPlate(const Eigen::Isometry3d& T_camera_plate, const PixelRect& rect);
  /// work_* inside `dirty`, static_* elsewhere -> gain, noise -> data
  void writeOutput(const FrameInput& in, const PixelRect& dirty, std::uint8_t* data, std::size_t step) const;

  PinholeCamera camera_;
  Scene scene_;
  std::vector<float> static_rgb_, static_depth_;  ///< cached static layer (depth along optical z)
  std::vector<float> work_rgb_, work_depth_;      ///< this frame's moving things, valid inside the dirty rectangle
  Eigen::Isometry3d cached_pose_ = Eigen::Isometry3d::Identity();
  bool cache_valid_ = false;
  RenderStats stats_;
};

/// Coverage helpers (exposed for tests): area of the part of the convex polygon `poly` (px,
/// either orientation) that lies inside the pixel square centred on (u, v).
double pixelCoverage(const std::vector<Eigen::Vector2d>& poly, double u, double v);
/// Signed shoelace area (positive for clockwise-on-screen, i.e. counter-clockwise in (u, v) maths
/// orientation with v down) and area centroid of a simple polygon.
double polygonArea(const std::vector<Eigen::Vector2d>& poly, Eigen::Vector2d* centroid = nullptr);

// -------------------------------------------------------------------------------------------------
// Simple entry point for tests and studies: a plate at a pose relative to the camera.
// -------------------------------------------------------------------------------------------------

/// Builds T_camera_plate for a plate `distance_m` ahead on the optical axis, shifted by
/// (right_m, down_m) in the optical frame, its coloured face towards the camera, then turned by
/// yaw (about its vertical axis z_P; + brings its left edge, image left, towards the camera), then pitch
/// (about y_P; + tilts its top away from the camera) and roll (about x_P), rad: R = R0 Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d plateFacingCamera(double distance_m, double yaw = 0.0, double pitch = 0.0, double roll = 0.0,
                                    double right_m = 0.0, double down_m = 0.0);

struct PlateShot
{
  enum class Background
  {
    Plain,        ///< uniform grey (Backdrop::plain_colour)
    Textured,     ///< the room: tiled floor, walls, no distractors
    Distractors   ///< the room with distractor patches (default 8)
  };
  PinholeCamera camera;
  PlateSpec plate;
  Eigen::Isometry3d T_camera_plate = plateFacingCamera(1.5);
  Background background = Background::Plain;
  int distractors = 8;
  double camera_height_m = 0.3;  ///< the camera stands at (0, 0, h) in the room, looking along world +x
  std::vector<BoxObstacle> obstacles;  ///< in that world frame
  double gain = 1.0;
  double noise_std = 0.0;
  std::uint64_t seed = 1;        ///< noise and distractor seed
  std::uint64_t frame_index = 0;
};

/// An RGBA8 image owned by the caller (step = 4 * width).
struct RgbaImage
{
  int width = 0;
  int height = 0;
  std::size_t step = 0;
  std::vector<std::uint8_t> data;
  const std::uint8_t* pixel(int col, int row) const { return data.data() + row * step + 4 * col; }
};

/// Renders a PlateShot into a new image; `truth` (optional) receives the analytic ground truth.
RgbaImage renderPlateShot(const PlateShot& shot, PlateGroundTruth* truth = nullptr);
/// The camera pose and scene a PlateShot stands for (to render many frames with one Renderer).
void plateShotScene(const PlateShot& shot, Scene* scene, FrameInput* frame);

}  // namespace convoy_sim
