// The first renderer of the simulated camera, kept unchanged as the reference for the fast one
// (renderer.h): a straightforward per-pixel ray caster. Same interface and the same image model
// (see renderer.h); test_render_reference compares the two on many scenes and poses, and
// `render_frame --bench` times both on the same frames. Do not optimise it: its value is that
// it stays the plain, readable statement of what the image must be.
//
// Shares with Renderer only what has tests of its own: the frame checks and ground truth of
// render_types.h, the polygon coverage of pixel_coverage.h and the counter-based noise.
#pragma once

#include <convoy_sim/render_camera.h>
#include <convoy_sim/render_scene.h>
#include <convoy_sim/render_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace convoy_sim
{
class ReferenceRenderer
{
public:
  /// Validates camera and scene (std::invalid_argument naming the field on error).
  ReferenceRenderer(const PinholeCamera& camera, const Scene& scene);

  /// As Renderer::render.
  PlateGroundTruth render(const FrameInput& in, std::uint8_t* data, int width, int height, std::size_t step);
  PlateGroundTruth groundTruth(const FrameInput& in) const { return plateGroundTruth(camera_, scene_.plate, in); }

  const PinholeCamera& camera() const { return camera_; }
  const Scene& scene() const { return scene_; }
  const RenderStats& lastStats() const { return stats_; }
  void invalidateCache() { cache_valid_ = false; }

private:
  struct PixelRect  ///< inclusive pixel rectangle; empty when u1 < u0
  {
    int u0 = 0, v0 = 0, u1 = -1, v1 = -1;
    bool empty() const { return u1 < u0 || v1 < v0; }
    void unite(const PixelRect& o);
  };
  void renderStatic(const Eigen::Isometry3d& T_world_camera);
  PixelRect boxRect(const BoxObstacle& box, const Eigen::Isometry3d& T_world_camera) const;
  void renderBox(const BoxObstacle& box, const Eigen::Isometry3d& T_world_camera, const PixelRect& rect, float* rgb,
                 float* depth) const;
  PixelRect plateRect(const Eigen::Isometry3d& T_camera_plate) const;
  void renderPlate(const Eigen::Isometry3d& T_camera_plate, const PixelRect& rect);
  /// work_* inside `dirty`, static_* elsewhere -> gain, noise -> data
  void writeOutput(const FrameInput& in, const PixelRect& dirty, std::uint8_t* data, std::size_t step) const;

  PinholeCamera camera_;
  Scene scene_;
  std::vector<float> static_rgb_, static_depth_;  ///< cached static layer (depth along optical z)
  std::vector<float> work_rgb_, work_depth_;      ///< this frame's moving things, valid inside the dirty rectangle
  Eigen::Isometry3d cached_pose_ = Eigen::Isometry3d::Identity();
  bool cache_valid_ = false;
  RenderStats stats_;
};

}  // namespace convoy_sim
