// libFuzzer harness: the scenario parser (scenario.h) on arbitrary bytes.
// Contract: parseScenario either returns a scenario or throws ScenarioError (whose message names
// a key path or "(yaml)" / "(top level)"); any other exception escapes this harness and is a
// finding (libFuzzer reports an uncaught exception as a crash), as is a crash, a hang or UB.
// A scenario that parses holds only what docs/scenarios.md allows: every number finite and in its
// documented range, at least one follower with a plain, unique, non-reserved name, each following
// the leader or a follower listed before it, lighting times strictly increasing; and its
// lighting gain is finite and between the keys' extremes at any time.
#include <algorithm>
#include <cctype>
#include <set>
#include <string>

#include "convoy_fuzz.h"
#include "convoy_sim/scenario.h"

using namespace convoy_sim;

namespace
{
bool fin(double v)
{
  return std::isfinite(v);
}

void checkScenario(const Scenario& s)
{
  FUZZ_CHECK(fin(s.duration_s) && s.duration_s > 0.0, "duration %g", s.duration_s);
  // a rate factor in (0, 1000], or `max` (inf: as fast as the machine allows), which only lock-step has
  FUZZ_CHECK((fin(s.rate_factor) && s.rate_factor > 0.0 && s.rate_factor <= 1000.0) ||
                 (std::isinf(s.rate_factor) && s.rate_factor > 0.0 && s.lockstep),
             "rate factor %g (lockstep %d)", s.rate_factor, s.lockstep);
  FUZZ_CHECK(fin(s.pipeline_latency_s) && s.pipeline_latency_s >= 0.0, "pipeline latency %g", s.pipeline_latency_s);
  const Leader& l = s.leader;
  FUZZ_CHECK(fin(l.start.x) && fin(l.start.y) && fin(l.start.yaw), "leader start not finite");
  FUZZ_CHECK(l.mode == "path" || l.mode == "cmd_vel", "leader mode '%s'", l.mode.c_str());
  FUZZ_CHECK(l.mode == "path" || l.path.empty(), "cmd_vel leader with a path");
  for (const PathSegment& p : l.path)
  {
    switch (p.kind)
    {
      case PathSegment::Kind::Straight:
        FUZZ_CHECK(fin(p.length_m) && p.length_m != 0.0 && fin(p.speed_mps) && p.speed_mps > 0.0, "straight %g at %g",
                   p.length_m, p.speed_mps);
        break;
      case PathSegment::Kind::Arc:
        FUZZ_CHECK(fin(p.angle_rad) && p.angle_rad != 0.0 && fin(p.radius_m) && p.radius_m > 0.0 && fin(p.speed_mps) &&
                       p.speed_mps > 0.0,
                   "arc %g radius %g at %g", p.angle_rad, p.radius_m, p.speed_mps);
        break;
      case PathSegment::Kind::Stop:
        FUZZ_CHECK(fin(p.duration_s) && p.duration_s >= 0.0, "stop %g", p.duration_s);
        break;
    }
  }
  const Target& t = l.target;
  FUZZ_CHECK(fin(t.width_m) && t.width_m > 0 && fin(t.height_m) && t.height_m > 0 && fin(t.border_m) && t.border_m >= 0,
             "target %g x %g border %g", t.width_m, t.height_m, t.border_m);
  for (int i = 0; i < 3; ++i)
    FUZZ_CHECK(t.colour[i] >= 0 && t.colour[i] <= 255 && t.border_colour[i] >= 0 && t.border_colour[i] <= 255,
               "colour out of 0..255");

  FUZZ_CHECK(!s.followers.empty(), "no follower");
  std::set<std::string> names;
  for (const Follower& f : s.followers)
  {
    FUZZ_CHECK(!f.name.empty() && std::isalpha(static_cast<unsigned char>(f.name[0])) &&
                   std::all_of(f.name.begin(), f.name.end(),
                               [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }),
               "follower name '%s'", f.name.c_str());
    FUZZ_CHECK(f.name != "leader" && f.name != "world", "reserved follower name '%s'", f.name.c_str());
    FUZZ_CHECK(f.follows == "leader" || names.count(f.follows), "'%s' follows '%s'", f.name.c_str(), f.follows.c_str());
    FUZZ_CHECK(names.insert(f.name).second, "duplicate follower '%s'", f.name.c_str());
    FUZZ_CHECK(fin(f.start.x) && fin(f.start.y) && fin(f.start.yaw), "follower start not finite");
    FUZZ_CHECK(
        fin(f.follow_distance_m) && f.follow_distance_m > 0 && fin(f.forget_distance_m) && f.forget_distance_m > 0,
        "follow %g forget %g", f.follow_distance_m, f.forget_distance_m);
    const OdometryErrors& o = f.odometry;
    FUZZ_CHECK(std::fabs(o.wheel_radius_error_right) < 0.5 && std::fabs(o.wheel_radius_error_left) < 0.5 &&
                   o.slip_noise >= 0.0 && o.slip_noise < 1.0,
               "odometry errors out of range");
  }
  const Camera& c = s.camera;
  FUZZ_CHECK(
      c.width > 0 && c.height > 0 && fin(c.rate_hz) && c.rate_hz > 0 && fin(c.fx) && c.fx > 0 && fin(c.fy) && c.fy > 0,
      "camera %d x %d at %g Hz, f %g %g", c.width, c.height, c.rate_hz, c.fx, c.fy);
  FUZZ_CHECK(c.cx == -1.0 || (c.cx >= 0.0 && c.cx <= c.width), "cx %g", c.cx);
  FUZZ_CHECK(c.cy == -1.0 || (c.cy >= 0.0 && c.cy <= c.height), "cy %g", c.cy);
  FUZZ_CHECK(
      fin(c.noise_std) && c.noise_std >= 0 && fin(c.mount_x) && fin(c.mount_y) && fin(c.mount_z) && c.mount_z > 0,
      "camera noise %g mount (%g %g %g)", c.noise_std, c.mount_x, c.mount_y, c.mount_z);
  double gmin = 1.0, gmax = 1.0;
  for (std::size_t i = 0; i < s.lighting.size(); ++i)
  {
    const LightingKey& k = s.lighting[i];
    FUZZ_CHECK(fin(k.t_s) && k.t_s >= 0 && fin(k.gain) && k.gain >= 0, "lighting key %g %g", k.t_s, k.gain);
    FUZZ_CHECK(i == 0 || k.t_s > s.lighting[i - 1].t_s, "lighting times not increasing");
    gmin = i == 0 ? k.gain : std::min(gmin, k.gain);
    gmax = i == 0 ? k.gain : std::max(gmax, k.gain);
  }
  for (const Obstacle& b : s.obstacles)
    FUZZ_CHECK(fin(b.x) && fin(b.y) && fin(b.yaw) && fin(b.size_x) && b.size_x > 0 && fin(b.size_y) && b.size_y > 0 &&
                   fin(b.height) && b.height > 0,
               "obstacle out of range");
  const TargetJitter& j = s.target_jitter;
  for (double a : { j.roll_deg, j.pitch_deg, j.yaw_deg })
    FUZZ_CHECK(a >= 0.0 && a < 45.0, "jitter %g deg", a);
  FUZZ_CHECK(fin(j.period_s) && j.period_s > 0, "jitter period %g", j.period_s);
  FUZZ_CHECK(s.background.distractors >= 0 && s.background.distractors <= 100, "distractors %d",
             s.background.distractors);
  // the lighting gain between and beyond the keys
  const double probes[] = { -1.0, 0.0, 1e-300, 0.5, 1.0, 30.0, 1e9, std::numeric_limits<double>::infinity() };
  std::vector<double> times(std::begin(probes), std::end(probes));
  for (const LightingKey& k : s.lighting)
  {
    times.push_back(k.t_s);
    times.push_back(std::nextafter(k.t_s, 1e300));
  }
  for (double tt : times)
  {
    const double g = s.lightingGain(tt);
    FUZZ_CHECK(fin(g) && g >= gmin * (1 - 1e-12) && g <= gmax * (1 + 1e-12),
               "lighting gain %g at t %g, keys in [%g, %g]", g, tt, gmin, gmax);
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  try
  {
    s = parseScenario(text);
  }
  catch (const ScenarioError& e)
  {
    const std::string what = e.what();
    FUZZ_CHECK(!what.empty() && what.find(": ") != std::string::npos, "ScenarioError without a key path: '%s'",
               what.c_str());
    return 0;
  }
  checkScenario(s);
  return 0;
}
