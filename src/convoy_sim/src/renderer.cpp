#include <convoy_sim/renderer.h>

#include "box_rasterizer.h"
#include "plate_rasterizer.h"
#include "radiance_layer.h"
#include "room_rasterizer.h"
#include "sensor_output.h"

#include <algorithm>
#include <ctime>
#include <utility>
#include <vector>

namespace convoy_sim
{
namespace
{
// CPU time of the calling thread (what a frame costs, whatever else runs on the machine)
struct Clock
{
  using time_point = double;
  static double now()
  {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
  }
};
double msSince(double t0) { return Clock::now() - t0; }
}  // namespace

struct Renderer::Impl
{
  PinholeCamera camera;
  Scene scene;
  detail::RoomRasterizer room;
  detail::BoxRasterizer boxes;
  detail::PlateRasterizer plates;
  detail::SensorOutput sensor;
  detail::RadianceLayer static_layer;  ///< room and obstacles, cached while the camera stands still
  detail::RadianceLayer work_layer;    ///< this frame's moving things, valid inside the dirty rectangle
  Eigen::Isometry3d cached_pose = Eigen::Isometry3d::Identity();
  bool cache_valid = false;
  RenderStats stats;
  // per-frame scratch, kept to allocate nothing after the first frame
  std::vector<detail::PixelRect> box_rects, other_rects;
  std::vector<std::pair<double, Eigen::Isometry3d>> others;

  Impl(const PinholeCamera& c, const Scene& s)
    : camera((c.validate(), c)), scene((s.validate(), s)), room(camera, scene.backdrop), boxes(camera),
      plates(camera, scene.plate), sensor(camera.width)
  {
    static_layer.resize(camera.width, camera.height);
    work_layer.resize(camera.width, camera.height);
  }

  void renderStatic(const Eigen::Isometry3d& T)
  {
    room.render(T, &static_layer);
    const detail::PixelRect image{ 0, 0, camera.width - 1, camera.height - 1 };
    for (const auto& box : scene.obstacles)
      boxes.draw(box, T, image, &static_layer);
  }

  PlateGroundTruth render(const FrameInput& in, std::uint8_t* data, int width, int height, std::size_t step)
  {
    checkFrameArguments(camera, in, data, width, height, step);

    auto t0 = Clock::now();
    stats = RenderStats();
    const bool same_pose = cache_valid && cached_pose.matrix() == in.T_world_camera.matrix();
    if (!same_pose)
    {
      renderStatic(in.T_world_camera);
      cached_pose = in.T_world_camera;
      cache_valid = true;
      stats.static_ms = msSince(t0);
    }
    stats.static_cached = same_pose;

    t0 = Clock::now();
    // moving things are drawn into the work layer over a copy of the static layer, only where they can be
    const PlateGroundTruth gt = plateGroundTruth(camera, scene.plate, in);
    box_rects.clear();
    detail::PixelRect dirty;
    for (const auto& b : in.vehicle_boxes)
    {
      box_rects.push_back(boxes.bounds(b, in.T_world_camera));
      dirty.unite(box_rects.back());
    }
    const detail::PixelRect plate_rect = in.plate_present ? plates.bounds(gt.T_camera_plate) : detail::PixelRect();
    dirty.unite(plate_rect);
    // other plates, farthest first
    others.clear();
    const Eigen::Isometry3d T_cam_world = in.T_world_camera.inverse(Eigen::Isometry);
    for (const auto& T_wp : in.other_plates_in_world)
    {
      const Eigen::Isometry3d T_cp = T_cam_world * T_wp;
      others.emplace_back(T_cp.translation().z(), T_cp);
    }
    std::sort(others.begin(), others.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    other_rects.clear();
    for (const auto& o : others)
    {
      other_rects.push_back(plates.bounds(o.second));
      dirty.unite(other_rects.back());
    }
    work_layer.copyRect(static_layer, dirty);
    for (std::size_t k = 0; k < in.vehicle_boxes.size(); ++k)
      boxes.draw(in.vehicle_boxes[k], in.T_world_camera, box_rects[k], &work_layer);
    const double plate_z = gt.T_camera_plate.translation().z();
    for (std::size_t k = 0; k < others.size(); ++k)
      if (others[k].first > plate_z)
        plates.draw(others[k].second, other_rects[k], &work_layer);
    if (!plate_rect.empty())
      plates.draw(gt.T_camera_plate, plate_rect, &work_layer);
    for (std::size_t k = 0; k < others.size(); ++k)
      if (!(others[k].first > plate_z))
        plates.draw(others[k].second, other_rects[k], &work_layer);
    stats.dynamic_ms = msSince(t0);

    t0 = Clock::now();
    sensor.expose(static_layer, work_layer, dirty, in.gain, in.noise_std, scene.noise_seed, in.frame_index, data, step);
    stats.output_ms = msSince(t0);
    return gt;
  }
};

Renderer::Renderer(const PinholeCamera& camera, const Scene& scene) : impl_(std::make_unique<Impl>(camera, scene)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(const Renderer& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Renderer& Renderer::operator=(const Renderer& other)
{
  if (this != &other)
    impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

PlateGroundTruth Renderer::render(const FrameInput& in, std::uint8_t* data, int width, int height, std::size_t step)
{
  return impl_->render(in, data, width, height, step);
}
PlateGroundTruth Renderer::groundTruth(const FrameInput& in) const
{
  return plateGroundTruth(impl_->camera, impl_->scene.plate, in);
}
const PinholeCamera& Renderer::camera() const { return impl_->camera; }
const Scene& Renderer::scene() const { return impl_->scene; }
const RenderStats& Renderer::lastStats() const { return impl_->stats; }
void Renderer::invalidateCache() { impl_->cache_valid = false; }

}  // namespace convoy_sim
