// gtests of the scenario parser: good files parse to the right values; every bad case gives one
// ScenarioError that names the key path.
#include <gtest/gtest.h>

#include <dirent.h>

#include <cmath>
#include <string>
#include <vector>

#include "convoy_sim/scenario.h"

using convoy_sim::PathSegment;
using convoy_sim::Scenario;
using convoy_sim::ScenarioError;

namespace
{
constexpr double kTol = 1e-12;

// The issue's example, verbatim (other tools rely on this format).
const char* const kIssueExample = R"(
name: circle_2p75
duration_s: 120
rate_factor: 1.0                 # sim time / wall time
seed: 1
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}          # world frame; m, m, rad
  path:                                       # driven in order, then the leader stops
    - {straight: 0.5, speed: 0.05}           # m, m/s
    - {stop: 5.0}                             # s
    - {arc: 3.1416, radius: 2.75, speed: 0.05}   # rad (+ turns left), m, m/s
  target: {width: 0.09, height: 0.06, border: 0.015}   # m
followers:
  - start: {x: 0.0, y: 0.0, yaw: 0.0}
    follow_distance: 1.0                      # m, for this follower's planner
camera: {width: 640, height: 480, rate_hz: 30, fx: 835.235, fy: 835.235, noise_std: 2.0, mount: {x: 0.1, z: 0.3}}
lighting: [{t: 0, gain: 1.0}, {t: 60, gain: 0.4}]     # piecewise-linear brightness over sim time
obstacles: [{x: 3.0, y: 1.0, yaw: 0.0, size_x: 1.0, size_y: 1.0, height: 1.0}]   # box centre, m
target_jitter: {roll_deg: 2.0, pitch_deg: 2.0}
)";

const char* const kMinimal = R"(
leader: {start: {x: 1.5, y: 0, yaw: 0}}
followers: [{}]
)";

std::string errorOf(const std::string& yaml)
{
  try
  {
    convoy_sim::parseScenario(yaml);
  }
  catch (const ScenarioError& e)
  {
    return e.what();
  }
  return "<no error>";
}
}  // namespace

TEST(ScenarioParse, IssueExampleParsesToItsValues)
{
  const Scenario s = convoy_sim::parseScenario(kIssueExample);
  EXPECT_EQ(s.name, "circle_2p75");
  EXPECT_NEAR(s.duration_s, 120.0, kTol);
  EXPECT_NEAR(s.rate_factor, 1.0, kTol);
  EXPECT_EQ(s.seed, 1);
  EXPECT_NEAR(s.leader.start.x, 1.5, kTol);
  EXPECT_EQ(s.leader.mode, "path");
  ASSERT_EQ(s.leader.path.size(), 3u);
  EXPECT_EQ(s.leader.path[0].kind, PathSegment::Kind::Straight);
  EXPECT_NEAR(s.leader.path[0].length_m, 0.5, kTol);
  EXPECT_NEAR(s.leader.path[0].speed_mps, 0.05, kTol);
  EXPECT_EQ(s.leader.path[1].kind, PathSegment::Kind::Stop);
  EXPECT_NEAR(s.leader.path[1].duration_s, 5.0, kTol);
  EXPECT_EQ(s.leader.path[2].kind, PathSegment::Kind::Arc);
  EXPECT_NEAR(s.leader.path[2].angle_rad, 3.1416, kTol);
  EXPECT_NEAR(s.leader.path[2].radius_m, 2.75, kTol);
  EXPECT_NEAR(s.leader.target.height_m, 0.06, kTol);
  EXPECT_NEAR(s.leader.target.border_m, 0.015, kTol);
  ASSERT_EQ(s.followers.size(), 1u);
  EXPECT_EQ(s.followers[0].name, "follower0");
  EXPECT_NEAR(s.followers[0].follow_distance_m, 1.0, kTol);
  EXPECT_NEAR(s.followers[0].forget_distance_m, 0.5, kTol) << "default forget distance (Table 6.1)";
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_NEAR(s.camera.fx, 835.235, kTol);
  EXPECT_NEAR(s.camera.mount_x, 0.1, kTol);
  EXPECT_NEAR(s.camera.mount_z, 0.3, kTol);
  EXPECT_NEAR(s.camera.mount_y, 0.0, kTol);
  ASSERT_EQ(s.lighting.size(), 2u);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_NEAR(s.obstacles[0].x, 3.0, kTol);
  EXPECT_NEAR(s.obstacles[0].size_y, 1.0, kTol);
  EXPECT_NEAR(s.target_jitter.roll_deg, 2.0, kTol);
  EXPECT_NEAR(s.target_jitter.pitch_deg, 2.0, kTol);
}

