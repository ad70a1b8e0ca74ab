#include <convoy_sim/renderer.h>

#include "box_rasterizer.h"
#include "image_filters.h"
#include "jpeg_round_trip.h"
#include "plate_rasterizer.h"
#include "radiance_layer.h"
#include "room_rasterizer.h"
#include "sensor_output.h"

#include <algorithm>
#include <cmath>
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
double msSince(double t0)
{
  return Clock::now() - t0;
}
}  // namespace

struct Renderer::Impl
{
  PinholeCamera camera;
  Scene scene;
  detail::RoomRasterizer room;
  detail::BoxRasterizer boxes;         ///< the moving boxes (vehicle bodies), from the exact camera
  detail::BoxRasterizer static_boxes;  ///< the obstacles, from the static scene's camera (level_static_scene)
  detail::PlateRasterizer plates;
  detail::SensorOutput sensor;
  detail::JpegRoundTrip jpeg;
  detail::RadianceLayer static_layer;  ///< room and obstacles, stored while the camera stands still
  detail::RadianceLayer work_layer;    ///< this frame's moving things, valid inside the dirty rectangle (with
                                       ///< the optics: the unblurred static scene around them too)
  detail::RadianceLayer under_layer;   ///< motion blur: the static scene under the plates
  detail::RadianceLayer
      blur_layer;  ///< the optics' horizontal pass around the moving things; motion blur: the sum of the samples
  Eigen::Isometry3d cached_pose = Eigen::Isometry3d::Identity();  ///< the pose static_layer was drawn for
  double cached_cy = 0.0, cached_row_blur = 0.0;                  ///< ... with this principal row and row blur
  bool cache_valid = false;
  Eigen::Isometry3d last_pose = Eigen::Isometry3d::Identity();  ///< the static camera pose of the last frame
  double last_cy = 0.0, last_row_blur = 0.0;
  bool have_last_pose = false;
  RenderStats stats;
  // per-frame scratch, kept to allocate nothing after the first frame
  std::vector<detail::BoxRasterizer::Prepared> obstacles;
  /// The moving things of one instant of the exposure, prepared for drawing.
  struct Sample
  {
    Eigen::Isometry3d T_camera_plate = Eigen::Isometry3d::Identity();
    bool plate = false;
    detail::PixelRect plate_rect;
    std::vector<detail::BoxRasterizer::Prepared> vehicles;
    std::vector<std::pair<double, Eigen::Isometry3d>> others;  ///< other plates in the camera frame, by depth
    std::vector<detail::PixelRect> other_rects;
    Eigen::Vector3d lamp = Eigen::Vector3d::Zero();  ///< the glare lamp in the camera frame
  };
  Sample main_sample;           ///< the exposure's middle (boxes; and the plates without motion blur)
  std::vector<Sample> samples;  ///< motion blur: the plates at each instant of the exposure
  const std::vector<Eigen::Isometry3d> no_plates;
  std::vector<float> row_scratch;
  detail::CachedKernel row_kernel_cache, defocus_kernel_cache;
  std::vector<const float*> tap_rows;

  Impl(const PinholeCamera& c, const Scene& s)
    : camera((c.validate(), c))
    , scene((s.validate(), s))
    , room(camera, scene.backdrop)
    , boxes(camera)
    , static_boxes(camera)
    , plates(camera, scene.plate)
    , sensor(camera.width)
  {
    static_layer.resize(camera.width, camera.height);
    work_layer.resize(camera.width, camera.height);
    row_scratch.resize(camera.width);
  }

  /// The static scene seen from T, a row at a time: the room, then the obstacles drawn into each row.
  template <class Consume>
  void renderStatic(const Eigen::Isometry3d& T, Consume&& consume)
  {
    obstacles.clear();
    for (const auto& box : scene.obstacles)
      obstacles.push_back(static_boxes.prepare(box, T));
    struct Sink : detail::RoomRasterizer::RowSink
    {
      Impl& r;
      Consume& consume;
      Sink(Impl& renderer, Consume& c) : r(renderer), consume(c) {}
      void row(int v, detail::RowView& row) override
      {
        for (const auto& box : r.obstacles)
          r.static_boxes.drawRow(box, v, 0, r.camera.width - 1, row);
        consume(v, row);
      }
    } sink(*this, consume);
    room.render(T, sink);
  }

