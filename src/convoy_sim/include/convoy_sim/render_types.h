// What goes into one rendered frame and what comes out of it, shared by every renderer
// (renderer.h, reference_renderer.h). ROS-free: Eigen + std.
#pragma once

#include <convoy_sim/render_camera.h>
#include <convoy_sim/render_scene.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace convoy_sim
{
constexpr std::size_t kMaxExposureSamples = 16;  ///< FrameInput::exposure holds at most this many samples
constexpr double kMaxBlurSigmaPx = 8.0;          ///< largest defocus / analog-bandwidth sigma, px

/// The moving things at one instant of the exposure (motion blur, docs/sensing.md): the frame shows
/// the average of the moving things drawn at each sample, each with its own camera pose.
struct ExposureSample
{
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_plate = Eigen::Isometry3d::Identity();
  std::vector<BoxObstacle> vehicle_boxes;
  std::vector<Eigen::Isometry3d> other_plates_in_world;
};

/// The camera's imperfections beyond the lighting gain and the read noise (docs/sensing.md). The
/// defaults are the ideal camera of the first renderer (nothing of this is applied).
struct SensorEffects
{
  /// The camera's own gain (its auto-exposure's), already part of FrameInput::gain: the read noise
  /// (FrameInput::noise_std at gain 1) and the shot noise grow with it. >= 0.
  double analog_gain = 1.0;
  /// Photon shot noise: DN per photo-electron at analog gain 1. The noise variance of a pixel whose
  /// value is S (DN) is (analog_gain noise_std)^2 + analog_gain shot_noise S. >= 0.
  double shot_noise = 0.0;
  std::array<double, 3> white_balance{ { 1.0, 1.0, 1.0 } };  ///< per-channel gains R, G, B (a colour cast), > 0
  double defocus_px = 0.0;           ///< Gaussian sigma of the optics' blur (soft focus), px; before the noise
  double analog_bandwidth_px = 0.0;  ///< Gaussian sigma of a horizontal low-pass after the noise (analog video), px
  int jpeg_quality = 0;              ///< 1..100: every frame JPEG-compressed and decompressed (artefacts); 0: none
  bool metering = false;             ///< measure RenderStats::metered_mean (auto-exposure, white balance)
  /// Anything here differs from the ideal camera.
  bool active() const
  {
    return metering || analog_gain != 1.0 || shot_noise != 0.0 || white_balance[0] != 1.0 || white_balance[1] != 1.0 ||
           white_balance[2] != 1.0 || defocus_px != 0.0 || analog_bandwidth_px != 0.0 || jpeg_quality != 0;
  }
};

/// One frame to render.
struct FrameInput
{
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  ///< optical frame in the world
  bool plate_present = true;                                         ///< false: no plate in the scene
  Eigen::Isometry3d T_world_plate = Eigen::Isometry3d::Identity();   ///< plate frame P in the world
  /// Boxes that move with the vehicle carrying the plate (its body, the plate's mast; see
  /// leaderBody()); rendered every frame, occluding like obstacles. Empty: the plate floats.
  std::vector<BoxObstacle> vehicle_boxes;
  /// Plates of other vehicles in view (a convoy: the vehicles ahead of the one tracked), same
  /// PlateSpec, drawn exactly like the main plate and occluded the same way; no ground truth.
  std::vector<Eigen::Isometry3d> other_plates_in_world;
  double gain = 1.0;              ///< lighting gain, multiplies the image (>= 0)
  double noise_std = 0.0;         ///< Gaussian sensor noise std, grey levels (>= 0)
  std::uint64_t frame_index = 0;  ///< selects the noise of this frame
  /// Motion blur: the moving things (plates, vehicle boxes) at K instants spread evenly over the
  /// exposure (at its (k + 1/2) / K fractions), each drawn with its own camera pose, averaged; the
  /// static scene is drawn from T_world_camera and blurred along the rows by the camera's turn over
  /// the exposure (K / (K - 1) times its turn from the first sample to the last). Empty
  /// (or one sample): an instantaneous exposure of the fields above. The ground truth is always that
  /// of the fields above (the exposure's middle).
  std::vector<ExposureSample> exposure;
  /// A camera that is nearly level (a vibrating mount): draw the static scene (room, obstacles) from
  /// the level camera with the same position and heading, its pitch as a shift of the principal
  /// point's row and its roll left out, which keeps the room's fast path (docs/sensing.md: < 0.5 px
  /// in the room for 0.3 deg of pitch, ~1 px at the corners per 0.15 deg of roll); the moving things
  /// use the exact pose. false: the exact pose for everything.
  bool level_static_scene = false;
  SensorEffects sensor;  ///< shot noise, camera gain, white balance, defocus, analog bandwidth, JPEG
};

/// Analytic truth of the plate in one frame (nothing here is measured from the image).
struct PlateGroundTruth
{
  bool present = false;       ///< the frame had a plate
  bool in_front = false;      ///< every outer corner is in front of the camera (z > 1 mm)
  bool front_facing = false;  ///< the camera sees the coloured face (not the back)
  bool inside_image = false;  ///< every outer corner projects inside [-0.5, w-0.5] x [-0.5, h-0.5]
  /// Image positions are as drawn: with lens distortion, the distorted ones (the quadrilateral of the
  /// distorted corners; docs/sensing.md).
  /// Inner plate corners (px) in the order top-left, top-right, bottom-right, bottom-left as seen
  /// from the front: P-frame (0, +w/2, +h/2), (0, -w/2, +h/2), (0, -w/2, -h/2), (0, +w/2, -h/2).
  /// Valid when in_front.
  std::array<Eigen::Vector2d, 4> inner_corners_px;
  std::array<Eigen::Vector2d, 4> outer_corners_px;  ///< same for the outer edge of the border
  double inner_area_px = 0.0;  ///< area of the projected inner quadrilateral, px^2 (whole, not clipped to the image)
  Eigen::Vector2d inner_centroid_px{ 0, 0 };  ///< its area centroid (what a region tracker measures)
  Eigen::Vector2d centre_px{ 0, 0 };          ///< projection of the plate centre (differs slightly in perspective)
  Eigen::Isometry3d T_camera_plate = Eigen::Isometry3d::Identity();  ///< plate frame in the optical frame
};

/// Timings of the last render(): CPU time of the calling thread, ms, for the benchmark.
struct RenderStats
{
  /// Static scene (the copy out of the cache when it was reused). While the camera moves, Renderer
  /// sends each static row to the sensor as it is drawn, so this includes the output of the pixels
  /// outside the moving things' rectangle.
  double static_ms = 0.0;
  double dynamic_ms = 0.0;  ///< body and plate
  double output_ms = 0.0;   ///< gain, noise, write to the buffer (of what static_ms does not include)
  double optics_ms = 0.0;   ///< defocus blur of the composed frame (0 without it)
  double jpeg_ms = 0.0;     ///< JPEG compression and decompression (0 without it)
  bool static_cached = false;
  int exposure_samples = 1;     ///< instants the moving things were drawn at (motion blur)
  double static_blur_px = 0.0;  ///< length of the static scene's row blur (the camera's turn during the exposure)
  /// Mean value of each channel (R, G, B, DN, after gain and white balance, before noise) over every
  /// 4th pixel of every 4th row: the camera's own metering (auto-exposure, white balance).
  std::array<double, 3> metered_mean{ { 0.0, 0.0, 0.0 } };
};

/// The analytic truth of the plate of `in` seen through `camera` (what Renderer::groundTruth gives).
PlateGroundTruth plateGroundTruth(const PinholeCamera& camera, const PlateSpec& plate, const FrameInput& in);

/// The checks every renderer's render() makes before it writes anything: throws
/// std::invalid_argument for a null `data`, a size other than the camera's, step < 4 * width,
/// non-finite poses, a negative or non-finite gain or noise, or an invalid vehicle box.
void checkFrameArguments(const PinholeCamera& camera, const FrameInput& in, const std::uint8_t* data, int width,
                         int height, std::size_t step);

}  // namespace convoy_sim
