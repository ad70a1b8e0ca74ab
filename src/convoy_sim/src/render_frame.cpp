// render_frame: one frame of a follower's simulated camera to a PNG, and the render benchmark.
//
//   render_frame [--scenario FILE] [--follower NAME] --leader X,Y,YAW --follower-pose X,Y,YAW
//                [--t T] [--gain G] [--noise STD] [--no-body] [--no-texture] [--other X,Y,YAW]...
//                [--realism clean|thesis_hardware] [--only EFFECT] [--speed V,OMEGA] [--leader-speed V,OMEGA]
//                [--warmup N] --out FILE.png
//   render_frame [--scenario FILE] [--follower NAME] [--leader ...] [--follower-pose ...] --bench N
//
// The frame is what the follower's camera device (SimCamera, docs/sensing.md) delivers with the
// scenario's sensing profile (--realism replaces it; --only EFFECT keeps just that effect of it on a
// clean camera), the follower driving at --speed (m/s, rad/s; vibration and motion blur) and the leader
// at --leader-speed, after --warmup frames (default 30) of the same view for the auto-exposure.
// Poses are in the world frame (m, m, rad). --other adds another vehicle (body and plate, drawn, not
// tracked), e.g. the leader beyond the follower ahead in a convoy. Without --scenario the built-in defaults of scenario.h
// are used. --gain overrides the scenario's lighting at --t; --t also drives the plate jitter.
// --bench N renders N frames with the follower moving (static scene re-rendered every frame) and
// N with it standing still (static layer cached), each with the reference renderer and the renderer
// in use, and prints their CPU times side by side (render_bench.h). Without --leader the plate is on
// the vehicle the follower follows (scenario `follows`), and without --other the vehicles further
// ahead are drawn too.
#include <convoy_sim/camera_scenario.h>
#include <convoy_sim/sim_camera.h>

#include "render_bench.h"
#include "sensing_bench.h"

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
            << "                    [--realism clean|thesis_hardware] [--only EFFECT] [--speed V,OMEGA]\n"
            << "                    [--leader-speed V,OMEGA] [--warmup N] (--out FILE.png | --bench N)\n";
  return 2;
}

