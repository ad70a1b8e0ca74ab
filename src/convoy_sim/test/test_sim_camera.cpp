// The camera device with its imperfections (sim_camera.h, docs/sensing.md) against analytic answers.
#include <convoy_sim/camera_scenario.h>
#include <convoy_sim/metrics.h>
#include <convoy_sim/sim_camera.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace convoy_sim;

namespace
{
Scenario scenario(Realism r)
{
  Scenario s;
  s.realism = r;
  s.sensing = sensingProfile(r);
  s.camera = cameraProfile(r);
  Follower f;
  f.name = "follower0";
  s.followers.push_back(f);
  return s;
}

struct Image
{
  std::vector<std::uint8_t> data = std::vector<std::uint8_t>(640 * 480 * 4);
};

constexpr double kAngleTol = 1e-9;  // rad: exact geometry
}  // namespace

TEST(SimCamera, CleanProfileRendersTheFrameOfTheSceneAtTheStamp)
{
  // the clean camera: no latency, no blur, the plain frameInput of the first renderer
  const CameraSetup setup = cameraSetupFromScenario(scenario(Realism::Clean), "follower0");
  SimCamera cam(setup);
  Renderer reference(setup.camera, setup.scene);
  Image a, b;
  const VehicleMotion self{ { 0.0, 0.0, 0.0 }, 0.3, 0.2 }, leader{ { 1.5, 0.1, 0.2 }, 0.3, 0.1 };
  const SimCameraFrame f = cam.render(self, &leader, {}, 2.0, 60, true, a.data.data(), 640, 480, 2560);
  EXPECT_EQ(f.delay_s, 0.0);
  EXPECT_EQ(f.exposure_mid_s, 2.0);
  const FrameInput in = frameInput(setup, self.pose, &leader.pose, {}, 2.0, 60, true);
  reference.render(in, b.data.data(), 640, 480, 2560);
  EXPECT_EQ(a.data, b.data) << "the clean device is the renderer at the stamp, byte for byte";
}

TEST(SimCamera, APanJointAtZeroIsTheFixedCameraByteForByte)
{
  // the scenario's pan off leaves SimCamera without a joint; a joint resting at 0 changes no pixel either
  const CameraSetup setup = cameraSetupFromScenario(scenario(Realism::ThesisHardware), "follower0");
  SimCamera fixed(setup), panned(setup);
  PanJoint pan(PanJoint::Limits{ 98 * M_PI / 180, 90 * M_PI / 180 });
  panned.setPan(&pan);
  Image a, b;
  const VehicleMotion self{ { 0.0, 0.0, 0.0 }, 0.3, 0.2 }, leader{ { 1.5, 0.1, 0.2 }, 0.3, 0.1 };
  for (std::uint64_t k = 0; k < 3; ++k)
  {
    fixed.render(self, &leader, {}, 2.0 + k / 30.0, 60 + k, true, a.data.data(), 640, 480, 2560);
    panned.render(self, &leader, {}, 2.0 + k / 30.0, 60 + k, true, b.data.data(), 640, 480, 2560);
    EXPECT_EQ(a.data, b.data) << "frame " << k;
  }
}

