// Scenario description of a simulated convoy run (docs/scenarios.md documents the YAML).
// ROS-free: yaml-cpp + Eigen/std only. Shared by the world, the bases, the camera and the recorder,
// so everything in one run reads the same file the same way.
//
// Keys of the YAML are fixed (other tools rely on them): extend, never rename.
// loadScenario() rejects unknown keys and invalid values with a ScenarioError whose message
// names the key path (e.g. "leader.path[2].radius: must be > 0, got -1").
#pragma once

#include <convoy_common/pose2d.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace convoy_sim
{
/// A planar pose in the world frame: m, m, rad (yaw from world x, CCW).
using Pose2D = convoy_common::Pose2D;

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
  double width_m = 0.09;                   ///< inner (target-coloured) plate, horizontal side, m
  double height_m = 0.06;                  ///< inner plate, vertical side L, m (gamma / f = 50.067 / 835.235)
  double border_m = 0.015;                 ///< width of the border of a distinct hue around the plate, m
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
  /// > 0: the reference's speed ramps (starts and stops), m/s^2, instead of the world's leader_accel_mps2
  /// (a dead stop: a large value; the leader base is kinematic). 0: the world's.
  double accel_mps2 = 0.0;
  Target target;
};

/// Encoder errors of a simulated base, so odometry drifts from ground truth (thesis Fig 2.4).
struct OdometryErrors
{
  double wheel_radius_error_right =
      0.0;                               ///< relative error of the right wheel radius the odometry assumes (0.01 = 1 %)
  double wheel_radius_error_left = 0.0;  ///< relative error of the left wheel radius
  double slip_noise = 0.0;               ///< std of the per-step relative wheel-travel noise (slip), unitless
};

struct Follower
{
  std::string name;  ///< namespace; default "follower<i>"
  Pose2D start{ 0.0, 0.0, 0.0 };
  double follow_distance_m = 1.0;  ///< this follower's planner follow distance
  double forget_distance_m = 0.5;  ///< this follower's planner forget distance
  double time_headway_s =
      0.0;  ///< > 0: the planner's time-headway spacing (gap = follow distance + this * own speed), s;
            ///< 0: constant distance. The gap error is measured against the same policy
  std::string controller = "";     ///< control law name; empty: the controller's default
  std::string follows = "leader";  ///< the vehicle whose plate this follower's camera tracks: "leader" or an
                                   ///< earlier follower's name (a convoy)
  OdometryErrors odometry;
};

/// The camera's pan joint (docs/pan.md): camera_link turns about the mount's vertical axis, Canon
/// VC-C4 figures by default. Off by default: the camera is fixed, looking along body x.
struct CameraPan
{
  bool enabled = false;
  double limit_deg = 98.0;     ///< deg: the pan stays within +-limit_deg of body x (VC-C4 +-98)
  double max_rate_dps = 90.0;  ///< deg/s: the slew rate (VC-C4 up to 90)
};

/// Camera mounted on each follower (body frame: x forward, y left, z up; optical axis along body x).
struct Camera
{
  int width = 640;
  int height = 480;
  double rate_hz = 30.0;
  double fx = 835.235;
  double fy = 835.235;
  double cx = -1.0;        ///< px; < 0 means width / 2 (the image centre, OpenCV pixel-centre convention)
  double cy = -1.0;        ///< px; < 0 means height / 2
  double noise_std = 2.0;  ///< std of additive Gaussian sensor noise (read noise at gain 1), grey levels 0..255;
                           ///< the default is the profile's (cameraProfile)
  double mount_x = 0.1;    ///< m, in base_link
  double mount_y = 0.0;
  double mount_z = 0.3;
  CameraPan pan;  ///< `camera: {pan: {...}}`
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
  double yaw_deg = 0.0;   ///< extra yaw wander about the plate's vertical axis
  double period_s = 4.0;  ///< main period of the wander
};

/// The rendered background behind the scene.
struct Background
{
  bool texture = true;  ///< textured ground and walls (else flat grey)
  int distractors = 6;  ///< coloured patches on the walls, some in the target's hue family
};