bool parseTwist(const std::string& s, double* v, double* w)
{
  std::stringstream ss(s);
  char c = 0;
  ss >> *v >> c >> *w;
  return !ss.fail() && c == ',' && ss.peek() == EOF;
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
  int bench = 0, warmup = 30;
  std::string realism, only;
  double v_self = 0.0, w_self = 0.0, v_leader = 0.0, w_leader = 0.0;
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
      if (a == "--scenario")
        scenario_file = next();
      else if (a == "--follower")
        follower = next();
      else if (a == "--leader")
      {
        if (!parsePose(next(), &leader))
          return usage("--leader wants X,Y,YAW");
        leader_given = true;
      }
      else if (a == "--follower-pose")
      {
        if (!parsePose(next(), &follower_pose))
          return usage("--follower-pose wants X,Y,YAW");
        follower_given = true;
      }
      else if (a == "--other")
      {
        PlanarPose o;
        if (!parsePose(next(), &o))
          return usage("--other wants X,Y,YAW");
        others.push_back(o);
      }
      else if (a == "--t")
        t = std::stod(next());
      else if (a == "--gain")
        gain = std::stod(next());
      else if (a == "--noise")
        noise = std::stod(next());
      else if (a == "--no-body")
        body = false;
      else if (a == "--no-texture")
        texture = false;
      else if (a == "--out")
        out = next();
      else if (a == "--bench")
        bench = std::stoi(next());
      else if (a == "--realism")
        realism = next();
      else if (a == "--only")
        only = next();
      else if (a == "--warmup")
        warmup = std::stoi(next());
      else if (a == "--speed")
      {
        if (!parseTwist(next(), &v_self, &w_self))
          return usage("--speed wants V,OMEGA");
      }
      else if (a == "--leader-speed")
      {
        if (!parseTwist(next(), &v_leader, &w_leader))
          return usage("--leader-speed wants V,OMEGA");
      }
      else if (a == "-h" || a == "--help")
      {
        usage("help");
        return 0;
      }
      else
        return usage(("unknown argument " + a).c_str());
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
    // the reference bench compares with the first renderer, which knows only the clean camera
    auto load = [&](const std::string& profile) {
      Scenario sc;
      if (!scenario_file.empty())
        sc = loadScenario(scenario_file, profile);
      else
      {
        Follower f;
        f.name = follower.empty() ? "follower0" : follower;
        sc.followers.push_back(f);
        if (!profile.empty())
        {
          sc.realism = parseRealism(profile, "--realism");
          sc.sensing = sensingProfile(sc.realism);
          sc.camera = cameraProfile(sc.realism);
        }
      }
      return sc;
    };
    Scenario scenario = load(bench > 0 ? "clean" : realism);
    if (!only.empty())
      keepOnlyEffect(&scenario, realism.empty() ? kDefaultRealism : parseRealism(realism, "--realism"), only);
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
    if (noise >= 0.0)
      s.noise_std = noise;
    if (gain >= 0.0)
      s.scenario.lighting = { LightingKey{ 0.0, gain } };
    const std::uint64_t index = static_cast<std::uint64_t>(std::llround(t * s.rate_hz));

    if (bench > 0)
    {
      FrameInput in = frameInput(s, follower_pose, &leader, others, t, index, body);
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
      // the same scene through the camera device, clean, thesis_hardware and each effect alone
      SensingBenchSetup sb;
      sb.title = b.title;
      sb.scenario = load("clean");
      sb.follower = follower;
      sb.self = follower_pose;
      sb.target = leader;
      sb.others = others;
      sb.frames = bench;
      const int rc2 = runSensingBench(sb);
      if (out.empty())
        return rc != 0 ? rc : rc2;
    }
    SimCamera camera(s);
    const int w = s.camera.width, h = s.camera.height;
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(4) * w * h);
    if (!out.empty())
    {
      const VehicleMotion self{ follower_pose, v_self, w_self }, target{ leader, v_leader, w_leader };
      std::vector<VehicleMotion> other_motion;
      for (const auto& o : others)
        other_motion.push_back({ o, 0.0, 0.0 });
      SimCameraFrame f;
      for (int k = std::max(0, warmup); k >= 0; --k)  // the same view before it: the auto-exposure settles
        f = camera.render(self, &target, other_motion, t - k / s.rate_hz,
                          index >= static_cast<std::uint64_t>(k) ? index - k : 0, body, rgba.data(), w, h, 4u * w);
      const PlateGroundTruth& gt = f.truth;
      cv::Mat m(h, w, CV_8UC4, rgba.data()), bgr;
      cv::cvtColor(m, bgr, cv::COLOR_RGBA2BGR);
      if (!cv::imwrite(out, bgr))
      {
        std::cerr << "render_frame: cannot write " << out << "\n";
        return 1;
      }
      std::printf(
          "wrote %s (camera %s%s): plate at (%.3f, %.3f, %.3f) m in the optical frame, inner area %.1f px^2, "
          "centroid (%.2f, %.2f) px%s; gain %.2f, %d exposure samples, row blur %.1f px\n",
          out.c_str(), realismName(scenario.realism).c_str(), only.empty() ? "" : (" + " + only).c_str(),
          gt.T_camera_plate.translation().x(), gt.T_camera_plate.translation().y(), gt.T_camera_plate.translation().z(),
          gt.inner_area_px, gt.inner_centroid_px.x(), gt.inner_centroid_px.y(),
          gt.in_front ? "" : " (behind the camera)", f.analog_gain, f.stats.exposure_samples, f.stats.static_blur_px);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "render_frame: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
