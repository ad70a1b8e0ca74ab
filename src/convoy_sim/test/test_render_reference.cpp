// Renderer (the fast one) against ReferenceRenderer (the first, plain per-pixel ray caster) on
// many scenes and poses: the images must be the same bytes, so that an optimisation cannot change
// what the camera sees without this test saying where and by how much. Scenes: the plate shots
// of the accuracy tests, lab rooms like the scenarios' with a follower driving past the leader,
// a convoy with other vehicles, obstacles near and around the camera, a tilted camera (the general
// path), a camera outside the room, still cameras (the cached static layer), noise and gain.
#include <convoy_sim/camera_model.h>
#include <convoy_sim/reference_renderer.h>
#include <convoy_sim/renderer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace convoy_sim;

namespace
{
constexpr int kMaxAbsDiff = 0;         // grey levels: the fast renderer reproduces the reference exactly
constexpr double kAreaTolRel = 1e-12;  // plate coverage measured from the two images
constexpr double kCentroidTolPx = 1e-9;

struct Diff
{
  long bytes = 0;       ///< differing bytes
  int max_abs = 0;      ///< grey levels
  double mean_abs = 0;  ///< over all bytes
  int first_u = -1, first_v = -1;
  std::string describe() const
  {
    std::ostringstream os;
    os << bytes << " bytes differ, max |diff| " << max_abs << ", mean |diff| " << mean_abs;
    if (bytes > 0)
      os << ", first at pixel (" << first_u << ", " << first_v << ")";
    return os.str();
  }
};

Diff compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width)
{
  Diff d;
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const int e = std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
    if (e == 0)
      continue;
    if (d.bytes == 0)
    {
      d.first_u = static_cast<int>((i / 4) % width);
      d.first_v = static_cast<int>((i / 4) / width);
    }
    ++d.bytes;
    sum += e;
    d.max_abs = std::max(d.max_abs, e);
  }
  d.mean_abs = a.empty() ? 0.0 : sum / static_cast<double>(a.size());
  return d;
}

/// Coverage-weighted area and centroid of the target colour against a plain background (as in
/// test_render_projection), measured from an image.
void plateMoments(const std::vector<std::uint8_t>& img, int width, int height, const Rgb& target, const Rgb& other,
                  double* area, Eigen::Vector2d* centroid)
{
  const Eigen::Vector3d T(target.r, target.g, target.b), O(other.r, other.g, other.b), d = T - O;
  double a = 0, su = 0, sv = 0;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const std::uint8_t* p = &img[4 * (static_cast<std::size_t>(v) * width + u)];
      const double c = std::min(1.0, (Eigen::Vector3d(p[0], p[1], p[2]) - O).dot(d) / d.squaredNorm());
      if (c < 0.01)
        continue;
      a += c;
      su += c * u;
      sv += c * v;
    }
  *area = a;
  *centroid = a > 0 ? Eigen::Vector2d(su / a, sv / a) : Eigen::Vector2d(0, 0);
}

/// Renders `frames` with both renderers, one Renderer and one ReferenceRenderer for the sequence
/// (so that the static-layer cache of each is exercised), and expects the same bytes.
void expectSameImages(const PinholeCamera& camera, const Scene& scene, const std::vector<FrameInput>& frames,
                      const std::string& what)
{
  Renderer fast(camera, scene);
  ReferenceRenderer reference(camera, scene);
  const std::size_t bytes = static_cast<std::size_t>(4) * camera.width * camera.height;
  std::vector<std::uint8_t> a(bytes), b(bytes);
  for (std::size_t k = 0; k < frames.size(); ++k)
  {
    fast.render(frames[k], a.data(), camera.width, camera.height, 4u * camera.width);
    reference.render(frames[k], b.data(), camera.width, camera.height, 4u * camera.width);
    const Diff d = compare(a, b, camera.width);
    EXPECT_LE(d.max_abs, kMaxAbsDiff) << what << ", frame " << k << ": " << d.describe();
    if (k >= 2 && frames[k].T_world_camera.matrix() == frames[k - 1].T_world_camera.matrix() &&
        frames[k - 1].T_world_camera.matrix() == frames[k - 2].T_world_camera.matrix())
    {
      EXPECT_TRUE(fast.lastStats().static_cached) << what << ", frame " << k << ": the third frame at a pose is cached";
    }
  }
}