/// Mount vibration (docs/sensing.md): roll, pitch, yaw and height of the camera relative to the body
/// wander as band-limited noise (a sum of sinusoids with frequencies spread over [band_low_hz,
/// band_high_hz] and phases fixed by the seed) whose standard deviation is the idle value (the pan-tilt
/// unit's hold jitter, the robot standing with its motors on) plus the per-m/s value times the
/// vehicle's speed (driving).
struct Vibration
{
  double idle_roll_deg = 0.0;      ///< std of the roll at rest, deg
  double idle_pitch_deg = 0.0;     ///< std of the pitch at rest, deg
  double idle_yaw_deg = 0.0;       ///< std of the yaw (pan) at rest, deg
  double idle_height_m = 0.0;      ///< std of the height at rest, m
  double roll_deg_per_mps = 0.0;   ///< std of the roll per m/s of speed, deg / (m/s)
  double pitch_deg_per_mps = 0.0;  ///< std of the pitch per m/s, deg / (m/s)
  double yaw_deg_per_mps = 0.0;    ///< std of the yaw per m/s, deg / (m/s)
  double height_m_per_mps = 0.0;   ///< std of the height per m/s, m / (m/s)
  double band_low_hz = 3.0;        ///< lowest frequency of the vibration, Hz
  double band_high_hz = 12.0;      ///< highest frequency, Hz
  bool any() const
  {
    return roll_deg_per_mps != 0.0 || pitch_deg_per_mps != 0.0 || yaw_deg_per_mps != 0.0 || height_m_per_mps != 0.0 ||
           idle_roll_deg != 0.0 || idle_pitch_deg != 0.0 || idle_yaw_deg != 0.0 || idle_height_m != 0.0;
  }
};

/// The camera's auto-exposure (docs/sensing.md): after every frame its gain moves towards holding the
/// metered mean level at target_level, with a first-order response of time_constant_s.
struct AutoExposure
{
  double target_level = 0.0;     ///< grey level (0..255) the metered mean is held at; 0: off (gain 1)
  double time_constant_s = 0.5;  ///< s, > 0
  double min_gain = 0.25;        ///< > 0
  double max_gain = 4.0;         ///< >= min_gain
};

/// White balance (docs/sensing.md): a fixed colour cast (red and blue gains relative to green), and an
/// optional automatic white balance that moves the gains towards a grey-world mean.
struct WhiteBalance
{
  double red_gain = 1.0;             ///< > 0
  double blue_gain = 1.0;            ///< > 0
  double awb_time_constant_s = 0.0;  ///< s; 0: no automatic white balance (the cast stays)
};

/// Lens distortion, plumb_bob (OpenCV / sensor_msgs CameraInfo D), unitless.
struct Distortion
{
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
};

/// The plate's own imperfections (docs/sensing.md).
struct PlateImperfection
{
  double tilt_pitch_deg = 0.0;  ///< the plate's mount leans back by this (top away from the follower), deg
  double tilt_roll_deg = 0.0;   ///< ... and is turned in its plane by this, deg
  double glare_strength =
      0.0;  ///< grey levels of the lamp's highlight at its peak, the lamp glare_distance_m away; 0: matte
  double glare_exponent = 20.0;   ///< Blinn-Phong exponent of the gloss (larger: smaller, sharper highlight)
  double glare_distance_m = 2.5;  ///< lamp distance of glare_strength; the highlight falls as 1 / distance^2, m
  double lamp_x = 0.75, lamp_y = 0.0, lamp_z = 2.5;  ///< the lamp in the world, m
};

/// Everything that makes the simulated camera as imperfect as a real one (docs/sensing.md). Every
/// default (the `clean` profile) is the ideal camera; `realism: thesis_hardware` sets other defaults
/// (sensingProfile), and the scenario's `sensing:` keys override those one by one.
struct Sensing
{
  double exposure_s = 0.0;  ///< motion blur: the image integrates the scene over this, s
  Vibration vibration;
  double latency_s = 0.0;       ///< exposure middle -> image stamp (the driver stamps at receipt), s
  double stamp_jitter_s = 0.0;  ///< that delay varies by up to +- this per frame (uniform), s
  Distortion distortion;
  double shot_noise = 0.0;  ///< DN per photo-electron at gain 1 (shot-noise variance = gain shot_noise S)
  AutoExposure auto_exposure;
  WhiteBalance white_balance;
  double defocus_px = 0.0;           ///< Gaussian sigma of the optics' blur, px
  double analog_bandwidth_px = 0.0;  ///< Gaussian sigma of the horizontal low-pass after the noise, px
  int jpeg_quality = 0;              ///< 1..100: every frame JPEG-compressed; 0: none
  PlateImperfection plate;
};

