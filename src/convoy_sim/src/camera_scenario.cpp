#include <convoy_sim/camera_scenario.h>

#include <algorithm>
#include <cmath>

namespace convoy_sim
{
namespace
{
Rgb rgbOf(const int c[3])
{
  return { static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]) };
}
}  // namespace

void fitRoom(const Scenario& s, double margin_m, Backdrop* room)
{
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  auto add = [&](double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  // the leader's path, integrated in 0.1 m steps
  double x = s.leader.start.x, y = s.leader.start.y, th = s.leader.start.yaw;
  add(x, y);
  for (const auto& seg : s.leader.path)
  {
    if (seg.kind == PathSegment::Kind::Straight)
    {
      x += seg.length_m * std::cos(th);
      y += seg.length_m * std::sin(th);
      add(x, y);
    }
    else if (seg.kind == PathSegment::Kind::Arc && seg.radius_m > 0.0)
    {
      const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(seg.angle_rad) * seg.radius_m / 0.1)));
      const double dth = seg.angle_rad / n, chord = 2.0 * seg.radius_m * std::sin(0.5 * std::fabs(dth));
      for (int k = 0; k < n; ++k)
      {
        x += chord * std::cos(th + 0.5 * dth);
        y += chord * std::sin(th + 0.5 * dth);
        th += dth;
        add(x, y);
      }
    }
  }
  for (const auto& f : s.followers)
    add(f.start.x, f.start.y);
  for (const auto& o : s.obstacles)
  {
    const double r = 0.5 * std::hypot(o.size_x, o.size_y);
    add(o.x - r, o.y - r);
    add(o.x + r, o.y + r);
  }
  room->min_x = x0 - margin_m;
  room->max_x = x1 + margin_m;
  room->min_y = y0 - margin_m;
  room->max_y = y1 + margin_m;
}

CameraSetup cameraSetupFromScenario(const Scenario& s, const std::string& follower)
{
  if (s.followers.empty())
    throw ScenarioError("followers: the scenario has no follower for the camera");
  bool found = follower.empty();
  for (const auto& f : s.followers)
    found = found || f.name == follower;
  if (!found)
  {
    std::string names;
    for (const auto& f : s.followers)
      names += (names.empty() ? "" : ", ") + f.name;
    throw ScenarioError("follower '" + follower + "' is not in the scenario (followers: " + names + ")");
  }
  CameraSetup c;
  c.scenario = s;
  c.camera.width = s.camera.width;
  c.camera.height = s.camera.height;
  c.camera.fx = s.camera.fx;
  c.camera.fy = s.camera.fy;
  c.camera.cx = s.camera.cx < 0.0 ? 0.5 * s.camera.width : s.camera.cx;
  c.camera.cy = s.camera.cy < 0.0 ? 0.5 * s.camera.height : s.camera.cy;
  c.mount.x = s.camera.mount_x;
  c.mount.y = s.camera.mount_y;
  c.mount.z = s.camera.mount_z;
  c.rate_hz = s.camera.rate_hz;
  c.noise_std = s.camera.noise_std;
  const Sensing& sensing = s.sensing;
  c.camera.distortion.k1 = sensing.distortion.k1;
  c.camera.distortion.k2 = sensing.distortion.k2;
  c.camera.distortion.p1 = sensing.distortion.p1;
  c.camera.distortion.p2 = sensing.distortion.p2;
  c.camera.distortion.k3 = sensing.distortion.k3;
  c.plate_tilt = Eigen::Vector3d(sensing.plate.tilt_roll_deg, sensing.plate.tilt_pitch_deg, 0.0) * (M_PI / 180.0);

  const Target& t = s.leader.target;
  c.scene.plate.width_m = t.width_m;
  c.scene.plate.height_m = t.height_m;
  c.scene.plate.border_m = t.border_m;
  c.scene.plate.colour = rgbOf(t.colour);
  c.scene.plate.border_colour = rgbOf(t.border_colour);
  c.scene.plate.gloss_strength = sensing.plate.glare_strength;
  c.scene.plate.gloss_exponent = sensing.plate.glare_exponent;
  c.scene.plate.gloss_distance_m = sensing.plate.glare_distance_m;
  c.scene.lamp = Eigen::Vector3d(sensing.plate.lamp_x, sensing.plate.lamp_y, sensing.plate.lamp_z);
  for (const auto& o : s.obstacles)
  {
    BoxObstacle b;
    b.x = o.x;
    b.y = o.y;
    b.yaw = o.yaw;
    b.size_x = o.size_x;
    b.size_y = o.size_y;
    b.height = o.height;
    c.scene.obstacles.push_back(b);
  }
  c.scene.backdrop.textured = s.background.texture;
  fitRoom(s, 4.0, &c.scene.backdrop);
  // `distractors` patches spread over the four walls by the seed
  c.scene.backdrop.patches = makeDistractors(c.scene.backdrop, c.scene.plate.colour, s.background.distractors,
                                             static_cast<std::uint64_t>(s.seed));
  // different followers get different noise; the same follower the same noise on every run
  std::uint64_t h = static_cast<std::uint64_t>(s.seed) * 1000003u;
  for (char ch : follower)
    h = h * 131u + static_cast<unsigned char>(ch);
  c.scene.noise_seed = h;
  c.jitter.roll_rad = s.target_jitter.roll_deg * M_PI / 180.0;
  c.jitter.pitch_rad = s.target_jitter.pitch_deg * M_PI / 180.0;
  c.jitter.yaw_rad = s.target_jitter.yaw_deg * M_PI / 180.0;
  c.jitter.period_s = s.target_jitter.period_s;
  c.jitter_seed = static_cast<std::uint64_t>(s.seed);
  return c;
}

FrameInput frameInput(const CameraSetup& s, const PlanarPose& self, const PlanarPose* target,
                      const std::vector<PlanarPose>& others, double t_s, std::uint64_t index, bool bodies)
{
  FrameInput in;
  in.T_world_camera = cameraInWorld(self, s.mount);
  const double plate_bottom = s.mount.z - 0.5 * s.scene.plate.height_m - s.scene.plate.border_m;
  in.plate_present = target != nullptr;
  if (target)
  {
    in.T_world_plate = plateInWorld(*target, s.mount.z, jitterAngles(s.jitter, t_s, s.jitter_seed) + s.plate_tilt);
    if (bodies)
      in.vehicle_boxes = leaderBody(*target, plate_bottom, s.mount.z);
  }
  for (const PlanarPose& o : others)
  {
    in.other_plates_in_world.push_back(plateInWorld(o, s.mount.z, s.plate_tilt));
    if (bodies)
      for (const BoxObstacle& b : leaderBody(o, plate_bottom, s.mount.z))
        in.vehicle_boxes.push_back(b);
  }
  in.gain = std::max(0.0, s.scenario.lightingGain(t_s));
  in.noise_std = s.noise_std;
  in.frame_index = index;
  return in;
}

}  // namespace convoy_sim
