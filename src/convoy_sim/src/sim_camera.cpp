#include <convoy_sim/sim_camera.h>

#include <algorithm>
#include <cmath>

namespace convoy_sim
{
namespace
{
/// splitmix64's finaliser: a counter-based draw of (seed, stream, index).
std::uint64_t mix(std::uint64_t z)
{
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
/// Uniform in [0, 1) from (seed, stream, index).
double uniform01(std::uint64_t seed, std::uint64_t stream, std::uint64_t index)
{
  const std::uint64_t z = mix(mix(seed * 0x9E3779B97F4A7C15ull + stream) ^
                              (index * 0xD1B54A32D192ED03ull + 0x5851F42D4C957F2Dull));
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}
constexpr std::uint64_t kStreamJitter = 0x7A11;
constexpr std::uint64_t kStreamVibration = 0x5EB1;

double headingOf(const Eigen::Isometry3d& T_world_camera)
{
  const Eigen::Vector3d d = T_world_camera.linear().col(2);
  return std::atan2(d.y(), d.x());
}
}  // namespace

SimCamera::SimCamera(const CameraSetup& setup)
  : setup_(setup), renderer_(setup.camera, setup.scene), seed_(setup.scene.noise_seed)
{
  // vibration: per axis 8 sinusoids, log-uniform frequencies over the band, uniform phases
  const Vibration& v = setup_.scenario.sensing.vibration;
  const double lo = std::max(1e-3, v.band_low_hz), hi = std::max(lo, v.band_high_hz);
  for (std::size_t a = 0; a < 4; ++a)
    for (std::size_t i = 0; i < 8; ++i)
    {
      const double u = uniform01(seed_, kStreamVibration, 16 * a + i);
      freq_[a][i] = 2.0 * M_PI * lo * std::pow(hi / lo, u);
      phase_[a][i] = 2.0 * M_PI * uniform01(seed_, kStreamVibration, 16 * a + 8 + i);
    }
}

void SimCamera::reset()
{
  have_state_ = false;
  gain_ = 1.0;
  awb_ = { { 1.0, 1.0, 1.0 } };
}

double SimCamera::delay(std::uint64_t index) const
{
  const Sensing& s = setup_.scenario.sensing;
  if (s.stamp_jitter_s <= 0.0)
    return s.latency_s;
  return s.latency_s + s.stamp_jitter_s * (2.0 * uniform01(seed_, kStreamJitter, index) - 1.0);
}

Eigen::Vector4d SimCamera::vibration(double t, double speed) const
{
  const Vibration& v = setup_.scenario.sensing.vibration;
  const double deg = M_PI / 180.0, s = std::fabs(speed);
  const double std_dev[4] = { (v.idle_roll_deg + v.roll_deg_per_mps * s) * deg,
                              (v.idle_pitch_deg + v.pitch_deg_per_mps * s) * deg,
                              (v.idle_yaw_deg + v.yaw_deg_per_mps * s) * deg,
                              v.idle_height_m + v.height_m_per_mps * s };
  Eigen::Vector4d out = Eigen::Vector4d::Zero();
  const double amplitude = std::sqrt(2.0 / 8.0);  // 8 sinusoids of this amplitude: unit variance
  for (std::size_t a = 0; a < 4; ++a)
  {
    if (std_dev[a] == 0.0)
      continue;
    double sum = 0.0;
    for (std::size_t i = 0; i < 8; ++i)
      sum += std::sin(freq_[a][i] * t + phase_[a][i]);
    out[static_cast<Eigen::Index>(a)] = std_dev[a] * amplitude * sum;
  }
  return out;
}

FrameInput SimCamera::instant(const VehicleMotion& self, const VehicleMotion* target,
                              const std::vector<VehicleMotion>& others, double t, double tau, std::uint64_t index,
                              bool bodies, Eigen::Isometry3d* vibration) const
{
  const double dt = tau - t;
  auto at = [dt](const VehicleMotion& m) { return extrapolate(m.pose, m.v, 0.0, m.omega, dt); };
  const PlanarPose self_tau = at(self);
  PlanarPose target_tau;
  if (target)
    target_tau = at(*target);
  std::vector<PlanarPose> others_tau;
  others_tau.reserve(others.size());
  for (const VehicleMotion& o : others)
    others_tau.push_back(at(o));
  FrameInput in = frameInput(setup_, self_tau, target ? &target_tau : nullptr, others_tau, tau, index, bodies);
  *vibration = Eigen::Isometry3d::Identity();
  if (pan_)
  {
    // world <- base <- camera_link turned by the pan at this instant <- optical
    Eigen::Isometry3d link_to_optical = Eigen::Isometry3d::Identity(), turn = Eigen::Isometry3d::Identity();
    link_to_optical.linear() = cameraLinkToOptical();
    turn.linear() = Eigen::AngleAxisd(pan_->angleAt(tau), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    in.T_world_camera = in.T_world_camera * link_to_optical.inverse() * turn * link_to_optical;
  }
  if (setup_.scenario.sensing.vibration.any())
  {
    // camera_link about the nominal mount: height, then yaw, pitch, roll (body axes: x forward, y left, z up)
    const Eigen::Vector4d j = this->vibration(tau, self.v);
    vibration->translation() = Eigen::Vector3d(0.0, 0.0, j[3]);
    vibration->linear() = (Eigen::AngleAxisd(j[2], Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(j[1], Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(j[0], Eigen::Vector3d::UnitX()))
                              .toRotationMatrix();
    Eigen::Isometry3d link_to_optical = Eigen::Isometry3d::Identity();
    link_to_optical.linear() = cameraLinkToOptical();
    // world <- base <- camera_link <- (vibration) <- optical
    in.T_world_camera = in.T_world_camera * link_to_optical.inverse() * (*vibration) * link_to_optical;
  }
  return in;
}

SimCameraFrame SimCamera::render(const VehicleMotion& self, const VehicleMotion* target,
                                 const std::vector<VehicleMotion>& others, double t_s, std::uint64_t index, bool bodies,
                                 std::uint8_t* data, int width, int height, std::size_t step)
{
  const Sensing& sx = setup_.scenario.sensing;
  SimCameraFrame out;
  out.delay_s = delay(index);
  out.exposure_mid_s = t_s - out.delay_s;
  const double mid = out.exposure_mid_s;
  FrameInput in = instant(self, target, others, t_s, mid, index, bodies, &out.mount_vibration);
  out.T_world_camera = in.T_world_camera;

  if (sx.exposure_s > 0.0)
  {
    // how far the moving things and the view move during the exposure decides how many instants it takes
    Eigen::Isometry3d unused;
    const FrameInput a = instant(self, target, others, t_s, mid - 0.5 * sx.exposure_s, index, bodies, &unused);
    const FrameInput b = instant(self, target, others, t_s, mid + 0.5 * sx.exposure_s, index, bodies, &unused);
    double motion_px = 0.0;
    if (target)
    {
      const Eigen::Vector3d pa = a.T_world_camera.inverse(Eigen::Isometry) * a.T_world_plate.translation();
      const Eigen::Vector3d pb = b.T_world_camera.inverse(Eigen::Isometry) * b.T_world_plate.translation();
      if (pa.z() > 0.05 && pb.z() > 0.05)
        motion_px = (setup_.camera.project(pa) - setup_.camera.project(pb)).norm();
    }
    double turn = headingOf(b.T_world_camera) - headingOf(a.T_world_camera);
    turn = std::atan2(std::sin(turn), std::cos(turn));
    const double view_px = setup_.camera.fx * std::fabs(turn);
    int k = static_cast<int>(std::ceil(motion_px / kBlurStepPx));
    if (view_px >= 0.5)
      k = std::max(k, 2);  // the row blur of the static scene is measured between the first and the last sample
    k = std::min(std::max(k, 1), kMaxBlurSamples);
    if (k >= 2)
    {
      in.exposure.resize(static_cast<std::size_t>(k));
      for (int i = 0; i < k; ++i)
      {
        const double tau = mid + sx.exposure_s * ((i + 0.5) / k - 0.5);
        FrameInput f = instant(self, target, others, t_s, tau, index, bodies, &unused);
        ExposureSample& e = in.exposure[static_cast<std::size_t>(i)];
        e.T_world_camera = f.T_world_camera;
        e.T_world_plate = f.T_world_plate;
        e.vehicle_boxes = std::move(f.vehicle_boxes);
        e.other_plates_in_world = std::move(f.other_plates_in_world);
      }
    }
  }
  in.level_static_scene = sx.vibration.any();

  // the sensor: the auto-exposure's gain on top of the lighting, the white balance, the noise model
  const bool ae = sx.auto_exposure.target_level > 0.0, awb = sx.white_balance.awb_time_constant_s > 0.0;
  SensorEffects& fx = in.sensor;
  fx.analog_gain = ae ? gain_ : 1.0;
  in.gain *= fx.analog_gain;
  fx.shot_noise = sx.shot_noise;
  fx.white_balance = { { sx.white_balance.red_gain * awb_[0], awb_[1], sx.white_balance.blue_gain * awb_[2] } };
  fx.defocus_px = sx.defocus_px;
  fx.analog_bandwidth_px = sx.analog_bandwidth_px;
  fx.jpeg_quality = sx.jpeg_quality;
  fx.metering = ae || awb;
  out.analog_gain = fx.analog_gain;
  out.white_balance = fx.white_balance;

  out.truth = renderer_.render(in, data, width, height, step);
  out.stats = renderer_.lastStats();

  // the camera's own control loops, from this frame's metering, for the next frame
  const std::array<double, 3>& m = out.stats.metered_mean;
  const double dt = have_state_ ? std::min(1.0, std::max(0.0, t_s - last_t_)) : 0.0;
  if (ae)
  {
    const AutoExposure& p = sx.auto_exposure;
    const double y = 0.299 * m[0] + 0.587 * m[1] + 0.114 * m[2];
    if (y > 1e-3)
    {
      // a first-order response from gain 1 at the first frame (a step would be a jump in the image)
      const double alpha = 1.0 - std::exp(-(have_state_ ? dt : 1.0 / setup_.rate_hz) / p.time_constant_s);
      gain_ = std::min(p.max_gain, std::max(p.min_gain, gain_ * std::pow(p.target_level / y, alpha)));
    }
  }
  if (awb && m[0] > 1e-3 && m[1] > 1e-3 && m[2] > 1e-3)
  {
    // grey world: red and blue towards the green mean
    const double alpha = 1.0 -
                         std::exp(-(have_state_ ? dt : 1.0 / setup_.rate_hz) / sx.white_balance.awb_time_constant_s);
    awb_[0] = std::min(4.0, std::max(0.25, awb_[0] * std::pow(m[1] / m[0], alpha)));
    awb_[2] = std::min(4.0, std::max(0.25, awb_[2] * std::pow(m[1] / m[2], alpha)));
  }
  have_state_ = true;
  last_t_ = t_s;
  return out;
}

}  // namespace convoy_sim