/// The named profiles of `realism:` (docs/sensing.md).
enum class Realism
{
  Clean,          ///< the ideal camera (every Sensing default; camera.noise_std 2)
  ThesisHardware  ///< calibrated to the thesis's breadcrumb scatter (Sec 4.2: ~1.7 cm; Fig 3.10: 2.5 cm)
};
/// "clean" / "thesis_hardware"; throws ScenarioError for another name.
Realism parseRealism(const std::string& name, const std::string& key = "realism");
std::string realismName(Realism r);
/// The defaults a profile gives the `sensing:` keys (the one place the thesis_hardware numbers live).
Sensing sensingProfile(Realism r);
/// The camera a profile gives a scenario without `camera:` keys (the same for both profiles today: the
/// read noise is camera.noise_std either way, docs/sensing.md).
Camera cameraProfile(Realism r);
/// The effects of the sensing profiles one by one, in the order of docs/sensing.md's table:
/// motion_blur, mount_jitter (the idle part of the vibration), vibration (its driving part), latency,
/// distortion, sensor_noise (shot noise and the profile's read noise),
/// auto_exposure, white_balance, defocus, analog_bandwidth, jpeg, plate_tilt, glare.
const std::vector<std::string>& sensingEffects();
/// JPEG quality of the `jpeg` effect when the profile leaves compression off (it is optional).
constexpr int kOptionalJpegQuality = 75;

/// The profile of a scenario file that does not name one (top-level `realism:`): the camera as imperfect
/// as the thesis's hardware (issue 12; docs/sensing.md has the side-by-side runs). A Scenario built in
/// code starts from the clean camera (its members below) until a profile is applied.
constexpr Realism kDefaultRealism = Realism::ThesisHardware;

/// Default of Scenario::pipeline_latency_s: the median image stamp -> command at the base measured
/// in the free-running simulation on the 2-core reference machine (docs/simulation.md "Lock-step").
constexpr double kDefaultPipelineLatencyS = 0.07;  // 69.9 ms median, p10 68 ms, p90 72 ms (circle_fast, 2026-12-15)

struct Scenario
{
  std::string name;
  double duration_s = 60.0;
  /// sim time / wall time: in lock-step a cap, free-running the pace; +infinity = "max" (lock-step only)
  double rate_factor = 1.0;
  bool lockstep = true;  ///< sim time waits for every follower's command of each camera frame
  /// image stamp -> command at the wheels in lock-step, s (docs/simulation.md: measured free-running)
  double pipeline_latency_s = kDefaultPipelineLatencyS;
  int seed = 1;
  Leader leader;
  std::vector<Follower> followers;
  Camera camera = cameraProfile(Realism::Clean);
  std::vector<LightingKey> lighting;
  std::vector<Obstacle> obstacles;
  TargetJitter target_jitter;
  Background background;
  Realism realism =
      Realism::Clean;  ///< the camera's profile (top-level `realism:`; a file without it: kDefaultRealism)
  Sensing sensing = sensingProfile(Realism::Clean);  ///< the camera's imperfections (`sensing:`)

  /// Brightness gain at sim time t (piecewise linear over `lighting`; 1 when empty).
  double lightingGain(double t_s) const;
};

/// Makes `s`'s camera the clean one but for `effect` (a name of sensingEffects()), which gets
/// `profile`'s values. Throws ScenarioError naming the effect when it is unknown.
void keepOnlyEffect(Scenario* s, Realism profile, const std::string& effect);

/// Thrown by loadScenario / parseScenario; what() names the key and the problem.
class ScenarioError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Reads and validates a scenario file. Throws ScenarioError. A non-empty `realism_override`
/// ("clean" / "thesis_hardware") replaces the file's `realism:` before anything is read (the
/// scenario's own `sensing:` keys still apply on top of that profile).
Scenario loadScenario(const std::string& path, const std::string& realism_override = "");
/// Same, from YAML text (for tests).
Scenario parseScenario(const std::string& yaml_text, const std::string& realism_override = "");

}  // namespace convoy_sim