TEST(ScenarioParse, MinimalFileTakesTheDefaults)
{
  const Scenario s = convoy_sim::parseScenario(kMinimal);
  const Scenario d;
  EXPECT_NEAR(s.duration_s, d.duration_s, kTol);
  EXPECT_TRUE(s.leader.path.empty());
  ASSERT_EQ(s.followers.size(), 1u);
  EXPECT_EQ(s.followers[0].name, "follower0");
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_NEAR(s.camera.cx, -1.0, kTol);
  EXPECT_TRUE(s.lighting.empty());
  EXPECT_TRUE(s.background.texture);
}

TEST(ScenarioParse, LockStepKeys)
{
  const Scenario d = convoy_sim::parseScenario(kMinimal);
  EXPECT_TRUE(d.lockstep) << "lock-step is the default";
  EXPECT_NEAR(d.pipeline_latency_s, convoy_sim::kDefaultPipelineLatencyS, kTol);
  const Scenario m = convoy_sim::parseScenario(std::string(kMinimal) + "rate_factor: max\npipeline_latency_s: 0.1\n");
  EXPECT_TRUE(std::isinf(m.rate_factor)) << "max is an unlimited rate";
  EXPECT_NEAR(m.pipeline_latency_s, 0.1, kTol);
  const Scenario f = convoy_sim::parseScenario(std::string(kMinimal) + "lockstep: false\nrate_factor: 2\n");
  EXPECT_FALSE(f.lockstep);
  EXPECT_NEAR(f.rate_factor, 2.0, kTol);
}

TEST(ScenarioParse, ExtensionsParse)
{
  const Scenario s = convoy_sim::parseScenario(R"(
leader:
  mode: cmd_vel
  target: {colour: [200, 10, 20], border_colour: [0, 0, 255]}
followers:
  - {name: alpha, forget_distance: 0.4, controller: sliding_mode,
     odometry: {wheel_radius_error_right: 0.01, wheel_radius_error_left: -0.01, slip_noise: 0.02}}
  - {name: beta, start: {x: -1.0}}
camera: {cx: 300, cy: 200, mount: {y: 0.05}}
target_jitter: {yaw_deg: 3, period_s: 2}
background: {texture: false, distractors: 0}
)");
  EXPECT_EQ(s.leader.mode, "cmd_vel");
  EXPECT_EQ(s.leader.target.colour[0], 200);
  EXPECT_EQ(s.leader.target.border_colour[2], 255);
  ASSERT_EQ(s.followers.size(), 2u);
  EXPECT_EQ(s.followers[0].name, "alpha");
  EXPECT_EQ(s.followers[0].controller, "sliding_mode");
  EXPECT_NEAR(s.followers[0].forget_distance_m, 0.4, kTol);
  EXPECT_NEAR(s.followers[0].odometry.wheel_radius_error_left, -0.01, kTol);
  EXPECT_NEAR(s.followers[0].odometry.slip_noise, 0.02, kTol);
  EXPECT_EQ(s.followers[1].name, "beta");
  EXPECT_NEAR(s.followers[1].start.x, -1.0, kTol);
  EXPECT_NEAR(s.camera.cx, 300.0, kTol);
  EXPECT_NEAR(s.camera.mount_y, 0.05, kTol);
  EXPECT_NEAR(s.target_jitter.yaw_deg, 3.0, kTol);
  EXPECT_FALSE(s.background.texture);
  EXPECT_EQ(s.background.distractors, 0);
}

