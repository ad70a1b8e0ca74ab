// convoy_control_bench: the kinematic closed-loop evaluation of both control laws on the
// scenarios of benchmarkScenarios() (run with `./convoy bench control`). Prints a Markdown table;
// `--json FILE` also writes the numbers. Deterministic (fixed seeds).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "convoy_control/closed_loop_sim.h"

using convoy_control::ControlLaw;

int main(int argc, char** argv)
{
  std::string json_path;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc)
      json_path = argv[++i];
    else
    {
      std::fprintf(stderr, "usage: %s [--json FILE]\n", argv[0]);
      return 2;
    }
  }
  std::printf(
      "Kinematic closed loop (unicycle, 30 Hz, Table 6.1 gains, default limits; the desired point holds 10 s,\n"
      "then moves with the planner's 0.2 Hz speed filter; the follower starts 0.5 m behind it).\n"
      "'from settling': from the first instant the desired error is below 5 cm (DESIGN.md metric; 'never' =\n"
      "it never got there, max/RMS then show the final error); 'steady': the second half of the motion.\n\n");
  std::printf(
      "| scenario | law | settle (s) | max from settling (cm) | RMS from settling (cm) | steady max (cm) | "
      "steady RMS (cm) | final (cm) | max cross-track (cm) | max abs(th - th_p) (deg) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  std::string json = "[\n";
  bool first = true;
  for (const auto& sc : convoy_control::benchmarkScenarios())
  {
    for (ControlLaw law : { ControlLaw::SLIDING_MODE, ControlLaw::PATH_FRAME_SMC })
    {
      convoy_control::ControllerParams p;
      p.law = law;
      const auto r = convoy_control::runClosedLoop(sc, p);
      const double max_e = r.settled ? r.max_error_m : r.final_error_m;
      const double rms_e = r.settled ? r.rms_error_m : r.final_error_m;
      char settle[32];
      if (r.settled)
        std::snprintf(settle, sizeof settle, "%.1f", r.settle_time_s);
      else
        std::snprintf(settle, sizeof settle, "never");
      std::printf("| %s | %s | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f |\n", sc.name.c_str(),
                  convoy_control::lawName(law).c_str(), settle, 100 * max_e, 100 * rms_e, 100 * r.steady_max_error_m,
                  100 * r.steady_rms_error_m, 100 * r.final_error_m, 100 * r.max_cross_track_m,
                  r.max_heading_dev_rad * 180.0 / M_PI);
      char buf[768];
      std::snprintf(buf, sizeof buf,
                    "%s  {\"scenario\": \"%s\", \"law\": \"%s\", \"settled\": %s, \"settle_time_s\": %.3f, "
                    "\"max_error_m\": %.5f, \"rms_error_m\": %.5f, \"steady_max_error_m\": %.5f, "
                    "\"steady_rms_error_m\": %.5f, \"final_error_m\": %.5f, \"max_cross_track_m\": %.5f, "
                    "\"max_heading_dev_rad\": %.5f}",
                    first ? "" : ",\n", sc.name.c_str(), convoy_control::lawName(law).c_str(),
                    r.settled ? "true" : "false", r.settle_time_s, max_e, rms_e, r.steady_max_error_m,
                    r.steady_rms_error_m, r.final_error_m, r.max_cross_track_m, r.max_heading_dev_rad);
      json += buf;
      first = false;
    }
  }
  json += "\n]\n";
  if (!json_path.empty())
  {
    std::ofstream f(json_path);
    f << json;
    if (!f)
    {
      std::fprintf(stderr, "cannot write %s\n", json_path.c_str());
      return 1;
    }
  }
  return 0;
}
