// Turns a scenario (scenario.h) into what one follower's simulated camera needs: intrinsics,
// mount, the scene (plate, obstacles, room, distractors), noise, jitter and lighting.
// ROS-free (links convoy_sim_render and convoy_sim_scenario); used by the camera_sim nodelet and
// the render_frame tool, so both render the same world from the same file.
#pragma once

#include <convoy_sim/camera_model.h>
#include <convoy_sim/renderer.h>
#include <convoy_sim/scenario.h>

#include <cstdint>
#include <string>
#include <vector>

namespace convoy_sim
{
struct CameraSetup
{
  PinholeCamera camera;  ///< cx, cy < 0 in the scenario mean width / 2, height / 2 (320, 240); with the
                         ///< scenario's lens distortion (sensing.distortion)
  CameraMount mount;
  Scene scene;  ///< room around everything the scenario drives through, its obstacles, distractors
  PlateJitter jitter;
  std::uint64_t jitter_seed = 1;
  double rate_hz = 30.0;
  double noise_std = 2.0;
  /// The fixed lean of every plate on its vehicle (sensing.plate.tilt_*): roll, pitch, yaw, rad,
  /// added to the hand-held jitter.
  Eigen::Vector3d plate_tilt = Eigen::Vector3d::Zero();
  Scenario scenario;  ///< for lightingGain(t) and the sensing profile (scenario.sensing)
};

/// Throws ScenarioError when `follower` is not one of the scenario's followers (an empty name
/// means the first follower).
CameraSetup cameraSetupFromScenario(const Scenario& scenario, const std::string& follower);

/// The frame the camera of `setup` sees from a vehicle at `self` (true pose) at time t_s: the tracked
/// plate on `target` (nullptr: no plate), the plates of `others` (vehicles in view but not tracked),
/// with their bodies when `bodies`; the scenario's lighting and jitter at t_s; noise of frame `index`.
FrameInput frameInput(const CameraSetup& setup, const PlanarPose& self, const PlanarPose* target,
                      const std::vector<PlanarPose>& others, double t_s, std::uint64_t index, bool bodies);

/// Room walls: the bounding box of the leader's path, the vehicles' starts and the obstacles,
/// grown by `margin_m` on every side.
void fitRoom(const Scenario& scenario, double margin_m, Backdrop* room);

}  // namespace convoy_sim
