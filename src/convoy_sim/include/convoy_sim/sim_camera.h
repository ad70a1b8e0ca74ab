// One follower's simulated camera as a device (ROS-free: Eigen + std), with the imperfections of the
// scenario's sensing profile (docs/sensing.md): what the vehicle_sim nodelet publishes and what the
// sensing bench measures, from the same code.
//
//   convoy_sim::SimCamera cam(cameraSetupFromScenario(scenario, "follower0"));
//   convoy_sim::SimCameraFrame f = cam.render(self, &leader, {}, stamp_s, frame_index, true, buf, w, h, step);
//
// Per frame, stamped t (the world's frame instant; a camera driver stamps a frame when it receives it):
//  - the exposure's middle is t - latency - jitter (jitter uniform in +-stamp_jitter_s, a counter-based
//    draw of (seed, frame index));
//  - every vehicle is taken back to that instant from its state at t (its pose moved by its constant
//    body twist: exact for constant speeds, ~0.2 mm off at 0.3 m/s^2 over 40 ms);
//  - the camera on the vibrating mount: roll, pitch, yaw and height about the nominal mount, band-limited
//    noise whose std grows with the vehicle's speed (a sum of 8 sinusoids per axis, frequencies and
//    phases fixed by the seed: a function of time, so any frame can be rendered on its own);
//  - motion blur: the plates drawn at instants spread over the exposure (one per kBlurStepPx of their
//    image's motion, at most kMaxBlurSamples), the vehicle bodies at its middle, the static scene
//    blurred along the rows by the camera's turn;
//  - the sensor: auto-exposure gain, white balance, shot and read noise, defocus, analog bandwidth,
//    JPEG; the auto-exposure and white balance follow the previous frames' metering, so they are the
//    only state, and a run renders its frames in order (the world's lock-step does).
// Not thread-safe.
#pragma once

#include <convoy_sim/camera_model.h>
#include <convoy_sim/camera_scenario.h>
#include <convoy_sim/pan_joint.h>
#include <convoy_sim/renderer.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace convoy_sim
{
/// A vehicle at one instant: its true pose and body twist (forward speed m/s, turn rate rad/s).
struct VehicleMotion
{
  PlanarPose pose;
  double v = 0.0;
  double omega = 0.0;
};

/// What came with a rendered frame.
struct SimCameraFrame
{
  double exposure_mid_s = 0.0;  ///< the instant the image shows (the middle of its exposure), s
  double delay_s = 0.0;         ///< stamp - exposure_mid_s, s
  PlateGroundTruth truth;       ///< the plate as the image shows it: in the camera's true (vibrating) optical frame
  Eigen::Isometry3d mount_vibration = Eigen::Isometry3d::Identity();  ///< camera_link's offset from the nominal mount
  /// camera_optical_frame in the world at exposure_mid_s: the camera the image was drawn with (the
  /// vibrating mount, the pan), what the identity judge projects through (camera/pose_truth)
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  double analog_gain = 1.0;                                  ///< the auto-exposure's gain of this frame
  std::array<double, 3> white_balance{ { 1.0, 1.0, 1.0 } };  ///< R, G, B gains of this frame
  RenderStats stats;                                         ///< the renderer's, of this frame
};

class SimCamera
{
public:
  static constexpr int kMaxBlurSamples = 6;   ///< instants of an exposure at most
  static constexpr double kBlurStepPx = 1.0;  ///< the plates are drawn every this many px of their motion

  explicit SimCamera(const CameraSetup& setup);

  /// Renders the frame stamped t_s with index `index` into `data` (rgba8, row r at data + r * step):
  /// self and target (nullptr: no plate) and the other vehicles in view (bodies and plates, not
  /// tracked), each as the world has it at t_s. Throws std::invalid_argument as Renderer::render.
  SimCameraFrame render(const VehicleMotion& self, const VehicleMotion* target,
                        const std::vector<VehicleMotion>& others, double t_s, std::uint64_t index, bool bodies,
                        std::uint8_t* data, int width, int height, std::size_t step);

  /// The camera with its lens distortion: the CameraInfo to publish (K from fx..cy, D from distortion).
  const PinholeCamera& camera() const { return setup_.camera; }
  const CameraSetup& setup() const { return setup_; }
  /// stamp - exposure middle of frame `index` (latency + jitter), s.
  double delay(std::uint64_t index) const;
  /// The mount's vibration at time t_s for a vehicle at `speed_mps`: roll, pitch, yaw (rad) and height (m).
  Eigen::Vector4d vibration(double t_s, double speed_mps) const;
  /// Forgets the auto-exposure and white balance state (the next frame starts from gain 1).
  void reset();
  /// The camera on a pan joint (docs/pan.md): every instant of a frame is rendered with camera_link
  /// turned about its vertical axis by pan->angleAt(instant). nullptr (the default): a fixed camera,
  /// the frames exactly as without a pan unit. Not owned; must outlive the renders.
  void setPan(const PanJoint* pan) { pan_ = pan; }

private:
  /// The frame's geometry at instant tau, from the states at t.
  FrameInput instant(const VehicleMotion& self, const VehicleMotion* target, const std::vector<VehicleMotion>& others,
                     double t, double tau, std::uint64_t index, bool bodies, Eigen::Isometry3d* vibration) const;

  CameraSetup setup_;
  Renderer renderer_;
  std::uint64_t seed_ = 0;
  std::array<std::array<double, 8>, 4> freq_{}, phase_{};  ///< vibration: per axis, rad/s and rad
  bool have_state_ = false;
  double gain_ = 1.0;                               ///< auto-exposure
  std::array<double, 3> awb_{ { 1.0, 1.0, 1.0 } };  ///< automatic white balance (times the cast)
  double last_t_ = 0.0;
  std::vector<VehicleMotion> scratch_;
  const PanJoint* pan_ = nullptr;
};

}  // namespace convoy_sim
