#include "render_bench.h"

#include <convoy_sim/reference_renderer.h>
#include <convoy_sim/renderer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

namespace convoy_sim
{
namespace
{
// CPU time of this thread, ms: what a frame costs, independent of other processes on a busy machine
double cpuMs()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Timing
{
  double mean = 0, median = 0, p95 = 0;
};
Timing summarise(std::vector<double> v)
{
  Timing t;
  if (v.empty())
    return t;
  std::sort(v.begin(), v.end());
  for (double x : v)
    t.mean += x / static_cast<double>(v.size());
  t.median = v[v.size() / 2];
  t.p95 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
  return t;
}

struct Case
{
  std::vector<double> old_ms, new_ms, new_static_ms, new_dynamic_ms, new_output_ms;
  long differing_bytes = 0;
  int max_diff = 0;
};
}  // namespace

int runRenderBench(const RenderBenchSetup& s)
{
  ReferenceRenderer reference(s.camera, s.scene);
  Renderer renderer(s.camera, s.scene);
  const int w = s.camera.width, h = s.camera.height;
  const std::size_t bytes = static_cast<std::size_t>(4) * w * h;
  std::vector<std::uint8_t> old_img(bytes), new_img(bytes);

  auto run = [&](bool moving) {
    Case c;
    for (int k = 0; k < s.frames; ++k)
    {
      FrameInput f = s.frame;
      f.frame_index = static_cast<std::uint64_t>(k);
      if (moving)
        f.T_world_camera = cameraInWorld(extrapolate(s.follower, 0.3, 0.0, 0.2, k / s.rate_hz), s.mount);
      else
        f.T_world_plate.translation().y() += 0.001 * k;
      auto timeOld = [&] {
        const double t0 = cpuMs();
        reference.render(f, old_img.data(), w, h, 4u * w);
        c.old_ms.push_back(cpuMs() - t0);
      };
      auto timeNew = [&] {
        const double t0 = cpuMs();
        renderer.render(f, new_img.data(), w, h, 4u * w);
        c.new_ms.push_back(cpuMs() - t0);
        c.new_static_ms.push_back(renderer.lastStats().static_ms);
        c.new_dynamic_ms.push_back(renderer.lastStats().dynamic_ms);
        c.new_output_ms.push_back(renderer.lastStats().output_ms);
      };
      if (k % 2 == 0)
      {
        timeOld();
        timeNew();
      }
      else
      {
        timeNew();
        timeOld();
      }
      for (std::size_t i = 0; i < bytes; ++i)
        if (old_img[i] != new_img[i])
        {
          ++c.differing_bytes;
          c.max_diff = std::max(c.max_diff, std::abs(static_cast<int>(old_img[i]) - static_cast<int>(new_img[i])));
        }
    }
    return c;
  };
  const Case moving = run(true), still = run(false);

  std::printf(
      "render_frame bench: %s, %dx%d, %zu obstacles, %zu distractors, noise %.1f, %zu other vehicles, %d frames each\n",
      s.title.c_str(), w, h, s.scene.obstacles.size(), s.scene.backdrop.patches.size(), s.frame.noise_std,
      s.frame.other_plates_in_world.size(), s.frames);
  std::printf(
      "  CPU time per frame, ms (thread clock); old = ReferenceRenderer (the first renderer), new = Renderer;\n"
      "  the same frames, rendered by both in turn in this process\n");
  std::printf("                                 old: mean   p50   p95 |  new: mean   p50   p95 | old/new (means)\n");
  auto line = [](const char* name, const Case& c) {
    const Timing o = summarise(c.old_ms), n = summarise(c.new_ms);
    std::printf("    %-28s %9.2f %5.2f %5.2f | %9.2f %5.2f %5.2f | %5.1fx\n", name, o.mean, o.median, o.p95, n.mean,
                n.median, n.p95, n.mean > 0.0 ? o.mean / n.mean : 0.0);
  };
  line("follower moving (full frame)", moving);
  line("follower still (static cached)", still);
  auto stages = [](const char* name, const Case& c) {
    std::printf("    new, %s: static scene %.2f, moving things %.2f, sensor output %.2f (means)\n", name,
                summarise(c.new_static_ms).mean, summarise(c.new_dynamic_ms).mean, summarise(c.new_output_ms).mean);
  };
  stages("moving", moving);
  stages("still ", still);
  const long diff = moving.differing_bytes + still.differing_bytes;
  if (diff == 0)
    std::printf("  images: old and new identical, byte for byte, on all %d frames\n", 2 * s.frames);
  else
    std::printf("  images: old and new DIFFER in %ld bytes (max |difference| %d grey levels)\n", diff,
                std::max(moving.max_diff, still.max_diff));
  std::printf("  budget at %.0f Hz: %.1f ms\n", s.rate_hz, 1000.0 / s.rate_hz);
  return diff == 0 ? 0 : 1;
}

}  // namespace convoy_sim
