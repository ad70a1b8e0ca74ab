// The camera device's benchmark (render_frame --bench N, second part; docs/sensing.md): CPU time per
// frame of SimCamera with the clean camera, the thesis_hardware profile and each of its effects alone,
// on the same moving frames.
#pragma once

#include <convoy_sim/camera_model.h>
#include <convoy_sim/scenario.h>

#include <string>
#include <vector>

namespace convoy_sim
{
struct SensingBenchSetup
{
  std::string title;
  Scenario scenario;  ///< the scene (its sensing is replaced per case)
  std::string follower;
  PlanarPose self, target;  ///< the first frame's follower and tracked vehicle
  std::vector<PlanarPose> others;
  int frames = 200;
};

/// The follower drives (0.3 m/s, 0.2 rad/s, as the render bench) past the standing target, every frame
/// rendered by each case's own SimCamera in turn; prints mean / p95 CPU ms and the stages. Returns 0.
int runSensingBench(const SensingBenchSetup& setup);

}  // namespace convoy_sim
