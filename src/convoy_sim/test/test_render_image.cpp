// Image-level behaviour of the renderer: occlusion, lighting gain, noise statistics, determinism,
// the static-layer cache, the textured background and its distractors, and bad input.
#include <convoy_sim/camera_model.h>
#include <convoy_sim/renderer.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <vector>

using namespace convoy_sim;

// every allocation of this test program is counted (for RenderAllocatesNothingOnceWarm); GCC
// takes the malloc / free of these replacements for a mismatched pair once they are inlined
namespace
{
std::atomic<long> g_allocations{ 0 };
}
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n)
{
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1))
    return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept
{
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}
#pragma GCC diagnostic pop

namespace
{
bool isTarget(const std::uint8_t* p)
{
  return p[0] == 230 && p[1] == 40 && p[2] == 140;
}

int countTarget(const RgbaImage& img)
{
  int n = 0;
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u)
      n += isTarget(img.pixel(u, v));
  return n;
}
}  // namespace

TEST(RenderImage, BoxInFrontHidesThePlate)
{
  PlateShot shot;
  shot.T_camera_plate = plateFacingCamera(1.5);
  const int visible = countTarget(renderPlateShot(shot));
  ASSERT_GT(visible, 1000);

  // a box at 0.8 m ahead whose right face (world y = 0) runs along the optical axis: hides the image's left half
  BoxObstacle box;
  box.x = 0.8;
  box.y = 0.5;
  box.size_x = 0.4;
  box.size_y = 1.0;
  box.height = 1.0;
  shot.obstacles = { box };
  PlateGroundTruth gt;
  const RgbaImage img = renderPlateShot(shot, &gt);
  int left = 0, right = 0;
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u)
      if (isTarget(img.pixel(u, v)))
        (u < 320 ? left : right)++;
  EXPECT_EQ(left, 0) << "target pixels left of the box edge must be hidden";
  EXPECT_NEAR(right, visible / 2, visible * 0.05);
  // the box itself shows there (brownish, not background grey)
  const std::uint8_t* p = img.pixel(300, 240);
  EXPECT_FALSE(p[0] == 128 && p[1] == 128 && p[2] == 128);
  EXPECT_GT(p[0], p[2]);

  // the same box behind the plate hides nothing
  shot.obstacles[0].x = 3.0;
  EXPECT_EQ(countTarget(renderPlateShot(shot)), visible);
}

TEST(RenderImage, OtherVehiclesPlatesShowAndAreOccludedToo)
{
  PlateShot shot;
  shot.T_camera_plate = plateFacingCamera(1.5);
  Scene scene;
  FrameInput f;
  plateShotScene(shot, &scene, &f);
  Renderer r(shot.camera, scene);
  RgbaImage img;
  img.width = 640;
  img.height = 480;
  img.step = 2560;
  img.data.resize(2560 * 480);
  r.render(f, img.data.data(), 640, 480, 2560);
  const int alone = countTarget(img);
  // a second plate beside the first: twice the target pixels
  f.other_plates_in_world = { f.T_world_camera * plateFacingCamera(1.5, 0.0, 0.0, 0.0, 0.3) };
  r.render(f, img.data.data(), 640, 480, 2560);
  EXPECT_NEAR(countTarget(img), 2 * alone, 0.02 * alone);
  // one straight behind the first (smaller in the image) is hidden by it
  f.other_plates_in_world = { f.T_world_camera * plateFacingCamera(3.0) };
  r.render(f, img.data.data(), 640, 480, 2560);
  EXPECT_EQ(countTarget(img), alone);
  // one straight in front, at half the distance, covers the tracked plate: four times its area, all of it the near plate's
  f.other_plates_in_world = { f.T_world_camera * plateFacingCamera(0.75) };
  r.render(f, img.data.data(), 640, 480, 2560);
  EXPECT_NEAR(countTarget(img), 4 * alone, 0.05 * 4 * alone);
}

