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
  detail::RadianceLayer static_layer;  ///< room and obstacles, stored while the camera stands still
  detail::RadianceLayer work_layer;    ///< this frame's moving things, valid inside the dirty rectangle
  Eigen::Isometry3d cached_pose = Eigen::Isometry3d::Identity();  ///< the pose static_layer was drawn for
  bool cache_valid = false;
  Eigen::Isometry3d last_pose = Eigen::Isometry3d::Identity();    ///< the camera pose of the last frame
  bool have_last_pose = false;
  RenderStats stats;
  // per-frame scratch, kept to allocate nothing after the first frame
  std::vector<detail::BoxRasterizer::Prepared> obstacles, vehicles;
  std::vector<detail::PixelRect> other_rects;
  std::vector<std::pair<double, Eigen::Isometry3d>> others;

  Impl(const PinholeCamera& c, const Scene& s)
    : camera((c.validate(), c)), scene((s.validate(), s)), room(camera, scene.backdrop), boxes(camera),
      plates(camera, scene.plate), sensor(camera.width)
  {
    static_layer.resize(camera.width, camera.height);
    work_layer.resize(camera.width, camera.height);
  }

  /// The static scene seen from T, a row at a time: the room, then the obstacles drawn into each row.
  template <class Consume>
  void renderStatic(const Eigen::Isometry3d& T, Consume&& consume)
  {
    obstacles.clear();
    for (const auto& box : scene.obstacles)
      obstacles.push_back(boxes.prepare(box, T));
    struct Sink : detail::RoomRasterizer::RowSink
    {
      Impl& r;
      Consume& consume;
      Sink(Impl& renderer, Consume& c) : r(renderer), consume(c) {}
      void row(int v, detail::RowView& row) override
      {
        for (const auto& box : r.obstacles)
          r.boxes.drawRow(box, v, 0, r.camera.width - 1, row);
        consume(v, row);
      }
    } sink(*this, consume);
    room.render(T, sink);
  }

  PlateGroundTruth render(const FrameInput& in, std::uint8_t* data, int width, int height, std::size_t step)
  {
    checkFrameArguments(camera, in, data, width, height, step);

    auto t0 = Clock::now();
    stats = RenderStats();
    const Eigen::Isometry3d& T = in.T_world_camera;
    // where the moving things can be: the dirty rectangle, drawn over the static scene
    const PlateGroundTruth gt = plateGroundTruth(camera, scene.plate, in);
    vehicles.clear();
    detail::PixelRect dirty;
    for (const auto& b : in.vehicle_boxes)
    {
      vehicles.push_back(boxes.prepare(b, T));
      dirty.unite(vehicles.back().bounds);
    }
    const detail::PixelRect plate_rect = in.plate_present ? plates.bounds(gt.T_camera_plate) : detail::PixelRect();
    dirty.unite(plate_rect);
    // other plates, farthest first
    others.clear();
    const Eigen::Isometry3d T_cam_world = T.inverse(Eigen::Isometry);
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
    sensor.begin(in.gain, in.noise_std, scene.noise_seed, in.frame_index);

    // The static scene. While the camera moves it is drawn a row at a time, each row going straight
    // to the sensor except under the dirty rectangle (kept for the moving things): nothing of it is
    // stored, which saves writing and reading back a frame of float planes. When the camera has not
    // moved since the last frame, the rows are stored too, and from the next frame on they come
    // from that cache.
    const bool cached = cache_valid && cached_pose.matrix() == T.matrix();
    const bool store = !cached && have_last_pose && last_pose.matrix() == T.matrix();
    stats.static_cached = cached;
    if (cached)
      work_layer.copyRect(static_layer, dirty);
    else
    {
      renderStatic(T, [&](int v, detail::RowView& row) {
        if (store)
          static_layer.copyRow(v, row, 0, camera.width - 1);
        std::uint8_t* out = data + static_cast<std::size_t>(v) * step;
        if (dirty.empty() || v < dirty.v0 || v > dirty.v1)
          sensor.exposeSpan(v, row.r, row.g, row.b, 0, camera.width, out);
        else
        {
          work_layer.copyRow(v, row, dirty.u0, dirty.u1);
          sensor.exposeSpan(v, row.r, row.g, row.b, 0, dirty.u0, out);
          sensor.exposeSpan(v, row.r, row.g, row.b, dirty.u1 + 1, camera.width, out);
        }
      });
      cache_valid = store;
      cached_pose = T;
    }
    last_pose = T;
    have_last_pose = true;
    stats.static_ms = msSince(t0);

    t0 = Clock::now();
    // moving things are drawn into the work layer over the static scene, only where they can be
    for (const auto& b : vehicles)
    {
      const detail::PixelRect r = b.bounds;
      for (int v = r.v0; v <= r.v1; ++v)
        boxes.drawRow(b, v, r.u0, r.u1, work_layer.row(v));
    }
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
    if (!cached)
    {
      for (int v = dirty.v0; v <= dirty.v1; ++v)
      {
        const detail::RowView row = work_layer.row(v);
        sensor.exposeSpan(v, row.r, row.g, row.b, dirty.u0, dirty.u1 + 1, data + static_cast<std::size_t>(v) * step);
      }
    }
    else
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
void Renderer::invalidateCache()
{
  impl_->cache_valid = false;
  impl_->have_last_pose = false;
}

}  // namespace convoy_sim