TEST(SimCamera, ThePanTurnsTheViewAtTheExposureInstant)
{
  // a plate 30 deg left of body x, outside the fixed camera's ~21 deg half field of view: with the
  // pan at 30 deg it is on the optical axis
  Scenario s = scenario(Realism::Clean);
  s.sensing.latency_s = 0.05;  // the exposure's middle is 50 ms before the stamp
  SimCamera cam(cameraSetupFromScenario(s, "follower0"));
  PanJoint pan(PanJoint::Limits{ 98 * M_PI / 180, 90 * M_PI / 180 });
  ASSERT_TRUE(pan.command(0.0, 30 * M_PI / 180));  // reaches 30 deg at 1/3 s
  cam.setPan(&pan);
  Image img;
  const double bearing = 30 * M_PI / 180, range = 1.5, mount_x = 0.1;
  const VehicleMotion self{ { 0.0, 0.0, 0.0 }, 0.0, 0.0 };
  const VehicleMotion leader{ { mount_x + range * std::cos(bearing), range * std::sin(bearing), bearing }, 0.0, 0.0 };
  SimCameraFrame f = cam.render(self, &leader, {}, 2.0, 60, true, img.data.data(), 640, 480, 2560);
  ASSERT_TRUE(f.truth.present);
  const Eigen::Vector3d p = f.truth.T_camera_plate.translation();
  EXPECT_NEAR(std::atan2(p.x(), p.z()), 0.0, kAngleTol) << "the plate on the optical axis";
  EXPECT_NEAR(p.norm(), range, 1e-9);
  // at a stamp 0.2 s the exposure (0.15 s) saw the pan at 13.5 deg: the plate 16.5 deg left (optical x < 0)
  f = cam.render(self, &leader, {}, 0.2, 6, true, img.data.data(), 640, 480, 2560);
  EXPECT_NEAR(std::atan2(p.x(), p.z()), 0.0, kAngleTol);
  const Eigen::Vector3d q = f.truth.T_camera_plate.translation();
  EXPECT_NEAR(std::atan2(-q.x(), q.z()), 16.5 * M_PI / 180, kAngleTol) << "the pan of the exposure, not of the stamp";
}

TEST(SimCamera, LatencyShowsTheSceneOfTheExposureNotOfTheStamp)
{
  Scenario s = scenario(Realism::Clean);
  s.sensing.latency_s = 0.04;
  s.sensing.stamp_jitter_s = 0.01;
  SimCamera cam(cameraSetupFromScenario(s, "follower0"));
  Image img;
  // the leader drives straight away at 0.5 m/s: 40 +- 10 ms earlier it was 2 +- 0.5 cm nearer
  const VehicleMotion self{ { 0.0, 0.0, 0.0 }, 0.0, 0.0 }, leader{ { 1.5, 0.0, 0.0 }, 0.5, 0.0 };
  double lo = 1.0, hi = 0.0;
  for (std::uint64_t k = 0; k < 200; ++k)
  {
    const SimCameraFrame f = cam.render(self, &leader, {}, 10.0, k, true, img.data.data(), 640, 480, 2560);
    EXPECT_GE(f.delay_s, 0.03 - 1e-12);
    EXPECT_LE(f.delay_s, 0.05 + 1e-12);
    EXPECT_DOUBLE_EQ(f.exposure_mid_s, 10.0 - f.delay_s);
    // the plate's depth along the optical axis: leader x - mount x at the exposure instant
    EXPECT_NEAR(f.truth.T_camera_plate.translation().z(), 1.5 - 0.5 * f.delay_s - 0.1, 1e-9);
    lo = std::min(lo, f.delay_s);
    hi = std::max(hi, f.delay_s);
    EXPECT_EQ(f.delay_s, cam.delay(k)) << "the jitter is a function of the frame index";
  }
  EXPECT_LT(lo, 0.032);
  EXPECT_GT(hi, 0.048);
}

TEST(SimCamera, VibrationGrowsWithSpeedAndHasTheConfiguredStd)
{
  Scenario s = scenario(Realism::Clean);
  s.sensing.vibration.pitch_deg_per_mps = 0.5;
  s.sensing.vibration.height_m_per_mps = 0.002;
  SimCamera cam(cameraSetupFromScenario(s, "follower0"));
  EXPECT_TRUE(cam.vibration(1.234, 0.0).isZero()) << "a standing robot does not shake";
  // over a long time the sum of 8 unit-variance-normalised sinusoids has the configured std
  double sum2 = 0.0, sumh2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i)
  {
    const Eigen::Vector4d v = cam.vibration(i * 0.00731, 0.4);
    EXPECT_EQ(v[0], 0.0);
    EXPECT_EQ(v[2], 0.0);
    sum2 += v[1] * v[1];
    sumh2 += v[3] * v[3];
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.5 * 0.4 * M_PI / 180.0, 0.05 * 0.5 * 0.4 * M_PI / 180.0);
  EXPECT_NEAR(std::sqrt(sumh2 / n), 0.002 * 0.4, 0.05 * 0.002 * 0.4);
}