/// A lab room like a scenario's (fitRoom of camera_scenario.h: the path, the starts and the
/// obstacles with a 4 m margin), its distractors and one obstacle.
Scene labScene(std::uint64_t seed, bool obstacle)
{
  Scene s;
  s.noise_seed = seed;
  s.backdrop.min_x = -4.0;
  s.backdrop.max_x = 9.5;
  s.backdrop.min_y = -4.0;
  s.backdrop.max_y = 7.0;
  s.backdrop.patches = makeDistractors(s.backdrop, s.plate.colour, 6, seed);
  if (obstacle)
  {
    BoxObstacle box;
    box.x = 4.0;
    box.y = 1.5;
    box.size_x = 0.8;
    box.size_y = 0.8;
    box.height = 0.8;
    s.obstacles.push_back(box);
  }
  return s;
}

const CameraMount kMount{};

FrameInput vehicleFrame(const PlanarPose& follower, const PlanarPose& leader, const Scene& scene)
{
  FrameInput f;
  f.T_world_camera = cameraInWorld(follower, kMount);
  f.T_world_plate = plateInWorld(leader, kMount.z, Eigen::Vector3d::Zero());
  f.vehicle_boxes = leaderBody(leader, kMount.z - 0.5 * scene.plate.height_m - scene.plate.border_m, kMount.z);
  f.noise_std = 2.0;
  return f;
}
}  // namespace

TEST(RenderReference, ComparisonSeesASingleGreyLevel)
{
  // the check below can fail: one grey level in one byte is reported, with where it is
  std::vector<std::uint8_t> a(640 * 480 * 4, 100), b = a;
  b[4 * (7 * 640 + 5) + 1] = 101;
  const Diff d = compare(a, b, 640);
  EXPECT_EQ(d.bytes, 1);
  EXPECT_EQ(d.max_abs, 1);
  EXPECT_EQ(d.first_u, 5);
  EXPECT_EQ(d.first_v, 7);
}

TEST(RenderReference, PlateShotsOfTheAccuracyTests)
{
  struct Pose
  {
    double d, yaw_deg, pitch_deg, roll_deg, right, down;
  };
  const Pose poses[] = { { 1.5, 0, 0, 0, 0, 0 },         { 1.5, 45, 0, 0, 0, 0 },        { 1.0, 30, 5, -3, 0.1, -0.05 },
                         { 2.5, -60, 0, 8, -0.3, 0.05 }, { 0.6, 75, -6, 0, 0.05, 0.02 }, { 4.0, 20, 0, 0, 0.5, -0.1 },
                         { 0.3, 10, 0, 0, 0, 0 },        { 40.0, 0, 0, 0, 0.1, 0.05 },   { 1.5, 180, 0, 0, 0, 0 },
                         { 0.2, 85, 0, 0, 0, 0 } };
  for (const auto bg :
       { PlateShot::Background::Plain, PlateShot::Background::Textured, PlateShot::Background::Distractors })
  {
    for (const Pose& p : poses)
    {
      PlateShot shot;
      shot.background = bg;
      shot.noise_std = bg == PlateShot::Background::Plain ? 0.0 : 2.0;
      shot.T_camera_plate = plateFacingCamera(p.d, p.yaw_deg * M_PI / 180, p.pitch_deg * M_PI / 180,
                                              p.roll_deg * M_PI / 180, p.right, p.down);
      Scene scene;
      FrameInput frame;
      plateShotScene(shot, &scene, &frame);
      std::ostringstream what;
      what << "plate shot, background " << static_cast<int>(bg) << ", d " << p.d << " yaw " << p.yaw_deg;
      expectSameImages(shot.camera, scene, { frame }, what.str());
    }
  }
}