TEST(ScenarioParse, TimeHeadwayAndLeaderAccelParse)
{
  // issue 16: a follower's time headway (0 = constant distance) and the leader's speed ramps
  const Scenario d = convoy_sim::parseScenario(kMinimal);
  EXPECT_NEAR(d.followers[0].time_headway_s, 0.0, kTol) << "default: constant distance";
  EXPECT_NEAR(d.leader.accel_mps2, 0.0, kTol) << "default: the world's ramps";
  const Scenario s = convoy_sim::parseScenario(R"(
leader: {accel: 20.0}
followers: [{time_headway: 2.0}]
)");
  EXPECT_NEAR(s.followers[0].time_headway_s, 2.0, kTol);
  EXPECT_NEAR(s.leader.accel_mps2, 20.0, kTol);
  EXPECT_NE(errorOf("leader: {}\nfollowers: [{time_headway: -1}]\n").find("followers[0].time_headway"),
            std::string::npos)
      << errorOf("leader: {}\nfollowers: [{time_headway: -1}]\n");
  EXPECT_NE(errorOf("leader: {accel: -1}\nfollowers: [{}]\n").find("leader.accel"), std::string::npos)
      << errorOf("leader: {accel: -1}\nfollowers: [{}]\n");
}

TEST(ScenarioParse, LightingGainIsPiecewiseLinear)
{
  const Scenario s = convoy_sim::parseScenario(kIssueExample);
  EXPECT_NEAR(s.lightingGain(-1.0), 1.0, kTol);
  EXPECT_NEAR(s.lightingGain(0.0), 1.0, kTol);
  EXPECT_NEAR(s.lightingGain(30.0), 0.7, 1e-9);
  EXPECT_NEAR(s.lightingGain(60.0), 0.4, kTol);
  EXPECT_NEAR(s.lightingGain(1000.0), 0.4, kTol);
  EXPECT_NEAR(convoy_sim::parseScenario(kMinimal).lightingGain(5.0), 1.0, kTol);
}

TEST(ScenarioParse, LoadNamesTheScenarioAfterTheFileWhenUnnamed)
{
  const Scenario s = convoy_sim::loadScenario(CONVOY_SCENARIO_TEST_DIR "/scenario_unnamed.yaml");
  EXPECT_EQ(s.name, "scenario_unnamed");
}

TEST(ScenarioParse, ControlCharactersInAKeyKeepTheMessageWhole)
{
  // found by fuzz_scenario: a NUL in an unknown key ended what() before "unknown key"
  const std::string yaml = "leader: {start: {x: 1, \"y\\0z\": 2}}\nfollowers: [{}]\n";
  EXPECT_EQ(errorOf(yaml), "leader.start.y\\x00z: unknown key");
}

TEST(ScenarioParse, MissingFileIsAScenarioError)
{
  EXPECT_THROW(convoy_sim::loadScenario("/nonexistent/none.yaml"), ScenarioError);
}

