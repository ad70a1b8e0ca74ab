#include <convoy_sim/vehicle_sim_params.h>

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
    os << "vehicle_sim parameter " << name << ": must be " << range << ", got " << value;
    throw std::invalid_argument(os.str());
  }
}
void requireName(const std::string& value, const std::string& name)
{
  if (value.empty())
    throw std::invalid_argument("vehicle_sim parameter " + name + ": must not be empty");
  if (value[0] == '/' && name.find("frame") != std::string::npos)
    throw std::invalid_argument("vehicle_sim parameter " + name + ": frame ids must not start with '/', got '" + value +
                                "'");
}
}  // namespace

void VehicleSimParams::validate() const
{
  requireName(vehicle, "vehicle");
  requireName(target, "target");
  if (target == vehicle)
    throw std::invalid_argument("vehicle_sim parameter target: must be another vehicle than '" + vehicle + "'");
  requireName(state_topic, "state_topic");
  requireName(odom_topic, "odom_topic");
  for (const auto& f : { std::make_pair("odom_frame", odom_frame), std::make_pair("base_frame", base_frame),
                         std::make_pair("camera_frame", camera_frame), std::make_pair("optical_frame", optical_frame),
                         std::make_pair("world_frame", world_frame) })
    requireName(f.second, f.first);
  if (setup.scenario.camera.pan.enabled)
    requireName(pan_frame, "pan_frame");  // only a camera on a pan joint has one
  require(std::isfinite(setup.noise_std) && setup.noise_std >= 0.0 && setup.noise_std <= 100.0, "noise_std",
          setup.noise_std, "in [0, 100] grey levels");
  require(std::isfinite(setup.mount.x) && std::isfinite(setup.mount.y), "mount_x/mount_y", setup.mount.x, "finite m");
  require(std::isfinite(setup.mount.z) && setup.mount.z > 0.0, "mount_z", setup.mount.z, "> 0 m");
  require(std::isfinite(setup.jitter.period_s) && setup.jitter.period_s > 0.0, "jitter period_s", setup.jitter.period_s,
          "> 0 s");
  for (const auto& w :
       { std::make_pair("fault_camera_silent", std::make_pair(fault_camera_silent_from_s, fault_camera_silent_to_s)),
         std::make_pair("fault_odom_old", std::make_pair(fault_odom_old_from_s, fault_odom_old_to_s)) })
  {
    require(std::isfinite(w.second.first) && w.second.first >= 0.0, std::string(w.first) + "_from_s", w.second.first,
            ">= 0 s");
    require(std::isfinite(w.second.second) && w.second.second >= 0.0, std::string(w.first) + "_to_s", w.second.second,
            ">= 0 s (<= from: no fault)");
  }
  require(std::isfinite(fault_odom_age_s) && fault_odom_age_s >= 0.0 && fault_odom_age_s <= 1e6, "fault_odom_age_s",
          fault_odom_age_s, "in [0, 1e6] s");
  setup.camera.validate();
  setup.scene.validate();
}

std::string VehicleSimParams::describe() const
{
  std::ostringstream os;
  os << "vehicle_sim '" << vehicle << "' (scenario " << (scenario_file.empty() ? "<built-in defaults>" : scenario_file)
     << "): state from " << state_topic << "; odometry on " << odom_topic << " (" << odom_frame << " -> " << base_frame
     << ")";
  if (!camera)
    return os.str() + "; no camera";
  os << "\n  camera " << setup.camera.describe() << ", a frame whenever the world says so (" << setup.rate_hz
     << " Hz), noise_std " << setup.noise_std << " grey levels, tracking the plate of '" << target << "'"
     << "\n  mount x " << setup.mount.x << " m, y " << setup.mount.y << " m, z " << setup.mount.z << " m; frames "
     << base_frame << " -> " << camera_frame << " -> " << optical_frame << "\n  plate " << setup.scene.plate.width_m
     << " x " << setup.scene.plate.height_m << " m, border " << setup.scene.plate.border_m << " m; "
     << setup.scene.obstacles.size() << " obstacles; " << setup.scene.backdrop.patches.size()
     << " distractors; room x [" << setup.scene.backdrop.min_x << ", " << setup.scene.backdrop.max_x << "] y ["
     << setup.scene.backdrop.min_y << ", " << setup.scene.backdrop.max_y << "] m";
  if (fault_camera_silent_to_s > fault_camera_silent_from_s)
    os << "\n  FAULT: camera silent from " << fault_camera_silent_from_s << " s to " << fault_camera_silent_to_s
       << " s";
  if (fault_odom_old_to_s > fault_odom_old_from_s)
    os << "\n  FAULT: odometry stamped " << fault_odom_age_s << " s in the past from " << fault_odom_old_from_s
       << " s to " << fault_odom_old_to_s << " s";
  const Sensing& x = setup.scenario.sensing;
  os << "\n  sensing: realism " << realismName(setup.scenario.realism) << " (docs/sensing.md): exposure "
     << x.exposure_s << " s, latency " << x.latency_s << " +- " << x.stamp_jitter_s
     << " s, mount jitter at rest roll/pitch/yaw " << x.vibration.idle_roll_deg << "/" << x.vibration.idle_pitch_deg
     << "/" << x.vibration.idle_yaw_deg << " deg and height " << x.vibration.idle_height_m << " m, vibration ("
     << x.vibration.band_low_hz << "-" << x.vibration.band_high_hz << " Hz) roll/pitch/yaw "
     << x.vibration.roll_deg_per_mps << "/" << x.vibration.pitch_deg_per_mps << "/" << x.vibration.yaw_deg_per_mps
     << " deg and height " << x.vibration.height_m_per_mps << " m per m/s, distortion D [" << x.distortion.k1 << ", "
     << x.distortion.k2 << ", " << x.distortion.p1 << ", " << x.distortion.p2 << ", " << x.distortion.k3
     << "], shot noise " << x.shot_noise << " DN/e-, auto-exposure target " << x.auto_exposure.target_level
     << ", white balance R " << x.white_balance.red_gain << " B " << x.white_balance.blue_gain << ", defocus "
     << x.defocus_px << " px, analog bandwidth " << x.analog_bandwidth_px << " px, JPEG " << x.jpeg_quality
     << ", plate tilt " << x.plate.tilt_pitch_deg << "/" << x.plate.tilt_roll_deg << " deg, glare "
     << x.plate.glare_strength << " DN at " << x.plate.glare_distance_m << " m";
  return os.str();
}

}  // namespace convoy_sim