TEST(RenderReference, PlateAreaAndCentroidMeasureTheSameOnBoth)
{
  PlateShot shot;
  shot.plate.border_m = 0.0;
  shot.T_camera_plate = plateFacingCamera(1.2, 0.6, 0.1, -0.05, 0.08, -0.03);
  Scene scene;
  FrameInput frame;
  plateShotScene(shot, &scene, &frame);
  Renderer fast(shot.camera, scene);
  ReferenceRenderer reference(shot.camera, scene);
  std::vector<std::uint8_t> a(640 * 480 * 4), b(a.size());
  const PlateGroundTruth gt = fast.render(frame, a.data(), 640, 480, 2560);
  reference.render(frame, b.data(), 640, 480, 2560);
  double area_a, area_b;
  Eigen::Vector2d c_a, c_b;
  plateMoments(a, 640, 480, shot.plate.colour, scene.backdrop.plain_colour, &area_a, &c_a);
  plateMoments(b, 640, 480, shot.plate.colour, scene.backdrop.plain_colour, &area_b, &c_b);
  EXPECT_NEAR(area_a, area_b, kAreaTolRel * area_b);
  EXPECT_LT((c_a - c_b).norm(), kCentroidTolPx);
  // and both are the analytic projection (the accuracy bounds of test_render_projection)
  EXPECT_NEAR(area_a, gt.inner_area_px, 0.002 * gt.inner_area_px);
  EXPECT_LT((c_a - gt.inner_centroid_px).norm(), 0.05);
}

TEST(RenderReference, FollowerDrivingPastTheLeaderInALabRoom)
{
  // the frames of `render_frame --bench`: the follower drives off at 0.3 m/s, turning at 0.2 rad/s,
  // past the standing leader, so the body comes close, fills the view and goes out of it
  for (const bool obstacle : { true, false })
  {
    const Scene scene = labScene(4, obstacle);
    const PlanarPose follower{ 0.0, 0.0, 0.0 }, leader{ 1.5, 0.0, 0.0 };
    std::vector<FrameInput> frames;
    for (int k = 0; k < 200; k += 7)
    {
      FrameInput f = vehicleFrame(extrapolate(follower, 0.3, 0.0, 0.2, k / 30.0), leader, scene);
      f.frame_index = k;
      frames.push_back(f);
    }
    expectSameImages(PinholeCamera(), scene, frames, obstacle ? "driving past, with the obstacle" : "driving past");
  }
}

TEST(RenderReference, CornerAndObstacleViews)
{
  // headings all round, near walls and corners of the room, with the obstacle near and far,
  // including the camera right beside a box corner (a corner behind the camera)
  const Scene scene = labScene(4, true);
  std::vector<FrameInput> frames;
  const PlanarPose spots[] = { { 3.3, 1.0, 0.5 },  { 3.0, 0.7, 0.9 },  { 8.5, 6.0, 0.8 },   { -3.5, -3.5, -2.4 },
                               { 4.0, 0.95, 1.6 }, { 3.45, 1.5, 0.0 }, { 9.0, -3.0, -0.5 }, { 0.0, 0.0, 3.0 } };
  for (const auto& p : spots)
    for (double dyaw : { 0.0, 1.3, 2.9, -1.7 })
    {
      const PlanarPose cam{ p.x, p.y, p.yaw + dyaw };
      FrameInput f = vehicleFrame(cam, extrapolate(cam, 1.2, 0.0, 0.0, 1.0), scene);
      f.frame_index = frames.size();
      frames.push_back(f);
    }
  expectSameImages(PinholeCamera(), scene, frames, "corners and obstacle");
}

