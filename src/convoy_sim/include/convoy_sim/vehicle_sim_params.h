// Parameters of the vehicle_sim nodelet (ROS-free struct; the wrapper reads it from the private
// node handle): one simulated follower's on-board devices, its wheel odometry and its camera.
// Everything about the camera and the scene comes from the scenario file; config/vehicle_sim.yaml
// lists the few plain parameters with units.
#pragma once

#include <convoy_sim/camera_scenario.h>

#include <string>

namespace convoy_sim
{
struct VehicleSimParams
{
  std::string scenario_file;          ///< scenario YAML; empty: the built-in defaults of scenario.h
  std::string vehicle = "follower0";  ///< which follower this is (a scenario follower name)
  std::string realism;  ///< "clean" / "thesis_hardware" replaces the scenario's `realism:`; empty: the scenario's
  std::string target;   ///< the vehicle whose plate the camera tracks; empty: the scenario's `follows`
  std::string state_topic = "/world/state";  ///< convoy_sim/WorldState from the world
  bool camera = true;                        ///< render the camera (false: odometry only)
  std::string odom_topic = "odom";           ///< stage: odom; p2os: pose
  std::string odom_frame;                    ///< default "<vehicle>/odom"
  std::string base_frame;                    ///< default "<vehicle>/base_link"
  std::string camera_frame;                  ///< default "<vehicle>/camera_link"
  std::string optical_frame;                 ///< default "<vehicle>/camera_optical_frame"
  std::string pan_frame;              ///< default "<vehicle>/camera_pan": the pan joint's child (scenario camera.pan)
  std::string world_frame = "world";  ///< frame of base_pose_ground_truth
  bool publish_tf = true;             ///< tf odom -> base_link, static base_link -> camera_link -> optical
  bool render_leader_body = true;     ///< draw the plate carriers' bodies (red Pioneer-sized boxes) under the plates
  CameraSetup setup;                  ///< camera, mount, scene, noise, jitter, lighting (scenario + overrides)
  // Injected faults (closed-loop fault rostests, docs/robustness.md); an empty window [from, to) is none.
  double fault_camera_silent_from_s = 0.0;  ///< sim time from which no image / camera_info is published, s
  double fault_camera_silent_to_s = 0.0;    ///< ... until this sim time, s (each silent frame is reported as
                                            ///< stage `camera_silent` on pipeline_timing: a lock-step world does
                                            ///< not wait for the command of a frame that was never taken)
  double fault_odom_old_from_s = 0.0;       ///< sim time from which odometry is stamped fault_odom_age_s in the past, s
  double fault_odom_old_to_s = 0.0;         ///< ... until this sim time, s
  double fault_odom_age_s = 30.0;           ///< how far in the past, s

  /// True while the camera is silenced at sim time t_s (fault_camera_silent_*).
  bool cameraSilentAt(double t_s) const { return t_s >= fault_camera_silent_from_s && t_s < fault_camera_silent_to_s; }
  /// True while odometry is stamped old at sim time t_s (fault_odom_old_*).
  bool odomOldAt(double t_s) const { return t_s >= fault_odom_old_from_s && t_s < fault_odom_old_to_s; }

  /// Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
  /// Multi-line summary with units for the start-up log.
  std::string describe() const;
};

}  // namespace convoy_sim
