// scenario_check FILE [--json]: validates a scenario file (docs/scenarios.md).
// Exit 0 when it is valid (prints a one-line summary, or with --json the values tools need);
// exit 2 with one line "scenario_check: FILE: key.path: problem" when it is not.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "convoy_sim/scenario.h"

namespace
{
std::string quoted(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + "\"";
}
std::string rate(const convoy_sim::Scenario& s)
{
  return std::isinf(s.rate_factor) ? std::string("max") : std::to_string(s.rate_factor);
}
}  // namespace

int main(int argc, char** argv)
{
  std::string file;
  bool json = false;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--json") == 0)
      json = true;
    else if (file.empty() && argv[i][0] != '-')
      file = argv[i];
    else
    {
      std::cerr << "usage: scenario_check FILE.yaml [--json]" << std::endl;
      return 2;
    }
  }
  if (file.empty())
  {
    std::cerr << "usage: scenario_check FILE.yaml [--json]" << std::endl;
    return 2;
  }
  try
  {
    const convoy_sim::Scenario s = convoy_sim::loadScenario(file);
    if (!json)
    {
      std::cout << "ok: " << s.name << ": " << s.followers.size() << " follower(s), " << s.duration_s
                << " s of sim time at rate factor " << rate(s) << (s.lockstep ? ", lock-step" : ", free-running")
                << ", camera " << convoy_sim::realismName(s.realism) << std::endl;
      return 0;
    }
    std::cout << "{\"name\": " << quoted(s.name) << ", \"duration_s\": " << s.duration_s
              << ", \"rate_factor\": " << (std::isinf(s.rate_factor) ? "\"max\"" : std::to_string(s.rate_factor))
              << ", \"lockstep\": " << (s.lockstep ? "true" : "false")
              << ", \"realism\": " << quoted(convoy_sim::realismName(s.realism))
              << ", \"pipeline_latency_s\": " << s.pipeline_latency_s
              << ", \"pan\": " << (s.camera.pan.enabled ? "true" : "false") << ", \"seed\": " << s.seed
              << ", \"leader_mode\": " << quoted(s.leader.mode) << ", \"obstacles\": " << s.obstacles.size()
              << ", \"followers\": [";
    for (std::size_t i = 0; i < s.followers.size(); ++i)
    {
      const auto& f = s.followers[i];
      std::cout << (i ? ", " : "") << "{\"name\": " << quoted(f.name)
                << ", \"follow_distance\": " << f.follow_distance_m << ", \"forget_distance\": " << f.forget_distance_m
                << ", \"time_headway\": " << f.time_headway_s << ", \"controller\": " << quoted(f.controller)
                << ", \"follows\": " << quoted(f.follows) << "}";
    }
    std::cout << "]}" << std::endl;
    return 0;
  }
  catch (const convoy_sim::ScenarioError& e)
  {
    std::cerr << "scenario_check: " << file << ": " << e.what() << std::endl;
    return 2;
  }
}