// Every file in scenarios/ must parse (the demo and the runner rely on them).
TEST(ScenarioParse, AllExampleScenariosParse)
{
  const std::string dir = CONVOY_SCENARIOS_DIR;
  DIR* d = opendir(dir.c_str());
  ASSERT_NE(d, nullptr) << "cannot open " << dir;
  std::vector<std::string> files;
  while (dirent* e = readdir(d))
  {
    const std::string n = e->d_name;
    if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml")
      files.push_back(dir + "/" + n);
  }
  closedir(d);
  EXPECT_GE(files.size(), 4u) << "expected the four example scenarios in " << dir;
  for (const std::string& f : files)
  {
    try
    {
      const Scenario s = convoy_sim::loadScenario(f);
      EXPECT_FALSE(s.name.empty()) << f;
      EXPECT_LE(s.duration_s, 600.0) << f << ": keep example durations reasonable";
    }
    catch (const ScenarioError& e)
    {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
}

// A convoy: each follower names the vehicle whose plate it tracks (default the leader).
TEST(ScenarioParse, ConvoyFollowersNameTheVehicleAhead)
{
  const convoy_sim::Scenario s = convoy_sim::parseScenario(
      "leader: {path: [{stop: 1}]}\nfollowers: [{name: a}, {name: b, follows: a}, {name: c, follows: leader}]\n");
  ASSERT_EQ(s.followers.size(), 3u);
  EXPECT_EQ(s.followers[0].follows, "leader");
  EXPECT_EQ(s.followers[1].follows, "a");
  EXPECT_EQ(s.followers[2].follows, "leader");
}

TEST(ScenarioParse, CircleScenarioIsTheThesisCircle)
{
  const Scenario s = convoy_sim::loadScenario(CONVOY_SCENARIOS_DIR "/circle_2p75.yaml");
  ASSERT_EQ(s.followers.size(), 1u);
  EXPECT_NEAR(s.leader.start.x - s.followers[0].start.x, 1.5, kTol) << "target 1.5 m ahead (Sec 6.2)";
  EXPECT_NEAR(s.followers[0].follow_distance_m, 1.0, kTol);
  EXPECT_NEAR(s.followers[0].forget_distance_m, 0.5, kTol);
  bool has_arc = false;
  for (const auto& seg : s.leader.path)
    if (seg.kind == PathSegment::Kind::Arc)
    {
      has_arc = true;
      EXPECT_NEAR(seg.radius_m, 2.75, kTol);
      EXPECT_NEAR(seg.speed_mps, 0.05, kTol);
    }
  EXPECT_TRUE(has_arc);
  EXPECT_GT(s.target_jitter.roll_deg, 0.0) << "hand-held target";
}

// ---- realism: and sensing: (docs/sensing.md) ------------------------------------------------
TEST(ScenarioParse, WithoutRealismTheCameraIsTheThesisHardware)
{
  // issue 12: a scenario file that does not say otherwise gets the thesis_hardware camera
  const Scenario d = convoy_sim::parseScenario(kMinimal);
  EXPECT_EQ(d.realism, convoy_sim::Realism::ThesisHardware);
  EXPECT_EQ(d.sensing.latency_s, convoy_sim::sensingProfile(convoy_sim::Realism::ThesisHardware).latency_s);
  EXPECT_GT(d.sensing.latency_s, 0.0);
  EXPECT_TRUE(d.sensing.vibration.any());
  // a Scenario built in code is the clean camera
  const Scenario built;
  EXPECT_EQ(built.realism, convoy_sim::Realism::Clean);
  EXPECT_FALSE(built.sensing.vibration.any());
}

TEST(ScenarioParse, RealismCleanIsTheIdealCamera)
{
  const Scenario s = convoy_sim::parseScenario(std::string(kMinimal) + "realism: clean\n");
  EXPECT_EQ(s.realism, convoy_sim::Realism::Clean);
  EXPECT_EQ(s.sensing.exposure_s, 0.0);
  EXPECT_EQ(s.sensing.latency_s, 0.0);
  EXPECT_FALSE(s.sensing.vibration.any());
  EXPECT_EQ(s.sensing.distortion.k1, 0.0);
  EXPECT_EQ(s.sensing.shot_noise, 0.0);
  EXPECT_EQ(s.sensing.auto_exposure.target_level, 0.0);
  EXPECT_EQ(s.sensing.defocus_px, 0.0);
  EXPECT_EQ(s.sensing.jpeg_quality, 0);
  EXPECT_EQ(s.sensing.plate.glare_strength, 0.0);
}

TEST(ScenarioParse, ThesisHardwareProfileAndOverrides)
{
  const Scenario p = convoy_sim::parseScenario(std::string(kMinimal) + "realism: thesis_hardware\n");
  EXPECT_EQ(p.realism, convoy_sim::Realism::ThesisHardware);
  const convoy_sim::Sensing th = convoy_sim::sensingProfile(convoy_sim::Realism::ThesisHardware);
  EXPECT_EQ(p.sensing.exposure_s, th.exposure_s);
  EXPECT_GT(p.sensing.exposure_s, 0.0);
  EXPECT_TRUE(p.sensing.vibration.any());
  // a sensing key overrides the profile's value, the others stay the profile's
  const Scenario o = convoy_sim::parseScenario(
      std::string(kMinimal) +
      "realism: thesis_hardware\n"
      "sensing: {exposure_s: 0.005, vibration: {idle_yaw_deg: 0.0}, jpeg_quality: 60}\n");
  EXPECT_EQ(o.sensing.exposure_s, 0.005);
  EXPECT_EQ(o.sensing.vibration.idle_yaw_deg, 0.0);
  EXPECT_EQ(o.sensing.vibration.idle_pitch_deg, th.vibration.idle_pitch_deg);
  EXPECT_EQ(o.sensing.jpeg_quality, 60);
  EXPECT_EQ(o.sensing.latency_s, th.latency_s);
  // the override replaces the file's profile; the file's sensing keys still apply on top
  const Scenario c = convoy_sim::parseScenario(
      std::string(kMinimal) + "realism: thesis_hardware\nsensing: {latency_s: 0.1}\n", "clean");
  EXPECT_EQ(c.realism, convoy_sim::Realism::Clean);
  EXPECT_EQ(c.sensing.exposure_s, 0.0);
  EXPECT_EQ(c.sensing.latency_s, 0.1);
}

TEST(ScenarioParse, KeepOnlyEffectKeepsOneEffect)
{
  for (const std::string& e : convoy_sim::sensingEffects())
  {
    Scenario s = convoy_sim::parseScenario(kMinimal);
    convoy_sim::keepOnlyEffect(&s, convoy_sim::Realism::ThesisHardware, e);
    EXPECT_EQ(s.realism, convoy_sim::Realism::Clean) << e;
  }
  Scenario s = convoy_sim::parseScenario(kMinimal);
  convoy_sim::keepOnlyEffect(&s, convoy_sim::Realism::ThesisHardware, "motion_blur");
  EXPECT_GT(s.sensing.exposure_s, 0.0);
  EXPECT_EQ(s.sensing.latency_s, 0.0);
  EXPECT_THROW(convoy_sim::keepOnlyEffect(&s, convoy_sim::Realism::ThesisHardware, "lens_flare"), ScenarioError);
}

// ---- bad files: one clear error each, naming the key ----------------------------------------
struct BadCase
{
  const char* label;
  std::string yaml;
  const char* expected;  // substring of the error
};

class ScenarioBad : public ::testing::TestWithParam<BadCase>
{};

TEST_P(ScenarioBad, GivesOneErrorNamingTheKey)
{
  const BadCase& c = GetParam();
  const std::string err = errorOf(c.yaml);
  EXPECT_NE(err.find(c.expected), std::string::npos) << c.label << ": expected '" << c.expected << "' in: " << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << "one line: " << err;
}

const std::string kLeader = "leader: {start: {x: 1.5, y: 0, yaw: 0}}\n";
const std::string kFollowers = "followers: [{}]\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, ScenarioBad,
    ::testing::Values(
        BadCase{ "realism_unknown", kLeader + kFollowers + "realism: perfect\n",
                 "realism: must be 'clean' or 'thesis_hardware', got 'perfect'" },
        BadCase{ "sensing_unknown_key", kLeader + kFollowers + "sensing: {exposure_ms: 10}\n",
                 "sensing.exposure_ms: unknown key" },
        BadCase{ "sensing_negative_exposure", kLeader + kFollowers + "sensing: {exposure_s: -0.01}\n",
                 "sensing.exposure_s: must be in [0, 0.1], got -0.01 (s)" },
        BadCase{ "sensing_exposure_over_frame",
                 kLeader + kFollowers + "camera: {rate_hz: 30}\nsensing: {exposure_s: 0.05}\n",
                 "sensing.exposure_s: must be <= one frame period" },
        BadCase{ "sensing_jitter_over_latency",
                 kLeader + kFollowers + "sensing: {latency_s: 0.01, stamp_jitter_s: 0.02}\n",
                 "sensing.stamp_jitter_s: must be <= latency_s" },
        BadCase{ "sensing_vibration_band",
                 kLeader + kFollowers + "sensing: {vibration: {band_low_hz: 5, band_high_hz: 2}}\n",
                 "sensing.vibration.band_high_hz: must be >= band_low_hz" },
        BadCase{ "sensing_distortion_key", kLeader + kFollowers + "sensing: {distortion: {k4: 0.1}}\n",
                 "sensing.distortion.k4: unknown key" },
        BadCase{ "sensing_glare_distance", kLeader + kFollowers + "sensing: {plate: {glare_distance_m: 0}}\n",
                 "sensing.plate.glare_distance_m: must be in [0.01, 1000], got 0 (m)" },
        BadCase{ "sensing_jpeg_quality", kLeader + kFollowers + "sensing: {jpeg_quality: 101}\n",
                 "sensing.jpeg_quality: must be in [0, 100]" },
        BadCase{ "sensing_ae_gains", kLeader + kFollowers + "sensing: {auto_exposure: {min_gain: 2, max_gain: 1}}\n",
                 "sensing.auto_exposure.max_gain: must be >= min_gain" },
        BadCase{ "unknown_top_key", kLeader + kFollowers + "durration_s: 5\n", "durration_s: unknown key" },
        BadCase{ "unknown_nested_key", "leader: {start: {x: 1, z: 2}}\n" + kFollowers, "leader.start.z: unknown key" },
        BadCase{ "negative_radius",
                 "leader: {path: [{straight: 1, speed: 1}, {arc: 1, radius: -1, speed: 1}]}\n" + kFollowers,
                 "leader.path[1].radius: must be > 0, got -1" },
        BadCase{ "zero_speed", "leader: {path: [{straight: 1, speed: 0}]}\n" + kFollowers,
                 "leader.path[0].speed: must be > 0" },
        BadCase{ "missing_speed", "leader: {path: [{arc: 1, radius: 2}]}\n" + kFollowers,
                 "leader.path[0].speed: missing" },
        BadCase{ "two_kinds", "leader: {path: [{straight: 1, stop: 2, speed: 1}]}\n" + kFollowers,
                 "leader.path[0]: must have exactly one of" },
        BadCase{ "stop_with_speed", "leader: {path: [{stop: 2, speed: 1}]}\n" + kFollowers,
                 "leader.path[0].speed: unknown key" },
        BadCase{ "negative_stop", "leader: {path: [{stop: -2}]}\n" + kFollowers, "leader.path[0].stop: must be >= 0" },
        BadCase{ "path_not_list", "leader: {path: 3}\n" + kFollowers, "leader.path: must be a list" },
        BadCase{ "missing_leader", kFollowers, "leader: missing" },
        BadCase{ "missing_followers", kLeader, "followers: missing" },
        BadCase{ "empty_followers", kLeader + "followers: []\n", "followers: must list at least one" },
        BadCase{ "non_numeric", kLeader + kFollowers + "duration_s: long\n",
                 "duration_s: must be a number, got 'long'" },
        BadCase{ "nan", kLeader + kFollowers + "duration_s: .nan\n", "duration_s: must be a finite number" },
        BadCase{ "zero_duration", kLeader + kFollowers + "duration_s: 0\n", "duration_s: must be > 0" },
        BadCase{ "bad_rate_factor", kLeader + kFollowers + "rate_factor: -2\n", "rate_factor: must be in (0, 1000]" },
        BadCase{ "rate_factor_word", kLeader + kFollowers + "rate_factor: fast\n", "rate_factor: must be a number" },
        BadCase{ "max_free_running", kLeader + kFollowers + "rate_factor: max\nlockstep: false\n",
                 "rate_factor: max needs lockstep: true" },
        BadCase{ "lockstep_not_bool", kLeader + kFollowers + "lockstep: sometimes\n", "lockstep:" },
        BadCase{ "latency_negative", kLeader + kFollowers + "pipeline_latency_s: -0.01\n",
                 "pipeline_latency_s: must be in [0, 1]" },
        BadCase{ "lighting_not_increasing",
                 kLeader + kFollowers + "lighting: [{t: 0, gain: 1}, {t: 10, gain: 1}, {t: 10, gain: 2}]\n",
                 "lighting[2].t: times must increase strictly" },
        BadCase{ "lighting_missing_gain", kLeader + kFollowers + "lighting: [{t: 0}]\n", "lighting[0].gain: missing" },
        BadCase{ "camera_width_zero", kLeader + kFollowers + "camera: {width: 0}\n", "camera.width: must be > 0" },
        BadCase{ "camera_height_negative", kLeader + kFollowers + "camera: {height: -480}\n",
                 "camera.height: must be > 0" },
        BadCase{ "camera_width_fraction", kLeader + kFollowers + "camera: {width: 640.5}\n",
                 "camera.width: must be an integer" },
        BadCase{ "camera_fx_zero", kLeader + kFollowers + "camera: {fx: 0}\n", "camera.fx: must be > 0" },
        BadCase{ "camera_noise_negative", kLeader + kFollowers + "camera: {noise_std: -1}\n",
                 "camera.noise_std: must be >= 0" },
        BadCase{ "camera_cx_outside", kLeader + kFollowers + "camera: {cx: 700}\n", "camera.cx: must be -1" },
        BadCase{ "obstacle_size_zero", kLeader + kFollowers + "obstacles: [{x: 1, y: 1, size_x: 0}]\n",
                 "obstacles[0].size_x: must be > 0" },
        BadCase{ "obstacle_missing_x", kLeader + kFollowers + "obstacles: [{y: 1}]\n", "obstacles[0].x: missing" },
        BadCase{ "follow_distance_negative", kLeader + "followers: [{follow_distance: -1}]\n",
                 "followers[0].follow_distance: must be > 0" },
        BadCase{ "duplicate_names", kLeader + "followers: [{name: a}, {name: a}]\n", "followers[1].name: duplicate" },
        BadCase{ "bad_name", kLeader + "followers: [{name: 'fol lower'}]\n",
                 "followers[0].name: must be a plain ROS name" },
        BadCase{ "follows_unknown", kLeader + "followers: [{name: a, follows: b}]\n",
                 "followers[0].follows: must be 'leader' or" },
        BadCase{ "follows_later", kLeader + "followers: [{name: a, follows: b}, {name: b}]\n",
                 "followers[0].follows:" },
        BadCase{ "follows_itself", kLeader + "followers: [{name: a, follows: a}]\n", "followers[0].follows:" },
        BadCase{ "reserved_name", kLeader + "followers: [{name: leader}]\n",
                 "followers[0].name: 'leader' is reserved" },
        BadCase{ "cmd_vel_with_path", "leader: {mode: cmd_vel, path: [{stop: 1}]}\n" + kFollowers,
                 "leader.path: must be empty when leader.mode is 'cmd_vel'" },
        BadCase{ "bad_mode", "leader: {mode: teleport}\n" + kFollowers, "leader.mode: must be 'path' or 'cmd_vel'" },
        BadCase{ "target_height_negative", "leader: {target: {height: -0.06}}\n" + kFollowers,
                 "leader.target.height: must be > 0" },
        BadCase{ "colour_out_of_range", "leader: {target: {colour: [0, 300, 0]}}\n" + kFollowers,
                 "leader.target.colour[1]: must be in 0..255" },
        BadCase{ "jitter_too_large", kLeader + kFollowers + "target_jitter: {roll_deg: 60}\n",
                 "target_jitter.roll_deg: must be in [0, 45)" },
        BadCase{ "background_bool", kLeader + kFollowers + "background: {texture: maybe}\n",
                 "background.texture: must be true or false" },
        BadCase{ "odometry_error_large", kLeader + "followers: [{odometry: {slip_noise: -0.1}}]\n",
                 "followers[0].odometry.slip_noise: must be in [0, 1)" },
        BadCase{ "top_level_list", "- 1\n- 2\n", "(top level): must be a map" },
        BadCase{ "empty_file", "", "the scenario is empty" },
        BadCase{ "yaml_syntax", "leader: {start: [\n", "(yaml)" }),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.label); });

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