TEST(SimCamera, VibrationMovesTheCameraNotTheMountTheRobotKnows)
{
  Scenario s = scenario(Realism::Clean);
  s.sensing.vibration.pitch_deg_per_mps = 1.0;
  SimCamera cam(cameraSetupFromScenario(s, "follower0"));
  Image img;
  const VehicleMotion self{ { 0.0, 0.0, 0.0 }, 0.5, 0.0 }, leader{ { 1.5, 0.0, 0.0 }, 0.5, 0.0 };
  const SimCameraFrame f = cam.render(self, &leader, {}, 3.0, 90, true, img.data.data(), 640, 480, 2560);
  const Eigen::Vector4d j = cam.vibration(3.0, 0.5);
  ASSERT_GT(std::fabs(j[1]), 1e-5);
  // the vibration is a pitch of camera_link about its y axis
  const Eigen::AngleAxisd aa(f.mount_vibration.linear());
  EXPECT_NEAR(std::fabs(aa.angle()), std::fabs(j[1]), kAngleTol);
  EXPECT_NEAR(std::fabs(aa.axis().y()), 1.0, 1e-9);
}

TEST(SimCamera, AutoExposureHoldsTheTargetLevel)
{
  Scenario s = scenario(Realism::Clean);
  s.sensing.auto_exposure.target_level = 90.0;
  s.lighting = { LightingKey{ 0.0, 1.0 }, LightingKey{ 10.0, 0.5 } };
  SimCamera cam(cameraSetupFromScenario(s, "follower0"));
  Image img;
  const VehicleMotion self{ { 0.0, 0.0, 0.0 }, 0.0, 0.0 }, leader{ { 1.5, 0.0, 0.0 }, 0.0, 0.0 };
  SimCameraFrame f;
  for (int k = 0; k <= 600; ++k)  // 20 s at 30 Hz: the light halves over the first 10 s
    f = cam.render(self, &leader, {}, k / 30.0, static_cast<std::uint64_t>(k), true, img.data.data(), 640, 480, 2560);
  const auto& m = f.stats.metered_mean;
  EXPECT_NEAR(0.299 * m[0] + 0.587 * m[1] + 0.114 * m[2], 90.0, 1.0) << "the metered level settles at the target";
  EXPECT_GT(f.analog_gain, 1.0) << "half the light: the gain went up";
}

TEST(SimCamera, ThesisHardwareIsDeterministicGivenTheSeed)
{
  // lock-step runs must repeat: the same seed gives the same bytes, with every effect on (and JPEG)
  Scenario s = scenario(Realism::ThesisHardware);
  s.sensing.jpeg_quality = 75;
  s.seed = 7;
  const VehicleMotion self{ { 0.0, 0.0, 0.0 }, 0.3, 0.2 }, leader{ { 1.5, 0.1, 0.2 }, 0.3, 0.1 };
  auto frames = [&](const Scenario& sc) {
    SimCamera cam(cameraSetupFromScenario(sc, "follower0"));
    std::vector<Image> out(4);
    for (std::uint64_t k = 0; k < out.size(); ++k)
      cam.render(self, &leader, {}, 2.0 + k / 30.0, 60 + k, true, out[k].data.data(), 640, 480, 2560);
    return out;
  };
  const auto a = frames(s), b = frames(s);
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_EQ(a[k].data, b[k].data) << "frame " << k;
  Scenario other = s;
  other.seed = 8;
  const auto c = frames(other);
  EXPECT_NE(a[1].data, c[1].data) << "another seed, other noise";
}

