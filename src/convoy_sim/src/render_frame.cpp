// render_frame: one frame of a follower's simulated camera to a PNG, and the render benchmark.
//
//   render_frame [--scenario FILE] [--follower NAME] --leader X,Y,YAW --follower-pose X,Y,YAW
//                [--t T] [--gain G] [--noise STD] [--no-body] [--no-texture] [--other X,Y,YAW]... --out FILE.png
//   render_frame [--scenario FILE] [--follower NAME] [--leader ...] [--follower-pose ...] --bench N
//
// Poses are in the world frame (m, m, rad). --other adds another vehicle (body and plate, drawn, not
// tracked), e.g. the leader beyond the follower ahead in a convoy. Without --scenario the built-in defaults of scenario.h
// are used. --gain overrides the scenario's lighting at --t; --t also drives the plate jitter.
// --bench N renders N frames with the follower moving (static scene re-rendered every frame) and
// N with it standing still (static layer cached), each with the reference renderer and the renderer
// in use, and prints their CPU times side by side (render_bench.h). Without --leader the plate is on
// the vehicle the follower follows (scenario `follows`), and without --other the vehicles further
// ahead are drawn too.
#include <convoy_sim/camera_scenario.h>

#include "render_bench.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace convoy_sim;

namespace
{
int usage(const char* msg)
{
  std::cerr << "render_frame: " << msg << "\n"
            << "usage: render_frame [--scenario FILE] [--follower NAME] --leader X,Y,YAW --follower-pose X,Y,YAW\n"
            << "                    [--t T] [--gain G] [--noise STD] [--no-body] [--no-texture] [--other X,Y,YAW]...\n"
            << "                    (--out FILE.png | --bench N)\n";
  return 2;
}

bool parsePose(const std::string& s, PlanarPose* p)
{
  std::stringstream ss(s);
  char c1 = 0, c2 = 0;
  ss >> p->x >> c1 >> p->y >> c2 >> p->yaw;
  return !ss.fail() && c1 == ',' && c2 == ',' && ss.peek() == EOF;
}

}  // namespace

