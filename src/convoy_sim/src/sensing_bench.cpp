#include "sensing_bench.h"

#include <convoy_sim/sim_camera.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>

namespace convoy_sim
{
namespace
{
double cpuMs()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Case
{
  std::string name;
  std::unique_ptr<SimCamera> camera;
  std::vector<double> total, static_ms, dynamic_ms, optics_ms, output_ms, jpeg_ms, samples;
};

double mean(const std::vector<double>& v)
{
  double s = 0.0;
  for (double x : v)
    s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double p95(std::vector<double> v)
{
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
}
}  // namespace

int runSensingBench(const SensingBenchSetup& s)
{
  std::vector<Case> cases;
  auto add = [&](const std::string& name, const Scenario& sc) {
    Case c;
    c.name = name;
    c.camera = std::make_unique<SimCamera>(cameraSetupFromScenario(sc, s.follower));
    cases.push_back(std::move(c));
  };
  Scenario clean = s.scenario;
  clean.realism = Realism::Clean;
  clean.sensing = sensingProfile(Realism::Clean);
  clean.camera.noise_std = cameraProfile(Realism::Clean).noise_std;
  add("clean", clean);
  Scenario thesis = clean;
  thesis.realism = Realism::ThesisHardware;
  thesis.sensing = sensingProfile(Realism::ThesisHardware);
  thesis.camera.noise_std = cameraProfile(Realism::ThesisHardware).noise_std;
  add("thesis_hardware", thesis);
  for (const std::string& e : sensingEffects())
  {
    Scenario one = clean;
    keepOnlyEffect(&one, Realism::ThesisHardware, e);
    add("clean + " + e, one);
  }
  const PinholeCamera& cam = cases.front().camera->camera();
  const int w = cam.width, h = cam.height;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(4) * w * h);
  const double rate = s.scenario.camera.rate_hz;
  for (int k = 0; k < s.frames; ++k)
  {
    const double t = k / rate;
    const VehicleMotion self{ extrapolate(s.self, 0.3, 0.0, 0.2, t), 0.3, 0.2 };
    const VehicleMotion target{ s.target, 0.0, 0.0 };
    std::vector<VehicleMotion> others;
    for (const auto& o : s.others)
      others.push_back({ o, 0.0, 0.0 });
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
      Case& c = cases[(i + static_cast<std::size_t>(k)) % cases.size()];  // rotate who goes first
      const double t0 = cpuMs();
      const SimCameraFrame f = c.camera->render(self, &target, others, t, static_cast<std::uint64_t>(k), true,
                                                img.data(), w, h, 4u * w);
      c.total.push_back(cpuMs() - t0);
      c.static_ms.push_back(f.stats.static_ms);
      c.dynamic_ms.push_back(f.stats.dynamic_ms);
      c.optics_ms.push_back(f.stats.optics_ms);
      c.output_ms.push_back(f.stats.output_ms);
      c.jpeg_ms.push_back(f.stats.jpeg_ms);
      c.samples.push_back(f.stats.exposure_samples);
    }
  }
  std::printf(
      "\nsensing bench (docs/sensing.md): %s, the camera device (SimCamera) with each profile, the follower\n"
      "  driving at 0.3 m/s and 0.2 rad/s past the standing target, %d frames each, CPU ms per frame (thread clock)\n",
      s.title.c_str(), s.frames);
  std::printf("  %-28s %6s %6s %7s | %6s %6s %6s %6s %6s | %7s\n", "camera", "mean", "p95", "+clean", "static",
              "moving", "optics", "sensor", "jpeg", "samples");
  const double base = mean(cases.front().total);
  for (const Case& c : cases)
    std::printf("  %-28s %6.2f %6.2f %+7.2f | %6.2f %6.2f %6.2f %6.2f %6.2f | %7.1f\n", c.name.c_str(), mean(c.total),
                p95(c.total), mean(c.total) - base, mean(c.static_ms), mean(c.dynamic_ms), mean(c.optics_ms),
                mean(c.output_ms), mean(c.jpeg_ms), mean(c.samples));
  std::printf(
      "  (+clean: the mean's difference from the clean camera; the effects' costs do not simply add: the optics\n"
      "   compose the frame once for defocus and analog bandwidth together)\n");
  return 0;
}

}  // namespace convoy_sim
