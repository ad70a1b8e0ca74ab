// Parameters of the camera_sim nodelet (ROS-free struct; the wrapper reads it from the private
// node handle). Everything about the camera and the scene comes from the scenario file; the plain
// parameters below override single values (config/camera_sim.yaml lists them with units).
#pragma once

#include <convoy_sim/camera_scenario.h>

#include <string>
#include <vector>

namespace convoy_sim
{
struct CameraSimParams
{
  std::string scenario_file;   ///< scenario YAML; empty: the built-in defaults of scenario.h
  std::string follower = "follower0";  ///< whose camera this is (a scenario follower name)
  std::string follower_truth_topic = "base_pose_ground_truth";           ///< Odometry in world, this follower
  std::string leader_truth_topic = "/leader/base_pose_ground_truth";     ///< Odometry in world, the plate carrier
  /// Odometry (world) of other vehicles to draw (body, mast, plate) but not track: in a convoy,
  /// the vehicles ahead of the tracked one and behind this one. Empty by default.
  std::vector<std::string> other_vehicle_topics;
  std::string base_frame;      ///< default "<follower>/base_link"
  std::string camera_frame;    ///< default "<follower>/camera_link"
  std::string optical_frame;   ///< default "<follower>/camera_optical_frame"
  bool publish_tf = true;      ///< static base_link -> camera_link -> camera_optical_frame
  bool render_leader_body = true;  ///< draw the plate carrier's body (a red Pioneer-sized box) under the plate
  double max_extrapolation_s = 0.5;  ///< s: poses older than this at the image stamp are held, not extrapolated
  double pose_timeout_s = 2.0;       ///< s: a leader pose older than this is dropped (no plate rendered)
  CameraSetup setup;           ///< camera, mount, scene, noise, rate, jitter, lighting (scenario + overrides)

  /// Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
  /// Multi-line summary with units for the start-up log.
  std::string describe() const;
};

}  // namespace convoy_sim