TEST(SimCamera, EveryEffectAloneChangesTheCleanImage)
{
  // both moving (motion blur, latency and the driving vibration need motion)
  const VehicleMotion self{ { 0.0, 0.0, 0.0 }, 0.3, 0.2 }, leader{ { 1.5, 0.1, 0.2 }, 0.3, 0.1 };
  auto frame = [&](const Scenario& sc) {
    SimCamera cam(cameraSetupFromScenario(sc, "follower0"));
    Image img;
    for (std::uint64_t k = 0; k < 3; ++k)  // three frames: the auto-exposure reacts after the first
      cam.render(self, &leader, {}, 2.0 + k / 30.0, 60 + k, true, img.data.data(), 640, 480, 2560);
    return img;
  };
  const Image clean = frame(scenario(Realism::Clean));
  for (const std::string& e : sensingEffects())
  {
    Scenario s = scenario(Realism::Clean);
    keepOnlyEffect(&s, Realism::ThesisHardware, e);
    EXPECT_NE(frame(s).data, clean.data) << e << " alone leaves the clean image as it was";
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

TEST(SimCamera, TheFramesCameraPoseIsTheOneItsImageWasDrawnWith)
{
  // camera/pose_truth: the recorder's identity judge projects the plates through the frame's
  // T_world_camera with the other vehicles where they were at exposure_mid_s. A camera shaking twice as
  // hard as thesis_hardware's (idle yaw 1.5 deg) drives at 0.5 m/s behind follower0 (its target, 1 m
  // ahead) with the leader 60 px beside it in the image: in every frame the judge through the frame's
  // pose puts the plate's true centre on follower0, and the nominal camera (the judge before) does not
  // in some, so the test can tell them apart.
  Scenario s = scenario(Realism::ThesisHardware);
  s.sensing.vibration.idle_yaw_deg = 1.5;
  const CameraSetup setup = cameraSetupFromScenario(s, "follower0");
  SimCamera cam(setup);
  Image img;
  const double v = 0.5;
  int nominal_wrong = 0;
  for (std::uint64_t k = 0; k < 90; ++k)
  {
    const double t = 2.0 + k / 30.0, x = v * (t - 2.0);
    const VehicleMotion self{ { x, 0.0, 0.0 }, v, 0.0 }, ahead{ { x + 1.1, 0.0, 0.0 }, v, 0.0 },
        leader{ { x + 2.6, 0.18, 0.0 }, v, 0.0 };
    const SimCameraFrame f = cam.render(self, &ahead, { leader }, t, 60 + k, true, img.data.data(), 640, 480, 2560);
    ASSERT_TRUE(f.truth.present && f.truth.in_front);
    // the plate the image shows, through the frame's camera, is where its vehicle was at the exposure
    const double back = f.exposure_mid_s - t;
    const Eigen::Vector3d plate_world = (f.T_world_camera * f.truth.T_camera_plate).translation();
    EXPECT_NEAR(plate_world.x(), x + 1.1 + v * back, 1e-9) << "frame " << k;
    EXPECT_NEAR(plate_world.y(), 0.0, 1e-9) << "frame " << k;
    EXPECT_NEAR(plate_world.z(), s.camera.mount_z, 1e-9) << "frame " << k;
    // its centre in the ideal image (the tracker's rectified centroid)
    const Eigen::Vector3d c = f.truth.T_camera_plate.translation();
    const Eigen::Vector2d centroid(320.0 + s.camera.fx * c.x() / c.z(), 240.0 + s.camera.fy * c.y() / c.z());
    const std::vector<std::pair<std::string, Pose2D>> then = { { "follower0", Pose2D{ x + 1.1 + v * back, 0.0, 0.0 } },
                                                               { "leader", Pose2D{ x + 2.6 + v * back, 0.18, 0.0 } } };
    EXPECT_EQ(*trackedVehicle(f.T_world_camera, s.camera, then, centroid, 0.06), "follower0") << "frame " << k;
    const std::vector<std::pair<std::string, Pose2D>> now = { { "follower0", Pose2D{ x + 1.1, 0.0, 0.0 } },
                                                              { "leader", Pose2D{ x + 2.6, 0.18, 0.0 } } };
    nominal_wrong += *trackedVehicle(Pose2D{ x, 0.0, 0.0 }, s.camera, now, centroid, 0.06) != "follower0";
  }
  EXPECT_GT(nominal_wrong, 0) << "the nominal camera is fooled by this shake in some frames";
}