TEST(RenderImage, LightingGainMultipliesTheImage)
{
  PlateShot shot;
  const RgbaImage full = renderPlateShot(shot);
  shot.gain = 0.4;
  const RgbaImage dim = renderPlateShot(shot);
  // background 128 -> 51.2, target (230, 40, 140) -> (92, 16, 56)
  EXPECT_EQ(dim.pixel(10, 10)[0], 51);
  const std::uint8_t* t = dim.pixel(320, 240);
  EXPECT_EQ(t[0], 92);
  EXPECT_EQ(t[1], 16);
  EXPECT_EQ(t[2], 56);
  EXPECT_EQ(t[3], 255);
  for (int k = 0; k < 2000; ++k)
  {
    const int u = (k * 37) % 640, v = (k * 101) % 480;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(dim.pixel(u, v)[c], 0.4 * full.pixel(u, v)[c], 0.51 + 0.4 * 0.5);
  }
  shot.gain = 3.0;  // saturates, never wraps
  EXPECT_EQ(renderPlateShot(shot).pixel(320, 240)[0], 255);
}

TEST(RenderImage, NoiseHasTheRequestedStatistics)
{
  for (double sigma : { 2.0, 8.0 })
  {
    PlateShot shot;
    shot.plate.width_m = 1e-4;  // keep the plate out of the statistics
    shot.plate.height_m = 1e-4;
    shot.plate.border_m = 0.0;
    shot.noise_std = sigma;
    shot.seed = 7;
    const RgbaImage img = renderPlateShot(shot);
    double s = 0, s2 = 0, within = 0;
    long n = 0;
    for (int v = 0; v < img.height; ++v)
      for (int u = 0; u < img.width; ++u)
        for (int c = 0; c < 3; ++c)
        {
          const double e = img.pixel(u, v)[c] - 128.0;
          s += e;
          s2 += e * e;
          within += (std::fabs(e) < sigma) + 0.5 * (std::fabs(e) == sigma);  // half the boundary bin
          ++n;
        }
    const double mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
    const double expected_sd = std::sqrt(sigma * sigma + 1.0 / 12.0);  // plus rounding to grey levels
    EXPECT_NEAR(mean, 0.0, 0.02) << "sigma " << sigma;
    EXPECT_NEAR(sd, expected_sd, 0.01 * expected_sd) << "sigma " << sigma;
    if (sigma > 4)
    {
      EXPECT_NEAR(within / n, 0.6827, 0.02) << "Gaussian: 68 % within one sigma";
    }
    EXPECT_EQ(img.pixel(5, 5)[3], 255);
  }
}

TEST(RenderImage, SameSeedAndFrameGiveTheSameImage)
{
  PlateShot shot;
  shot.background = PlateShot::Background::Distractors;
  shot.noise_std = 2.0;
  shot.seed = 3;
  shot.frame_index = 10;
  const RgbaImage a = renderPlateShot(shot), b = renderPlateShot(shot);
  EXPECT_EQ(a.data, b.data);
  shot.frame_index = 11;
  EXPECT_NE(renderPlateShot(shot).data, a.data) << "the noise must change from frame to frame";
  shot.frame_index = 10;
  shot.seed = 4;
  EXPECT_NE(renderPlateShot(shot).data, a.data) << "the noise must depend on the seed";
}

TEST(RenderImage, StaticLayerIsCachedAndStillCorrect)
{
  PlateShot shot;
  shot.background = PlateShot::Background::Distractors;
  Scene scene;
  FrameInput f;
  plateShotScene(shot, &scene, &f);
  Renderer r(shot.camera, scene);
  std::vector<std::uint8_t> a(640 * 480 * 4), b(a.size()), c(a.size());
  r.render(f, a.data(), 640, 480, 2560);
  EXPECT_FALSE(r.lastStats().static_cached);
  // the plate moves, the camera does not: the static layer is stored (from the second frame at a
  // pose) and reused (from the third), and the image equals a fresh render
  f.T_world_plate.translation().y() += 0.1;
  r.render(f, b.data(), 640, 480, 2560);
  EXPECT_FALSE(r.lastStats().static_cached) << "second frame at this pose: drawn and stored";
  f.T_world_plate.translation().y() += 0.1;
  r.render(f, b.data(), 640, 480, 2560);
  EXPECT_TRUE(r.lastStats().static_cached) << "third frame at this pose: from the cache";
  Renderer fresh(shot.camera, scene);
  fresh.render(f, c.data(), 640, 480, 2560);
  EXPECT_EQ(b, c);
  EXPECT_NE(a, b);
  // a camera that moves is drawn afresh, and the cache is forgotten
  f.T_world_camera.translation().x() += 0.01;
  r.render(f, b.data(), 640, 480, 2560);
  EXPECT_FALSE(r.lastStats().static_cached);
  r.render(f, b.data(), 640, 480, 2560);
  EXPECT_FALSE(r.lastStats().static_cached);
  Renderer fresh2(shot.camera, scene);
  fresh2.render(f, c.data(), 640, 480, 2560);
  EXPECT_EQ(b, c);
}

