#include <convoy_sim/camera_sim_params.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace convoy_sim
{
namespace
{
void require(bool ok, const std::string& name, double value, const char* range)
{
  if (!ok)
  {
    std::ostringstream os;
    os << "camera_sim parameter " << name << ": must be " << range << ", got " << value;
    throw std::invalid_argument(os.str());
  }
}
void requireName(const std::string& value, const std::string& name)
{
  if (value.empty())
    throw std::invalid_argument("camera_sim parameter " + name + ": must not be empty");
  if (value[0] == '/' && name.find("frame") != std::string::npos)
    throw std::invalid_argument("camera_sim parameter " + name + ": frame ids must not start with '/', got '" + value + "'");
}
}  // namespace

void CameraSimParams::validate() const
{
  requireName(follower, "follower");
  requireName(follower_truth_topic, "follower_truth_topic");
  requireName(leader_truth_topic, "leader_truth_topic");
  for (const auto& t : other_vehicle_topics)
    requireName(t, "other_vehicle_topics[]");
  requireName(base_frame, "base_frame");
  requireName(camera_frame, "camera_frame");
  requireName(optical_frame, "optical_frame");
  require(std::isfinite(setup.rate_hz) && setup.rate_hz > 0.0 && setup.rate_hz <= 1000.0, "rate_hz", setup.rate_hz,
          "in (0, 1000] Hz");
  require(std::isfinite(setup.noise_std) && setup.noise_std >= 0.0 && setup.noise_std <= 100.0, "noise_std",
          setup.noise_std, "in [0, 100] grey levels");
  require(std::isfinite(max_extrapolation_s) && max_extrapolation_s >= 0.0, "max_extrapolation_s", max_extrapolation_s,
          ">= 0 s");
  require(std::isfinite(pose_timeout_s) && pose_timeout_s > 0.0, "pose_timeout_s", pose_timeout_s, "> 0 s");
  require(std::isfinite(setup.mount.x) && std::isfinite(setup.mount.y), "mount_x/mount_y", setup.mount.x, "finite m");
  require(std::isfinite(setup.mount.z) && setup.mount.z > 0.0, "mount_z", setup.mount.z, "> 0 m");
  require(std::isfinite(setup.jitter.period_s) && setup.jitter.period_s > 0.0, "jitter period_s", setup.jitter.period_s,
          "> 0 s");
  setup.camera.validate();
  setup.scene.validate();
}

std::string CameraSimParams::describe() const
{
  std::ostringstream os;
  os << "camera_sim for '" << follower << "' (scenario " << (scenario_file.empty() ? "<built-in defaults>" : scenario_file)
     << "):\n  camera " << setup.camera.describe() << ", " << setup.rate_hz << " Hz, noise_std " << setup.noise_std
     << " grey levels\n  mount x " << setup.mount.x << " m, y " << setup.mount.y << " m, z " << setup.mount.z
     << " m; frames " << base_frame << " -> " << camera_frame << " -> " << optical_frame << "\n  plate "
     << setup.scene.plate.width_m << " x " << setup.scene.plate.height_m << " m, border " << setup.scene.plate.border_m
     << " m; " << setup.scene.obstacles.size() << " obstacles; " << setup.scene.backdrop.patches.size()
     << " distractors; room x [" << setup.scene.backdrop.min_x << ", " << setup.scene.backdrop.max_x << "] y ["
     << setup.scene.backdrop.min_y << ", " << setup.scene.backdrop.max_y << "] m\n  poses from " << follower_truth_topic
     << " and " << leader_truth_topic << " (+" << other_vehicle_topics.size() << " other vehicles), extrapolated up to "
     << max_extrapolation_s << " s";
  return os.str();
}

}  // namespace convoy_sim