int main(int argc, char** argv)
{
  std::string scenario_file, follower, out;
  PlanarPose leader{ 1.5, 0.0, 0.0 }, follower_pose{ 0.0, 0.0, 0.0 };
  bool leader_given = false, follower_given = false, body = true, texture = true;
  double t = 0.0, gain = -1.0, noise = -1.0;
  int bench = 0;
  std::vector<PlanarPose> others;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc)
        throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    try
    {
      if (a == "--scenario") scenario_file = next();
      else if (a == "--follower") follower = next();
      else if (a == "--leader") { if (!parsePose(next(), &leader)) return usage("--leader wants X,Y,YAW"); leader_given = true; }
      else if (a == "--follower-pose") { if (!parsePose(next(), &follower_pose)) return usage("--follower-pose wants X,Y,YAW"); follower_given = true; }
      else if (a == "--other") { PlanarPose o; if (!parsePose(next(), &o)) return usage("--other wants X,Y,YAW"); others.push_back(o); }
      else if (a == "--t") t = std::stod(next());
      else if (a == "--gain") gain = std::stod(next());
      else if (a == "--noise") noise = std::stod(next());
      else if (a == "--no-body") body = false;
      else if (a == "--no-texture") texture = false;
      else if (a == "--out") out = next();
      else if (a == "--bench") bench = std::stoi(next());
      else if (a == "-h" || a == "--help") { usage("help"); return 0; }
      else return usage(("unknown argument " + a).c_str());
    }
    catch (const std::exception& e)
    {
      return usage(e.what());
    }
  }
  if (out.empty() && bench <= 0)
    return usage("give --out FILE.png or --bench N");

  try
  {
    Scenario scenario;
    if (!scenario_file.empty())
      scenario = loadScenario(scenario_file);
    else
    {
      Follower f;
      f.name = follower.empty() ? "follower0" : follower;
      scenario.followers.push_back(f);
    }
    if (follower.empty())
      follower = scenario.followers.front().name;
    CameraSetup s = cameraSetupFromScenario(scenario, follower);
    if (!follower_given)
      for (const auto& f : scenario.followers)
        if (f.name == follower)
          follower_pose = { f.start.x, f.start.y, f.start.yaw };
    if (!leader_given)
    {
      // the vehicle this follower's camera tracks (a convoy: the follower ahead), and, unless --other
      // is given, the vehicles further ahead as others in view
      auto startOf = [&](const std::string& name, std::string* follows) {
        for (const auto& f : scenario.followers)
          if (f.name == name)
          {
            *follows = f.follows;
            return PlanarPose{ f.start.x, f.start.y, f.start.yaw };
          }
        follows->clear();
        return PlanarPose{ scenario.leader.start.x, scenario.leader.start.y, scenario.leader.start.yaw };
      };
      std::string ahead;
      startOf(follower, &ahead);
      std::string next;
      leader = startOf(ahead, &next);
      const bool add_others = others.empty();
      for (int n = 0; add_others && !next.empty() && n < 64; ++n)
      {
        std::string after;
        others.push_back(startOf(next, &after));
        next = after;
      }
    }
    s.scene.backdrop.textured = texture;

    FrameInput in;
    in.T_world_camera = cameraInWorld(follower_pose, s.mount);
    in.T_world_plate = plateInWorld(leader, s.mount.z, jitterAngles(s.jitter, t, s.jitter_seed));
    if (body)
      in.vehicle_boxes = leaderBody(leader, s.mount.z - 0.5 * s.scene.plate.height_m - s.scene.plate.border_m, s.mount.z);
    for (const auto& o : others)
    {
      in.other_plates_in_world.push_back(plateInWorld(o, s.mount.z, Eigen::Vector3d::Zero()));
      if (body)
        for (const auto& b : leaderBody(o, s.mount.z - 0.5 * s.scene.plate.height_m - s.scene.plate.border_m, s.mount.z))
          in.vehicle_boxes.push_back(b);
    }
    in.gain = gain >= 0.0 ? gain : scenario.lightingGain(t);
    in.noise_std = noise >= 0.0 ? noise : s.noise_std;
    in.frame_index = static_cast<std::uint64_t>(std::llround(t * s.rate_hz));

    if (bench > 0)
    {
      RenderBenchSetup b;
      b.title = (scenario_file.empty() ? std::string("built-in scenario") : scenario.name) + ", " + follower;
      b.camera = s.camera;
      b.mount = s.mount;
      b.scene = s.scene;
      b.frame = in;
      b.follower = follower_pose;
      b.rate_hz = s.rate_hz;
      b.frames = bench;
      const int rc = runRenderBench(b);
      if (out.empty())
        return rc;
    }
    Renderer renderer(s.camera, s.scene);
    const int w = s.camera.width, h = s.camera.height;
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(4) * w * h);
    if (!out.empty())
    {
      const PlateGroundTruth gt = renderer.render(in, rgba.data(), w, h, 4u * w);
      cv::Mat m(h, w, CV_8UC4, rgba.data()), bgr;
      cv::cvtColor(m, bgr, cv::COLOR_RGBA2BGR);
      if (!cv::imwrite(out, bgr))
      {
        std::cerr << "render_frame: cannot write " << out << "\n";
        return 1;
      }
      std::printf("wrote %s: plate at (%.3f, %.3f, %.3f) m in the optical frame, inner area %.1f px^2, centroid (%.2f, %.2f) px%s\n",
                  out.c_str(), gt.T_camera_plate.translation().x(), gt.T_camera_plate.translation().y(),
                  gt.T_camera_plate.translation().z(), gt.inner_area_px, gt.inner_centroid_px.x(), gt.inner_centroid_px.y(),
                  gt.in_front ? "" : " (behind the camera)");
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "render_frame: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