TEST(RenderImage, GlareIsTheLampsHighlightFallingWithTheSquareOfItsDistance)
{
  // the plate 1.5 m ahead faces the camera; a lamp straight behind the camera is in the mirror
  // direction of the plate's centre (half vector = normal): the centre pixel gains the whole peak,
  // gloss_strength at gloss_distance_m, a quarter of it at twice that distance, nothing behind the plate
  PlateShot shot;
  shot.plate.gloss_strength = 40.0;
  shot.plate.gloss_exponent = 30.0;
  shot.plate.gloss_distance_m = 2.5;
  Scene scene;
  FrameInput f;
  plateShotScene(shot, &scene, &f);
  const Eigen::Vector3d plate_centre = f.T_world_plate.translation();
  const Eigen::Vector3d towards_camera = (f.T_world_camera.translation() - plate_centre).normalized();
  auto centreGreen = [&](double lamp_distance_m) {
    Scene lit = scene;
    lit.lamp = plate_centre + lamp_distance_m * towards_camera;
    Renderer r(shot.camera, lit);
    std::vector<std::uint8_t> img(640 * 480 * 4);
    r.render(f, img.data(), 640, 480, 2560);
    return static_cast<double>(img[240 * 2560 + 4 * 320 + 1]);
  };
  const double matte = 40.0;  // the target's green
  EXPECT_NEAR(centreGreen(2.5) - matte, 40.0, 1.0);
  EXPECT_NEAR(centreGreen(5.0) - matte, 10.0, 1.0);
  EXPECT_NEAR(centreGreen(1.25) - matte, 160.0, 1.0);
  Scene behind = scene;  // a lamp behind the plate lights only its back: the coloured face stays matte
  behind.lamp = plate_centre - 2.5 * towards_camera;
  Renderer r(shot.camera, behind);
  std::vector<std::uint8_t> img(640 * 480 * 4);
  r.render(f, img.data(), 640, 480, 2560);
  EXPECT_EQ(img[240 * 2560 + 4 * 320 + 1], 40);
  shot.plate.gloss_distance_m = 0.0;
  plateShotScene(shot, &scene, &f);
  EXPECT_THROW(scene.validate(), std::invalid_argument);
}