TEST(RenderReference, ConvoyWithOtherVehiclesAndLight)
{
  // follower1 sees follower0's plate with the leader beyond (and in front, and hidden), dimmed and bright
  const Scene scene = labScene(7, false);
  std::vector<FrameInput> frames;
  for (int k = 0; k < 12; ++k)
  {
    const PlanarPose f1{ 0.05 * k, 0.02 * k, 0.01 * k }, f0{ 1.5 + 0.04 * k, 0.1, 0.2 - 0.03 * k };
    FrameInput f = vehicleFrame(f1, f0, scene);
    const PlanarPose others[] = { { 3.0 + 0.1 * k, 0.35, 0.2 }, { 1.0, 0.0, 0.0 }, { 2.2, 0.1 - 0.05 * k, 0.4 } };
    for (const auto& o : others)
    {
      f.other_plates_in_world.push_back(plateInWorld(o, kMount.z, Eigen::Vector3d::Zero()));
      for (const auto& b : leaderBody(o, kMount.z - 0.5 * scene.plate.height_m - scene.plate.border_m, kMount.z))
        f.vehicle_boxes.push_back(b);
    }
    f.gain = 0.4 + 0.2 * k;
    f.noise_std = k % 3 == 0 ? 0.0 : 1.5 * k;
    f.frame_index = k;
    frames.push_back(f);
  }
  expectSameImages(PinholeCamera(), scene, frames, "convoy");
}

TEST(RenderReference, StillCameraUsesTheCacheAndStaysTheSame)
{
  const Scene scene = labScene(4, true);
  std::vector<FrameInput> frames;
  for (int k = 0; k < 10; ++k)
  {
    FrameInput f = vehicleFrame({ 0.0, 0.0, 0.0 }, { 1.5 + 0.02 * k, 0.01 * k, 0.05 * k }, scene);
    f.frame_index = k;
    frames.push_back(f);
  }
  expectSameImages(PinholeCamera(), scene, frames, "still camera");
}

TEST(RenderReference, TiltedUpsideDownAndOutsideCameras)
{
  // a camera that is not level takes the general path; one outside the room sees no walls
  const Scene scene = labScene(4, true);
  std::vector<FrameInput> frames;
  const PlanarPose base{ 0.5, 0.3, 0.4 };
  for (const Eigen::Vector3d& rpy : { Eigen::Vector3d(0.05, 0.0, 0.0), Eigen::Vector3d(0.0, -0.08, 0.0),
                                      Eigen::Vector3d(0.03, 0.1, -0.02), Eigen::Vector3d(M_PI, 0.0, 0.0) })
  {
    FrameInput f = vehicleFrame(base, { 1.9, 0.4, 0.3 }, scene);
    const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    f.T_world_camera.linear() = f.T_world_camera.linear() * tilt;
    frames.push_back(f);
  }
  FrameInput outside = vehicleFrame({ 12.0, 2.0, M_PI }, { 10.5, 2.0, M_PI }, scene);
  frames.push_back(outside);
  FrameInput above = vehicleFrame({ 2.0, 1.0, 0.3 }, { 3.5, 1.2, 0.3 }, scene);
  above.T_world_camera.translation().z() = 3.5;  // above the ceiling
  frames.push_back(above);
  expectSameImages(PinholeCamera(), scene, frames, "tilted / outside cameras");
}

TEST(RenderReference, OtherCamerasAndPlainRooms)
{
  // another size, focal lengths and principal point; a plain room; a small room with large tiles
  PinholeCamera cam;
  cam.width = 321;
  cam.height = 203;
  cam.fx = 400.0;
  cam.fy = 380.0;
  cam.cx = 150.3;
  cam.cy = 99.8;
  Scene scene = labScene(9, true);
  std::vector<FrameInput> frames;
  for (int k = 0; k < 6; ++k)
    frames.push_back(vehicleFrame({ 0.2 * k, 0.1 * k, 0.3 * k }, { 1.5 + 0.2 * k, 0.3 * k, 0.3 * k }, scene));
  expectSameImages(cam, scene, frames, "321x203 camera");
  scene.backdrop.textured = false;
  expectSameImages(cam, scene, frames, "plain room");
  Scene small = labScene(3, false);
  small.backdrop.min_x = -1.0;
  small.backdrop.max_x = 3.0;
  small.backdrop.min_y = -1.5;
  small.backdrop.max_y = 1.5;
  small.backdrop.tile_m = 1.3;
  small.backdrop.wall_height = 1.1;
  small.backdrop.patches = makeDistractors(small.backdrop, small.plate.colour, 12, 3);
  expectSameImages(PinholeCamera(), small, frames, "small room");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
