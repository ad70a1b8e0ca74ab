// The render benchmark of render_frame (--bench N): the reference renderer (the first
// implementation) and the renderer in use, on the same frames in one process, side by side.
#pragma once

#include <convoy_sim/camera_model.h>
#include <convoy_sim/render_camera.h>
#include <convoy_sim/render_scene.h>
#include <convoy_sim/render_types.h>

#include <string>

namespace convoy_sim
{
struct RenderBenchSetup
{
  std::string title;  ///< scenario and follower, for the header line
  PinholeCamera camera;
  CameraMount mount;
  Scene scene;
  FrameInput frame;     ///< the first frame; the benchmark moves the follower or the plate from it
  PlanarPose follower;  ///< the follower's pose in that frame
  double rate_hz = 30.0;
  int frames = 200;  ///< per case
};

/// Renders `frames` frames with the follower moving (0.3 m/s, 0.2 rad/s: the static scene is redrawn
/// every frame) and `frames` with it standing still while the plate moves (the static layer is
/// cached), each frame with both renderers in turn (alternating which goes first), timing each with
/// the thread's CPU clock and comparing their images byte for byte. Prints the table; returns 0, or
/// 1 when the images differ.
int runRenderBench(const RenderBenchSetup& setup);

}  // namespace convoy_sim
