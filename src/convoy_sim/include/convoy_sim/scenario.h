// Scenario description of a simulated convoy run (docs/scenarios.md documents the YAML).
// ROS-free: yaml-cpp + Eigen/std only. Shared by the world, the bases, the camera and the recorder,
// so everything in one run reads the same file the same way.
//
// Keys of the YAML are fixed (other tools rely on them): extend, never rename.
// loadScenario() rejects unknown keys and invalid values with a ScenarioError whose message
// names the key path (e.g. "leader.path[2].radius: must be > 0, got -1").
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace convoy_sim
{
/// A planar pose in the world frame: m, m, rad (yaw from world x, CCW).
struct Pose2D
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// One primitive of the leader's path, driven in order.
struct PathSegment
{
  enum class Kind
  {
    Straight,  ///< drive `length_m` straight at `speed_mps` (negative length: reverse)
    Arc,       ///< turn by `angle_rad` (+ left, CCW) on a circle of `radius_m` at `speed_mps`
    Stop       ///< stand still for `duration_s`
  };
  Kind kind = Kind::Stop;
  double length_m = 0.0;    ///< Straight: m
  double angle_rad = 0.0;   ///< Arc: rad, + turns left
  double radius_m = 0.0;    ///< Arc: m, > 0
  double speed_mps = 0.0;   ///< Straight / Arc: m/s, > 0
  double duration_s = 0.0;  ///< Stop: s, >= 0
};

/// The coloured plate the leader carries, facing backwards, centred on the leader's origin at
/// the follower camera's height (thesis Sec 3.1, Fig 3.3a). Colours are sRGB 0..255.
struct Target
{
  double width_m = 0.09;    ///< inner (target-coloured) plate, horizontal side, m
  double height_m = 0.06;   ///< inner plate, vertical side L, m (gamma / f = 50.067 / 835.235)
  double border_m = 0.015;  ///< width of the border of a distinct hue around the plate, m
  int colour[3] = { 230, 40, 140 };        ///< target colour (magenta-pink)
  int border_colour[3] = { 30, 170, 60 };  ///< border colour (green), a distinctly different hue
};

struct Leader
{
  Pose2D start{ 1.5, 0.0, 0.0 };
  /// "path": driven along `path` by the world; "cmd_vel": the leader's base obeys its own
  /// cmd_vel topic (teleop or another planner) and `path` must be empty.
  std::string mode = "path";
  std::vector<PathSegment> path;
  Target target;
};

/// Encoder errors of a simulated base, so odometry drifts from ground truth (thesis Fig 2.4).
struct OdometryErrors
{
  double wheel_radius_error_right = 0.0;  ///< relative error of the right wheel radius the odometry assumes (0.01 = 1 %)
  double wheel_radius_error_left = 0.0;   ///< relative error of the left wheel radius
  double slip_noise = 0.0;                ///< std of the per-step relative wheel-travel noise (slip), unitless
};

struct Follower
{
  std::string name;               ///< namespace; default "follower<i>"
  Pose2D start{ 0.0, 0.0, 0.0 };
  double follow_distance_m = 1.0; ///< this follower's planner follow distance
  double forget_distance_m = 0.5; ///< this follower's planner forget distance
  std::string controller = "";    ///< control law name; empty: the controller's default
  std::string follows = "leader"; ///< the vehicle whose plate this follower's camera tracks: "leader" or an
                                  ///< earlier follower's name (a convoy)
  OdometryErrors odometry;
};

/// Camera mounted on each follower (body frame: x forward, y left, z up; optical axis along body x).
struct Camera
{
  int width = 640;
  int height = 480;
  double rate_hz = 30.0;
  double fx = 835.235;
  double fy = 835.235;
  double cx = -1.0;          ///< px; < 0 means width / 2 (the image centre, OpenCV pixel-centre convention)
  double cy = -1.0;          ///< px; < 0 means height / 2
  double noise_std = 2.0;    ///< std of additive Gaussian sensor noise, grey levels 0..255
  double mount_x = 0.1;      ///< m, in base_link
  double mount_y = 0.0;
  double mount_z = 0.3;
};

/// Piecewise-linear brightness gain over sim time (constant before the first and after the last key).
struct LightingKey
{
  double t_s = 0.0;
  double gain = 1.0;
};

/// An axis-aligned-in-its-own-frame box standing on the ground (centre x, y in world), occludes the camera.
struct Obstacle
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double size_x = 1.0;
  double size_y = 1.0;
  double height = 1.0;
};

/// Hand-held target: roll and pitch of the plate wander within these amplitudes (deg).
struct TargetJitter
{
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;     ///< extra yaw wander about the plate's vertical axis
  double period_s = 4.0;    ///< main period of the wander
};

/// The rendered background behind the scene.
struct Background
{
  bool texture = true;      ///< textured ground and walls (else flat grey)
  int distractors = 6;      ///< coloured patches on the walls, some in the target's hue family
};

/// Default of Scenario::pipeline_latency_s: the median image stamp -> command at the base measured
/// in the free-running simulation on the 2-core reference machine (docs/simulation.md "Lock-step").
constexpr double kDefaultPipelineLatencyS = 0.05;

struct Scenario
{
  std::string name;
  double duration_s = 60.0;
  /// sim time / wall time: in lock-step a cap, free-running the pace; +infinity = "max" (lock-step only)
  double rate_factor = 1.0;
  bool lockstep = true;       ///< sim time waits for every follower's command of each camera frame
  /// image stamp -> command at the wheels in lock-step, s (docs/simulation.md: measured free-running)
  double pipeline_latency_s = kDefaultPipelineLatencyS;
  int seed = 1;
  Leader leader;
  std::vector<Follower> followers;
  Camera camera;
  std::vector<LightingKey> lighting;
  std::vector<Obstacle> obstacles;
  TargetJitter target_jitter;
  Background background;

  /// Brightness gain at sim time t (piecewise linear over `lighting`; 1 when empty).
  double lightingGain(double t_s) const;
};

/// Thrown by loadScenario / parseScenario; what() names the key and the problem.
class ScenarioError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Reads and validates a scenario file. Throws ScenarioError.
Scenario loadScenario(const std::string& path);
/// Same, from YAML text (for tests).
Scenario parseScenario(const std::string& yaml_text);

}  // namespace convoy_sim
