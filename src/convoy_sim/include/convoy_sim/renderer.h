// The simulated camera's renderer (ROS-free: Eigen + std). Renders an RGBA frame of the scene of
// render_scene.h through the pinhole camera of render_camera.h straight into a caller's buffer, and
// gives the analytic ground truth of the same frame.
//
//   convoy_sim::Renderer r(camera, scene);            // throws std::invalid_argument on bad input
//   convoy_sim::FrameInput in;                        // camera and plate poses, gain, noise, frame index
//   convoy_sim::PlateGroundTruth gt = r.render(in, msg.data.data(), w, h, msg.step);
//
// Image model, in order: the static scene (room, obstacles; cached while the camera stands still),
// the optional leader body box, the plate and its border (exact pixel coverage of the projected
// quadrilaterals, so area and centroid match the analytic projection; occluded per pixel by anything
// nearer), then value * gain, then additive Gaussian noise (std in grey levels, per channel, from a
// counter-based RNG: deterministic per (scene.noise_seed, frame_index)), rounded and clamped to 0..255.
// Alpha is 255. Not thread-safe (one Renderer per thread); render() allocates nothing once warm (the first frames).
//
// Pipeline (docs/camera.md, "Render time"): scene radiance in planar float rows ->
//   static scene: the room (a level camera's rows and columns filled in runs of one colour),
//     the obstacles (faces filled over their spans), a row at a time;
//   moving things over the dirty rectangle: vehicle boxes, plates (exact coverage);
//   sensor: gain, noise, quantisation -> rgba8.
// While the camera moves, each static row goes straight to the sensor (only the part under the
// dirty rectangle is kept, for the moving things): nothing is stored. On the second frame at one
// pose the static scene is stored, and from the third on it comes from that cache.
// A post-processing stage (optics: blur, distortion, motion blur) goes between the radiance and
// the sensor: it needs the whole frame, so it composes the static rows and the moving things into
// a full layer first and hands that to the sensor. Sensor-side effects (exposure, noise models,
// compression) go into the sensor stage (src/sensor_output.h).
// The image equals that of ReferenceRenderer (reference_renderer.h), the plain per-pixel ray
// caster it replaces, byte for byte; test_render_reference checks this.
#pragma once

#include <convoy_sim/pixel_coverage.h>
#include <convoy_sim/plate_shot.h>
#include <convoy_sim/render_camera.h>
#include <convoy_sim/render_scene.h>
#include <convoy_sim/render_types.h>

#include <cstddef>
#include <cstdint>
#include <memory>

namespace convoy_sim
{
class Renderer
{
public:
  /// Validates camera and scene (std::invalid_argument naming the field on error).
  Renderer(const PinholeCamera& camera, const Scene& scene);
  ~Renderer();
  Renderer(const Renderer& other);
  Renderer& operator=(const Renderer& other);
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  /// Renders into `data` (RGBA8, row r at data + r * step). width/height must equal the camera's
  /// and step >= 4 * width; otherwise, or for a null `data`, non-finite poses or a negative
  /// gain/noise, throws std::invalid_argument and writes nothing.
  PlateGroundTruth render(const FrameInput& in, std::uint8_t* data, int width, int height, std::size_t step);

  /// The analytic truth of a frame without rendering it.
  PlateGroundTruth groundTruth(const FrameInput& in) const;

  const PinholeCamera& camera() const;
  const Scene& scene() const;
  const RenderStats& lastStats() const;
  /// Forget the cached static layer (call after editing the scene by hand; not needed otherwise).
  void invalidateCache();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace convoy_sim