TEST(RenderImage, TexturedBackgroundHasTextureAndDistractorHues)
{
  PlateShot shot;
  shot.background = PlateShot::Background::Textured;
  const RgbaImage img = renderPlateShot(shot);
  // the floor (lower rows) is not flat: tiles, grout, speckle
  double s = 0, s2 = 0;
  int n = 0;
  for (int v = 400; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
    {
      const double g = img.pixel(u, v)[1];
      s += g;
      s2 += g * g;
      ++n;
    }
  EXPECT_GT(std::sqrt(s2 / n - (s / n) * (s / n)), 3.0);

  Backdrop room;
  const Rgb target{ 230.f, 40.f, 140.f };
  const double th = hueDeg(target);
  const auto patches = makeDistractors(room, target, 12, 1);
  ASSERT_EQ(patches.size(), 12u);
  int family = 0;
  for (const auto& p : patches)
  {
    double dh = std::fabs(hueDeg(p.colour) - th);
    dh = std::min(dh, 360.0 - dh);
    EXPECT_GT(dh, 20.0) << "no distractor may have the target's hue";
    family += dh < 45.0;
    EXPECT_GT(p.z1, p.z0);
    EXPECT_GT(p.s1, p.s0);
  }
  EXPECT_GE(family, 4) << "some distractors must be in the target's hue family";
  // distractors show up in the image
  shot.background = PlateShot::Background::Distractors;
  EXPECT_NE(renderPlateShot(shot).data, img.data);
}

TEST(RenderImage, RenderAllocatesNothingOnceWarm)
{
  // a follower driving in a textured room with an obstacle, the leader's body and plate, another
  // vehicle: after a few frames, render() takes no memory, moving or standing still
  Scene scene;
  scene.backdrop.min_x = -4.0;
  scene.backdrop.max_x = 9.5;
  scene.backdrop.min_y = -4.0;
  scene.backdrop.max_y = 7.0;
  scene.backdrop.patches = makeDistractors(scene.backdrop, scene.plate.colour, 6, 4);
  BoxObstacle box;
  box.x = 4.0;
  box.y = 1.5;
  box.size_x = 0.8;
  box.size_y = 0.8;
  box.height = 0.8;
  scene.obstacles.push_back(box);
  Renderer r(PinholeCamera(), scene);
  const CameraMount mount;
  const PlanarPose leader{ 1.5, 0.0, 0.0 }, other{ 3.0, 0.3, 0.1 };
  FrameInput f;
  f.T_world_plate = plateInWorld(leader, mount.z, Eigen::Vector3d::Zero());
  f.vehicle_boxes = leaderBody(leader, mount.z - 0.045, mount.z);
  f.other_plates_in_world = { plateInWorld(other, mount.z, Eigen::Vector3d::Zero()) };
  f.noise_std = 2.0;
  std::vector<std::uint8_t> buf(640 * 480 * 4);
  auto frame = [&](int k, bool moving) {
    f.T_world_camera = cameraInWorld(extrapolate({ 0.0, 0.0, 0.0 }, 0.3, 0.0, 0.2, moving ? k / 30.0 : 0.0), mount);
    f.frame_index = k;
    r.render(f, buf.data(), 640, 480, 2560);
  };
  for (int k = 0; k < 5; ++k)
    frame(k, true);
  frame(5, false);
  frame(6, false);
  const long before = g_allocations.load();
  for (int k = 7; k < 40; ++k)
    frame(k, k % 3 != 0);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in 33 frames after warming up";
}

TEST(RenderImage, BadInputIsAClearError)
{
  PlateShot shot;
  Scene scene;
  FrameInput f;
  plateShotScene(shot, &scene, &f);
  Renderer r(shot.camera, scene);
  std::vector<std::uint8_t> buf(640 * 480 * 4, 7);
  auto expectError = [&](auto&& call, const std::string& needle) {
    try
    {
      call();
      ADD_FAILURE() << "expected std::invalid_argument mentioning '" << needle << "'";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError([&] { r.render(f, nullptr, 640, 480, 2560); }, "null");
  expectError([&] { r.render(f, buf.data(), 640, 480, 2559); }, "step");
  expectError([&] { r.render(f, buf.data(), 320, 240, 1280); }, "320x240");
  FrameInput bad = f;
  bad.T_world_plate.translation().x() = std::nan("");
  expectError([&] { r.render(bad, buf.data(), 640, 480, 2560); }, "T_world_plate");
  bad = f;
  bad.gain = -1.0;
  expectError([&] { r.render(bad, buf.data(), 640, 480, 2560); }, "gain");
  bad = f;
  bad.noise_std = std::nan("");
  expectError([&] { r.render(bad, buf.data(), 640, 480, 2560); }, "noise_std");
  for (auto b : buf)
    ASSERT_EQ(b, 7) << "nothing is written on error";

  PinholeCamera cam;
  cam.fx = 0.0;
  expectError([&] { Renderer x(cam, scene); }, "camera.fx");
  Scene s2 = scene;
  s2.plate.width_m = std::nan("");
  expectError([&] { Renderer x(shot.camera, s2); }, "target.width");
  s2 = scene;
  s2.obstacles.push_back(BoxObstacle());
  s2.obstacles.back().size_y = -1;
  expectError([&] { Renderer x(shot.camera, s2); }, "obstacle.size_y");
  // a larger step (padded rows) is fine and leaves the padding alone
  std::vector<std::uint8_t> padded(480 * 2600, 9);
  EXPECT_NO_THROW(r.render(f, padded.data(), 640, 480, 2600));
  EXPECT_EQ(padded[2600 - 1], 9);
  EXPECT_EQ(padded[2560 - 1], 255);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
