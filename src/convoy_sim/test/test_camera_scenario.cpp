// Scenario -> camera setup (what the camera_sim nodelet and render_frame render) and the params' validate().
#include <convoy_sim/camera_scenario.h>
#include <convoy_sim/vehicle_sim_params.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace convoy_sim;

namespace
{
const char* kYaml = R"(
name: t
duration_s: 10
seed: 3
leader:
  start: {x: 1.5, y: 0.0, yaw: 0.0}
  path:
    - {arc: 3.1416, radius: 2.75, speed: 0.05}
  target: {width: 0.1, height: 0.06, border: 0.02}
followers:
  - name: alpha
    start: {x: 0.0, y: 0.0, yaw: 0.0}
  - name: beta
    start: {x: -1.0, y: 0.0, yaw: 0.0}
camera: {width: 320, height: 240, rate_hz: 15, fx: 400, fy: 410, noise_std: 1.5, mount: {x: 0.2, z: 0.35}}
obstacles: [{x: 3.0, y: 6.0, yaw: 0.0, size_x: 1.0, size_y: 1.0, height: 1.0}]
target_jitter: {roll_deg: 2.0, pitch_deg: 3.0}
background: {texture: true, distractors: 5}
)";
}

TEST(CameraScenario, CameraMountPlateAndSceneComeFromTheScenario)
{
  const Scenario s = parseScenario(kYaml);
  const CameraSetup c = cameraSetupFromScenario(s, "beta");
  EXPECT_EQ(c.camera.width, 320);
  EXPECT_EQ(c.camera.height, 240);
  EXPECT_DOUBLE_EQ(c.camera.fx, 400.0);
  EXPECT_DOUBLE_EQ(c.camera.fy, 410.0);
  EXPECT_DOUBLE_EQ(c.camera.cx, 160.0) << "cx -1 means width / 2";
  EXPECT_DOUBLE_EQ(c.camera.cy, 120.0);
  EXPECT_DOUBLE_EQ(c.rate_hz, 15.0);
  EXPECT_DOUBLE_EQ(c.noise_std, 1.5);
  EXPECT_DOUBLE_EQ(c.mount.x, 0.2);
  EXPECT_DOUBLE_EQ(c.mount.z, 0.35);
  EXPECT_DOUBLE_EQ(c.scene.plate.width_m, 0.1);
  EXPECT_DOUBLE_EQ(c.scene.plate.border_m, 0.02);
  EXPECT_EQ(c.scene.obstacles.size(), 1u);
  EXPECT_EQ(c.scene.backdrop.patches.size(), 5u);
  EXPECT_NEAR(c.jitter.pitch_rad, 3.0 * M_PI / 180.0, 1e-12);
  // the room holds the half circle (up to y = 5.5), the starts and the obstacle (to y = 6.7), with margin
  EXPECT_LT(c.scene.backdrop.min_x, -1.0 - 3.9);
  EXPECT_GT(c.scene.backdrop.max_y, 6.0 + 0.7 + 3.9);
  EXPECT_GT(c.scene.backdrop.max_x, 1.5 + 2.75 + 3.9);
  // different followers, different noise
  EXPECT_NE(c.scene.noise_seed, cameraSetupFromScenario(s, "alpha").scene.noise_seed);
  EXPECT_NO_THROW(Renderer(c.camera, c.scene));
}

TEST(CameraScenario, UnknownFollowerIsAClearError)
{
  const Scenario s = parseScenario(kYaml);
  try
  {
    cameraSetupFromScenario(s, "gamma");
    FAIL() << "expected ScenarioError";
  }
  catch (const ScenarioError& e)
  {
    EXPECT_NE(std::string(e.what()).find("'gamma'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("alpha, beta"), std::string::npos) << e.what();
  }
}

TEST(VehicleSimParams, ValidateNamesTheParameter)
{
  VehicleSimParams p;
  p.target = "leader";
  p.odom_frame = "follower0/odom";
  p.base_frame = "follower0/base_link";
  p.camera_frame = "follower0/camera_link";
  p.optical_frame = "follower0/camera_optical_frame";
  EXPECT_NO_THROW(p.validate());
  auto expectError = [](VehicleSimParams q, const std::string& needle) {
    try
    {
      q.validate();
      ADD_FAILURE() << "expected an error naming " << needle;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  VehicleSimParams q = p;
  q.setup.noise_std = -1.0;
  expectError(q, "noise_std");
  q = p;
  q.optical_frame = "/follower0/camera_optical_frame";
  expectError(q, "optical_frame");
  q = p;
  q.setup.scenario.camera.pan.enabled = true;  // a camera on a pan joint needs its frame
  expectError(q, "pan_frame");
  q.pan_frame = "follower0/camera_pan";
  EXPECT_NO_THROW(q.validate());
  q = p;
  q.setup.camera.fx = std::nan("");
  expectError(q, "camera.fx");
  q = p;
  q.target = "";
  expectError(q, "target");
  q = p;
  q.target = q.vehicle;
  expectError(q, "target");
  q = p;
  q.odom_topic = "";
  expectError(q, "odom_topic");
  // injected faults (faults.test): [from, to) windows of sim time, none by default
  EXPECT_FALSE(p.cameraSilentAt(0.0)) << "no fault by default";
  EXPECT_FALSE(p.odomOldAt(0.0));
  q = p;
  q.fault_camera_silent_from_s = 14.0;
  q.fault_camera_silent_to_s = 16.0;
  EXPECT_NO_THROW(q.validate());
  EXPECT_FALSE(q.cameraSilentAt(13.99));
  EXPECT_TRUE(q.cameraSilentAt(14.0));
  EXPECT_TRUE(q.cameraSilentAt(15.99));
  EXPECT_FALSE(q.cameraSilentAt(16.0)) << "the frame at the window's end is taken";
  q.fault_camera_silent_from_s = std::nan("");
  expectError(q, "fault_camera_silent_from_s");
  q = p;
  q.fault_odom_old_to_s = -1.0;
  expectError(q, "fault_odom_old_to_s");
  q = p;
  q.fault_odom_age_s = -30.0;
  expectError(q, "fault_odom_age_s");
}

TEST(FrameInput, TheTrackedPlateOthersAndTheirBodies)
{
  Scenario s;
  Follower f;
  f.name = "follower0";
  s.followers.push_back(f);
  const CameraSetup setup = cameraSetupFromScenario(s, "follower0");
  const PlanarPose self{ 0.0, 0.0, 0.0 }, target{ 1.5, 0.0, 0.0 };
  const std::vector<PlanarPose> others{ { 3.0, 0.5, 0.0 }, { 4.0, -0.5, 0.0 } };
  const FrameInput in = frameInput(setup, self, &target, others, 2.0, 60, true);
  EXPECT_TRUE(in.plate_present);
  EXPECT_NEAR(in.T_world_plate.translation().x(), 1.5, 1e-12);
  EXPECT_NEAR(in.T_world_plate.translation().z(), setup.mount.z, 1e-12);
  EXPECT_EQ(in.other_plates_in_world.size(), 2u);
  EXPECT_EQ(in.vehicle_boxes.size(), 3 * leaderBody(target, 0.2, 0.3).size()) << "a body for each vehicle in view";
  EXPECT_EQ(in.frame_index, 60u);
  EXPECT_NEAR(in.T_world_camera.translation().x(), setup.mount.x, 1e-12);
  const FrameInput none = frameInput(setup, self, nullptr, {}, 2.0, 60, false);
  EXPECT_FALSE(none.plate_present);
  EXPECT_TRUE(none.vehicle_boxes.empty());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
