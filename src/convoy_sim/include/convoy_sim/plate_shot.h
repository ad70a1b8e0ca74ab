// The simple entry point for tests and studies: one plate at a pose relative to the camera, in a
// small room (ROS-free: Eigen + std). Included by renderer.h.
#pragma once

#include <convoy_sim/render_camera.h>
#include <convoy_sim/render_scene.h>
#include <convoy_sim/render_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace convoy_sim
{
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
    Plain,       ///< uniform grey (Backdrop::plain_colour)
    Textured,    ///< the room: tiled floor, walls, no distractors
    Distractors  ///< the room with distractor patches (default 8)
  };
  PinholeCamera camera;
  PlateSpec plate;
  Eigen::Isometry3d T_camera_plate = plateFacingCamera(1.5);
  Background background = Background::Plain;
  int distractors = 8;
  double camera_height_m = 0.3;        ///< the camera stands at (0, 0, h) in the room, looking along world +x
  std::vector<BoxObstacle> obstacles;  ///< in that world frame
  double gain = 1.0;
  double noise_std = 0.0;
  std::uint64_t seed = 1;  ///< noise and distractor seed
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

/// Renders a PlateShot into a new image (with Renderer); `truth` (optional) receives the analytic ground truth.
RgbaImage renderPlateShot(const PlateShot& shot, PlateGroundTruth* truth = nullptr);
/// The camera pose and scene a PlateShot stands for (to render many frames with one Renderer).
void plateShotScene(const PlateShot& shot, Scene* scene, FrameInput* frame);

}  // namespace convoy_sim