  /// The level camera at T's position and heading, and the principal row at which it shows what T's
  /// (small) pitch shows at the image centre (FrameInput::level_static_scene).
  void levelEquivalent(const Eigen::Isometry3d& T, Eigen::Isometry3d* level, double* cy) const
  {
    const Eigen::Vector3d d = T.linear().col(2);  // the optical axis in the world
    const double heading = std::atan2(d.y(), d.x());
    const double elevation = std::atan2(d.z(), std::hypot(d.x(), d.y()));
    Eigen::Matrix3d R;
    R.col(0) = Eigen::Vector3d(std::sin(heading), -std::cos(heading), 0.0);  // right
    R.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);                              // down
    R.col(2) = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);   // forward
    *level = Eigen::Isometry3d::Identity();
    level->linear() = R;
    level->translation() = T.translation();
    *cy = camera.cy + camera.fy * std::tan(elevation);  // looking up moves the scene down the image
  }

  static double heading(const Eigen::Isometry3d& T)
  {
    const Eigen::Vector3d d = T.linear().col(2);
    return std::atan2(d.y(), d.x());
  }

  /// Prepares the moving things of one instant (boxes only when `with_boxes`); returns their pixels.
  detail::PixelRect prepareSample(Sample* s, const Eigen::Isometry3d& T, bool plate_present,
                                  const Eigen::Isometry3d& T_world_plate, const std::vector<BoxObstacle>* boxes_in,
                                  const std::vector<Eigen::Isometry3d>& others_in, detail::PixelRect* plates_rect)
  {
    detail::PixelRect dirty, plates_only;
    s->vehicles.clear();
    if (boxes_in)
      for (const auto& b : *boxes_in)
      {
        s->vehicles.push_back(boxes.prepare(b, T));
        dirty.unite(s->vehicles.back().bounds);
      }
    const Eigen::Isometry3d T_cam_world = T.inverse(Eigen::Isometry);
    s->plate = plate_present;
    s->T_camera_plate = T_cam_world * T_world_plate;
    s->plate_rect = plate_present ? plates.bounds(s->T_camera_plate) : detail::PixelRect();
    plates_only.unite(s->plate_rect);
    // other plates, farthest first
    s->others.clear();
    for (const auto& T_wp : others_in)
    {
      const Eigen::Isometry3d T_cp = T_cam_world * T_wp;
      s->others.emplace_back(T_cp.translation().z(), T_cp);
    }
    std::sort(s->others.begin(), s->others.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    s->other_rects.clear();
    for (const auto& o : s->others)
    {
      s->other_rects.push_back(plates.bounds(o.second));
      plates_only.unite(s->other_rects.back());
    }
    s->lamp = T_cam_world * scene.lamp;
    dirty.unite(plates_only);
    if (plates_rect)
      plates_rect->unite(plates_only);
    return dirty;
  }

  void drawBoxes(const Sample& s)
  {
    for (const auto& b : s.vehicles)
    {
      const detail::PixelRect r = b.bounds;
      for (int v = r.v0; v <= r.v1; ++v)
        boxes.drawRow(b, v, r.u0, r.u1, work_layer.row(v));
    }
  }

  void drawPlates(const Sample& s)
  {
    const double plate_z = s.T_camera_plate.translation().z();
    for (std::size_t k = 0; k < s.others.size(); ++k)
      if (s.others[k].first > plate_z)
        plates.draw(s.others[k].second, s.other_rects[k], &work_layer, s.lamp);
    if (!s.plate_rect.empty())
      plates.draw(s.T_camera_plate, s.plate_rect, &work_layer, s.lamp);
    for (std::size_t k = 0; k < s.others.size(); ++k)
      if (!(s.others[k].first > plate_z))
        plates.draw(s.others[k].second, s.other_rects[k], &work_layer, s.lamp);
  }

  /// The moving things over the static scene in the work layer. Motion blur: the vehicle boxes at the
  /// exposure's middle, the plates the average of their samples (a plate is what is measured; a body's
  /// blurred edge would cost a full redraw of a box that can fill the image, per sample).
  void drawMoving(const detail::PixelRect& plates_rect)
  {
    drawBoxes(main_sample);
    if (samples.empty())
    {
      drawPlates(main_sample);
      return;
    }
    if (plates_rect.empty())
      return;
    if (under_layer.width != camera.width)
      under_layer.resize(camera.width, camera.height);
    if (blur_layer.width != camera.width)
      blur_layer.resize(camera.width, camera.height);
    const detail::PixelRect& pr = plates_rect;
    under_layer.copyRect(work_layer, pr);
    const std::size_t n = static_cast<std::size_t>(pr.u1 - pr.u0 + 1);
    for (std::size_t k = 0; k < samples.size(); ++k)
    {
      if (k > 0)
        work_layer.copyRect(under_layer, pr);
      drawPlates(samples[k]);
      for (int v = pr.v0; v <= pr.v1; ++v)
      {
        const std::size_t i = work_layer.index(pr.u0, v);
        float* const dst[3] = { blur_layer.r.data() + i, blur_layer.g.data() + i, blur_layer.b.data() + i };
        const float* const src[3] = { work_layer.r.data() + i, work_layer.g.data() + i, work_layer.b.data() + i };
        for (int c = 0; c < 3; ++c)
        {
          if (k == 0)
            std::copy_n(src[c], n, dst[c]);
          else
            for (std::size_t j = 0; j < n; ++j)
              dst[c][j] += src[c][j];
        }
      }
    }
    const float inv = 1.f / static_cast<float>(samples.size());
    for (int v = pr.v0; v <= pr.v1; ++v)
    {
      const std::size_t i = work_layer.index(pr.u0, v);
      for (std::size_t j = 0; j < n; ++j)
      {
        work_layer.r[i + j] = blur_layer.r[i + j] * inv;
        work_layer.g[i + j] = blur_layer.g[i + j] * inv;
        work_layer.b[i + j] = blur_layer.b[i + j] * inv;
      }
    }
  }

  // --- the optics (defocus) and the analog bandwidth, streamed (docs/sensing.md "Render cost") ---
  // The static rows go through the horizontal pass into a ring of 2R + 1 rows; each row R rows up is
  // then finished by the vertical pass and goes to the sensor whole. Around the moving things (their
  // rectangle grown by R: every pixel the moving things can reach through the blur) the rows are kept
  // instead, and the unblurred static scene grown by 2R too; once the moving things are drawn, that
  // region is blurred on its own and those rows go to the sensor whole as well.
  struct Optics
  {
    const detail::Kernel* kernel = nullptr;
    int radius = 0;
    detail::PixelRect reach, source;  ///< the moving things grown by R (kept), by 2R (unblurred static kept)
    int next_out = 0;                 ///< the next row to finish
  };
  Optics optics;
  std::vector<float> ring;            ///< 2R + 1 horizontally blurred rows, 3 planes each
  std::vector<float> out_row;         ///< one finished row, 3 planes
  detail::RadianceLayer optic_layer;  ///< finished rows kept for the moving things

  float* ringRow(int v, int c)
  {
    const int n = 2 * optics.radius + 1;
    return ring.data() + (static_cast<std::size_t>(v % n) * 3 + static_cast<std::size_t>(c)) * camera.width;
  }

  /// Finishes static row o from the ring (rows o - R .. o + R, clamped to the image).
  void finishRow(int o, std::uint8_t* data, std::size_t step)
  {
    const int W = camera.width, H = camera.height, R = optics.radius;
    float* planes[3] = { out_row.data(), out_row.data() + W, out_row.data() + 2 * W };
    for (int c = 0; c < 3; ++c)
    {
      for (int j = -R; j <= R; ++j)
        tap_rows[static_cast<std::size_t>(j + R)] = ringRow(std::min(H - 1, std::max(0, o + j)), c);
      detail::combineRows(tap_rows.data(), planes[c], W, *optics.kernel);
    }
    const detail::PixelRect& k = optics.reach;
    if (!k.empty() && o >= k.v0 && o <= k.v1)
    {
      // kept: the moving things' blur is added later, then the whole row goes out
      const std::size_t i = optic_layer.index(0, o);
      std::copy_n(planes[0], W, optic_layer.r.data() + i);
      std::copy_n(planes[1], W, optic_layer.g.data() + i);
      std::copy_n(planes[2], W, optic_layer.b.data() + i);
      return;
    }
    sensor.exposeSpan(o, planes[0], planes[1], planes[2], 0, W, data + static_cast<std::size_t>(o) * step);
  }

  /// One static row into the optics: kept unblurred where the moving things' blur reads it, then the
  /// horizontal pass into the ring, then every row that is complete is finished.
  void pushStaticRow(int v, const detail::RowView& row, std::uint8_t* data, std::size_t step)
  {
    const detail::PixelRect& s = optics.source;
    if (!s.empty() && v >= s.v0 && v <= s.v1)
      work_layer.copyRow(v, row, s.u0, s.u1);
    const float* planes[3] = { row.r, row.g, row.b };
    for (int c = 0; c < 3; ++c)
      detail::convolveRow(planes[c], ringRow(v, c), camera.width, *optics.kernel);
    for (; optics.next_out <= v - optics.radius; ++optics.next_out)
      finishRow(optics.next_out, data, step);
  }

  /// After the static scene: the last rows, then the moving things' region, then its rows.
  void finishOptics(std::uint8_t* data, std::size_t step)
  {
    const int W = camera.width, H = camera.height, R = optics.radius;
    for (; optics.next_out < H; ++optics.next_out)
      finishRow(optics.next_out, data, step);
    const detail::PixelRect& k = optics.reach;
    if (k.empty())
      return;
    const detail::PixelRect& s = optics.source;
    if (blur_layer.width != W)
      blur_layer.resize(W, H);
    // horizontal pass over the source rows (the clamping at the source's ends reaches only columns
    // outside `reach`, or is the image's own), then the vertical pass over `reach`
    const int sw = s.u1 - s.u0 + 1, kw = k.u1 - k.u0 + 1;
    for (int c = 0; c < 3; ++c)
    {
      std::vector<float>& src = c == 0 ? work_layer.r : c == 1 ? work_layer.g : work_layer.b;
      std::vector<float>& hb = c == 0 ? blur_layer.r : c == 1 ? blur_layer.g : blur_layer.b;
      std::vector<float>& dst = c == 0 ? optic_layer.r : c == 1 ? optic_layer.g : optic_layer.b;
      for (int v = s.v0; v <= s.v1; ++v)
      {
        const std::size_t i = work_layer.index(s.u0, v);
        detail::convolveRow(src.data() + i, hb.data() + i, sw, *optics.kernel);
      }
      for (int o = k.v0; o <= k.v1; ++o)
      {
        for (int j = -R; j <= R; ++j)
          tap_rows[static_cast<std::size_t>(j + R)] = hb.data() +
                                                      work_layer.index(k.u0, std::min(s.v1, std::max(s.v0, o + j)));
        detail::combineRows(tap_rows.data(), dst.data() + optic_layer.index(k.u0, o), kw, *optics.kernel);
      }
    }
    for (int o = k.v0; o <= k.v1; ++o)
    {
      const detail::RowView row = optic_layer.row(o);
      sensor.exposeSpan(o, row.r, row.g, row.b, 0, W, data + static_cast<std::size_t>(o) * step);
    }
  }

  PlateGroundTruth render(const FrameInput& in, std::uint8_t* data, int width, int height, std::size_t step)
  {
    checkFrameArguments(camera, in, data, width, height, step);

    auto t0 = Clock::now();
    stats = RenderStats();
    const SensorEffects& fx = in.sensor;
    const int W = camera.width, H = camera.height;
    // the static scene's camera: the exact one, or its level equivalent (a vibrating mount)
    Eigen::Isometry3d T = in.T_world_camera;
    double static_cy = camera.cy;
    if (in.level_static_scene && !detail::RoomRasterizer::isLevel(T.linear()))
      levelEquivalent(in.T_world_camera, &T, &static_cy);
    room.setPrincipalRow(static_cy);
    static_boxes.setPrincipalRow(static_cy);
    // motion blur of the static scene: along the rows, by the camera's turn during the exposure
    double row_blur = 0.0;
    if (in.exposure.size() >= 2)
    {
      // samples at the (k + 1/2) / K fractions of the exposure: the whole exposure turns K / (K - 1) times
      // as far as from the first sample to the last
      const double turn = heading(in.exposure.back().T_world_camera) - heading(in.exposure.front().T_world_camera);
      const double k = static_cast<double>(in.exposure.size());
      row_blur = camera.fx * std::fabs(std::atan2(std::sin(turn), std::cos(turn))) * k / (k - 1.0);
    }
    const detail::Kernel& row_kernel = row_kernel_cache.box(row_blur);
    stats.static_blur_px = row_kernel.identity() ? 0.0 : row_blur;
    // where the moving things can be: the dirty rectangle, drawn over the static scene
    const PlateGroundTruth gt = plateGroundTruth(camera, scene.plate, in);
    detail::PixelRect plates_rect;
    const bool blurred = in.exposure.size() >= 2;
    detail::PixelRect dirty = prepareSample(&main_sample, in.T_world_camera, in.plate_present, in.T_world_plate,
                                            &in.vehicle_boxes, blurred ? no_plates : in.other_plates_in_world, nullptr);
    if (blurred)
      main_sample.plate_rect = detail::PixelRect();  // the plates come from the samples
    samples.resize(blurred ? in.exposure.size() : 0);
    for (std::size_t k = 0; k < samples.size(); ++k)
    {
      const ExposureSample& e = in.exposure[k];
      dirty.unite(prepareSample(&samples[k], e.T_world_camera, in.plate_present, e.T_world_plate, nullptr,
                                e.other_plates_in_world, &plates_rect));
    }
    stats.exposure_samples = blurred ? static_cast<int>(samples.size()) : 1;
    if (fx.active())
      sensor.beginEffects(fx, in.gain, in.noise_std, scene.noise_seed, in.frame_index);
    else
      sensor.begin(in.gain, in.noise_std, scene.noise_seed, in.frame_index);
    // the optics: defocus and the analog bandwidth need rows finished as a whole
    const bool optical = fx.defocus_px > 0.0 || fx.analog_bandwidth_px > 0.0;
    if (optical)
    {
      optics.kernel = &defocus_kernel_cache.gaussian(fx.defocus_px);
      optics.radius = optics.kernel->radius;
      const int R = optics.radius;
      const detail::PixelRect image{ 0, 0, W - 1, H - 1 };
      auto grow = [&](int by) {
        return dirty.empty()
                   ? detail::PixelRect()
                   : detail::PixelRect{ dirty.u0 - by, dirty.v0 - by, dirty.u1 + by, dirty.v1 + by }.intersect(image);
      };
      optics.reach = grow(R);
      optics.source = grow(2 * R);
      optics.next_out = 0;
      ring.resize(static_cast<std::size_t>(2 * R + 1) * 3 * W);
      out_row.resize(static_cast<std::size_t>(3) * W);
      tap_rows.resize(static_cast<std::size_t>(2 * R + 1));
      if (optic_layer.width != W)
        optic_layer.resize(W, H);
    }

    // The static scene. While the camera moves it is drawn a row at a time, each row going straight
    // to the sensor except under the dirty rectangle (kept for the moving things): nothing of it is
    // stored, which saves writing and reading back a frame of float planes. When the camera has not
    // moved since the last frame, the rows are stored too, and from the next frame on they come
    // from that cache. With the optics, every row goes through them on its way (pushStaticRow).
    const bool cached = cache_valid && cached_pose.matrix() == T.matrix() && cached_cy == static_cy &&
                        cached_row_blur == row_blur;
    const bool store = !cached && have_last_pose && last_pose.matrix() == T.matrix() && last_cy == static_cy &&
                       last_row_blur == row_blur;
    stats.static_cached = cached;
    if (cached)
    {
      if (optical)
        for (int v = 0; v < H; ++v)
          pushStaticRow(v, static_layer.row(v), data, step);
      else
        work_layer.copyRect(static_layer, dirty);
    }
    else
    {
      renderStatic(T, [&](int v, detail::RowView& row) {
        if (!row_kernel.identity())
          for (float* plane : { row.r, row.g, row.b })
          {
            detail::convolveRow(plane, row_scratch.data(), W, row_kernel);
            std::copy(row_scratch.begin(), row_scratch.end(), plane);
          }
        if (store)
          static_layer.copyRow(v, row, 0, W - 1);
        if (optical)
        {
          pushStaticRow(v, row, data, step);
          return;
        }
        std::uint8_t* out = data + static_cast<std::size_t>(v) * step;
        if (dirty.empty() || v < dirty.v0 || v > dirty.v1)
          sensor.exposeSpan(v, row.r, row.g, row.b, 0, W, out);
        else
        {
          work_layer.copyRow(v, row, dirty.u0, dirty.u1);
          sensor.exposeSpan(v, row.r, row.g, row.b, 0, dirty.u0, out);
          sensor.exposeSpan(v, row.r, row.g, row.b, dirty.u1 + 1, W, out);
        }
      });
      cache_valid = store;
      cached_pose = T;
      cached_cy = static_cy;
      cached_row_blur = row_blur;
    }
    last_pose = T;
    last_cy = static_cy;
    last_row_blur = row_blur;
    have_last_pose = true;
    stats.static_ms = msSince(t0);

    t0 = Clock::now();
    // moving things are drawn into the work layer over the static scene, only where they can be
    drawMoving(plates_rect);
    stats.dynamic_ms = msSince(t0);

    t0 = Clock::now();
    if (optical)
    {
      finishOptics(data, step);
      stats.optics_ms = msSince(t0);
    }
    else if (!cached)
    {
      for (int v = dirty.v0; v <= dirty.v1; ++v)
      {
        const detail::RowView row = work_layer.row(v);
        sensor.exposeSpan(v, row.r, row.g, row.b, dirty.u0, dirty.u1 + 1, data + static_cast<std::size_t>(v) * step);
      }
    }
    else if (fx.active())
      sensor.exposeLayers(static_layer, work_layer, dirty, data, step);
    else
      sensor.expose(static_layer, work_layer, dirty, in.gain, in.noise_std, scene.noise_seed, in.frame_index, data,
                    step);
    stats.metered_mean = sensor.meteredMean();
    stats.output_ms = msSince(t0);

    if (fx.jpeg_quality > 0)
    {
      t0 = Clock::now();
      jpeg.apply(data, camera.width, camera.height, step, fx.jpeg_quality);
      stats.jpeg_ms = msSince(t0);
    }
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
const PinholeCamera& Renderer::camera() const
{
  return impl_->camera;
}
const Scene& Renderer::scene() const
{
  return impl_->scene;
}
const RenderStats& Renderer::lastStats() const
{
  return impl_->stats;
}
void Renderer::invalidateCache()
{
  impl_->cache_valid = false;
  impl_->have_last_pose = false;
}

}  // namespace convoy_sim
