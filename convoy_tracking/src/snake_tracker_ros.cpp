#include "convoy_tracking/snake_tracker_ros.h"

#include <convoy_common/param_io.h>
#include <convoy_common/stage_clock.h>
#include <convoy_msgs/StageTiming.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>
#include <sstream>

#include <convoy_msgs/SnakeState.h>
#include <std_msgs/UInt64MultiArray.h>

#include "convoy_tracking/pixel_access.h"

namespace convoy_tracking
{
namespace
{
/// CPU time consumed by the calling thread, ns (what the callback costs, whatever else runs).
std::uint64_t threadCpuNs()
{
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<std::uint64_t>(t.tv_sec) * 1000000000ull + static_cast<std::uint64_t>(t.tv_nsec);
}
}  // namespace

std::string TrackerOptions::validate() const
{
  using convoy_common::Range;
  convoy_common::ParamErrors e;
  const auto list = [](const auto& v) {
    std::ostringstream s;
    s << "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      s << (i ? ", " : "") << v[i];
    s << "]";
    return s.str();
  };
  e.require(roi.empty() || (roi.size() == 4 && roi[0] >= 0 && roi[1] >= 0 && roi[2] > 0 && roi[3] > 0), "roi",
            list(roi), "[] or [x, y, w, h] px with x, y >= 0 and w, h > 0");
  e.require(target_rgb.size() == 3, "target_rgb", list(target_rgb), "3 values (sRGB 0..255)");
  e.require(target_hsv_std.size() == 3, "target_hsv_std", list(target_hsv_std), "3 values (hue deg, S, V)");
  for (std::size_t i = 0; i < target_rgb.size() && i < 3; ++i)
    e.check("target_rgb[" + std::to_string(i) + "]", target_rgb[i], Range::closed(0.0, 255.0));
  for (std::size_t i = 0; i < target_hsv_std.size() && i < 3; ++i)
    e.check("target_hsv_std[" + std::to_string(i) + "]", target_hsv_std[i],
            Range::closed(0.0, std::numeric_limits<double>::max()), i == 0 ? "deg" : "");
  e.check("overlay_rate_hz", overlay_rate_hz, Range::leftOpen(0.0, 1000.0), "Hz");
  return e.str();
}

SnakeTrackerRos::SnakeTrackerRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), diagnostics_(nh, pnh)
{
  SnakeParams& p = params_;
  std::vector<std::string> known;
  convoy_common::readParams(pnh_, &p, &known);
  TrackerOptions& o = options_;
  const auto option = [&](const std::string& name, auto& field) {
    known.push_back(name);
    pnh_.param(name, field, field);
  };
  option("roi", o.roi);
  option("target_rgb", o.target_rgb);
  option("target_hsv_std", o.target_hsv_std);
  option("publish_view_address", o.publish_view_address);
  option("force_copy", o.force_copy);
  option("publish_timing", o.publish_timing);
  option("overlay_rate_hz", o.overlay_rate_hz);
  convoy_common::ParamErrors errors;
  errors.merge(p.validate()).merge(o.validate());
  // a misspelled key is an error, as an out-of-range value is (named with the nearest known key)
  std::vector<std::string> given;
  pnh_.getParamNames(given);
  errors.merge(convoy_common::unknownNames(convoy_common::namesUnder(given, pnh_.getNamespace()), known));
  convoy_common::throwIfInvalid(errors.str(), "snake tracker " + pnh_.getNamespace() + ": invalid parameters");

  snake_.setParams(p);
  if (!o.roi.empty())
    roi_pending_ = true;
  else
  {
    const Hsv mean = rgbToHsv(o.target_rgb[0], o.target_rgb[1], o.target_rgb[2]);
    Hsv sigma;
    sigma.h = o.target_hsv_std[0];
    sigma.s = o.target_hsv_std[1];
    sigma.v = o.target_hsv_std[2];
    ColourModel m = makeColourModel(mean, sigma, p.mode, p.gains, p.sigma_floor);
    m.min_saturation = p.min_saturation;
    snake_.setColourModel(m);
  }
  ROS_INFO_STREAM("snake tracker: mode " << colourModeName(p.mode) << ", gains (" << p.gains[0] << ", " << p.gains[1]
                                         << ", " << p.gains[2] << "), spacing " << p.spacing_px << " px, max "
                                         << p.max_iterations << " iterations/frame, "
                                         << (o.roi.empty() ? "auto-acquire from target_rgb" : "ROI from ~roi"));

  state_pub_ = nh_.advertise<convoy_msgs::SnakeState>("snake_state", 10);
  overlay_pub_ = nh_.advertise<sensor_msgs::Image>("camera/image_overlay", 1);
  if (o.publish_view_address)
    address_pub_ = pnh_.advertise<std_msgs::UInt64MultiArray>("view_address", 100);
  if (o.publish_timing)
    timing_pub_ = pnh_.advertise<std_msgs::UInt64MultiArray>("callback_cpu", 100);
  diagnostics_.setHardwareID("snake_tracker");
  diagnostics_.add("snake", this, &SnakeTrackerRos::diagnose);
  reconfigure_server_.reset(new dynamic_reconfigure::Server<SnakeTrackerConfig>(reconfigure_mutex_, pnh_));
  SnakeTrackerConfig cfg;
  cfg.mode = colourModeName(p.mode);
  cfg.gain_hue = p.gains[0];
  cfg.gain_sat = p.gains[1];
  cfg.gain_val = p.gains[2];
  cfg.max_iterations = p.max_iterations;
  cfg.pressure_step_px = p.pressure_step_px;
  cfg.internal_weight = p.internal_weight;
  reconfigure_server_->updateConfig(cfg);
  last_config_ = cfg;
  reconfigure_server_->setCallback([this](SnakeTrackerConfig& c, uint32_t level) { reconfigure(c, level); });
  // the tracking chain is never lazy: subscribe now
  timing_pub_ = nh_.advertise<convoy_msgs::StageTiming>("pipeline_timing", 20);
  image_sub_ = nh_.subscribe("camera/image_raw", 2, &SnakeTrackerRos::imageCallback, this);
  info_sub_ = nh_.subscribe("camera/camera_info", 2, &SnakeTrackerRos::cameraInfoCallback, this);
}

void SnakeTrackerRos::cameraInfoCallback(const sensor_msgs::CameraInfoConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(snake_mutex_);
  const bool was_active = rectifier_.active();
  std::string err;
  rectifier_.setCameraInfo(*msg, &err);
  if (!err.empty())
    ROS_WARN_STREAM_THROTTLE(5.0, "snake tracker: camera/camera_info not usable for undistortion ("
                                      << err << "): moments of the raw contour");
  else if (rectifier_.active() != was_active)
    ROS_INFO_STREAM("snake tracker: " << (rectifier_.active()
                                              ? "undistorting the contour through camera/camera_info's D"
                                              : "camera/camera_info has no distortion: raw contour"));
}

void SnakeTrackerRos::reconfigure(SnakeTrackerConfig& c, uint32_t)
{
  std::lock_guard<std::mutex> lock(snake_mutex_);
  SnakeParams p = params_;
  ColourMode mode;
  if (parseColourMode(c.mode, &mode))
    p.mode = mode;
  p.gains = { { c.gain_hue, c.gain_sat, c.gain_val } };
  p.max_iterations = c.max_iterations;
  p.pressure_step_px = c.pressure_step_px;
  p.internal_weight = c.internal_weight;
  convoy_common::ParamErrors errors;
  errors.checkChoice("mode", c.mode, { "hsv", "hue", "value" }).merge(p.validate());
  const std::string err = errors.str();
  if (!err.empty())
  {
    // refused, never clamped: the server goes back to the last valid configuration
    ROS_ERROR_STREAM("snake tracker: reconfigure refused: " << err << "; kept the last valid configuration");
    c = last_config_;
    return;
  }
  last_config_ = c;
  params_ = p;
  snake_.setParams(p);
}

void SnakeTrackerRos::imageCallback(const sensor_msgs::ImageConstPtr& msg)
{
  const convoy_common::StageClock clock;
  const std::uint64_t cpu0 = threadCpuNs();
  std::lock_guard<std::mutex> lock(snake_mutex_);
  ++frames_;
  const std::uint8_t* data = msg->data.empty() ? nullptr : msg->data.data();
  std::vector<std::uint8_t> copy;  // negative control only
  if (options_.force_copy && data)
  {
    copy = msg->data;
    data = copy.data();
  }
  SnakeResult r;
  if (!view_.set(data, msg->data.size(), msg->width, msg->height, msg->step, msg->encoding))
  {
    last_error_ = view_.error();
    ROS_WARN_STREAM_THROTTLE(2.0, "snake tracker: image on " << image_sub_.getTopic() << " rejected: " << last_error_);
    r = snake_.reportBadImage();
  }
  else
  {
    last_zero_copy_ = view_.zeroCopy();
    if (msg->encoding != last_encoding_ || msg->step != last_step_)
    {
      // (re)describe only when the layout changes: a string built per frame would be waste
      last_access_ = view_.describe();
      last_encoding_ = msg->encoding;
      last_step_ = msg->step;
    }
    if (roi_pending_)
    {
      const Roi roi{ options_.roi[0], options_.roi[1], options_.roi[2], options_.roi[3] };
      std::string err;
      if (snake_.initFromRoi(view_, roi, &err))
        roi_pending_ = false;
      else
        ROS_WARN_STREAM_THROTTLE(2.0, "snake tracker: parameter 'roi': " << err);
    }
    r = snake_.track(view_);
    if (options_.publish_view_address)
    {
      // [image stamp in ns, address of the pixels the snake read]
      std_msgs::UInt64MultiArrayPtr a(new std_msgs::UInt64MultiArray);
      a->data = { msg->header.stamp.toNSec(), reinterpret_cast<std::uint64_t>(view_.pixelAddress()) };
      address_pub_.publish(a);
    }
  }
  if (r.status == SnakeStatus::Lost)
    ++lost_frames_;
  last_ = r;

  convoy_msgs::SnakeStatePtr s(new convoy_msgs::SnakeState);
  s->header = msg->header;
  s->status = static_cast<std::uint8_t>(r.status);
  s->reason = static_cast<std::uint8_t>(r.reason);
  s->flags = r.flags;
  s->contour.resize(r.contour.size());
  for (size_t i = 0; i < r.contour.size(); ++i)
  {
    s->contour[i].x = static_cast<float>(r.contour[i].x());
    s->contour[i].y = static_cast<float>(r.contour[i].y());
  }
  // the measurement in the undistorted (rectified) image when the camera has lens distortion
  const ContourMoments m = rectifier_.active() && r.status == SnakeStatus::Tracking ? rectifier_.moments(r.contour)
                                                                                    : r.moments;
  s->area_px2 = m.m00;
  s->xc_px = m.xc;
  s->yc_px = m.yc;
  s->l_px = m.l;
  s->h_px = m.h;
  s->phi_rad = m.phi;
  s->colour_match = r.colour_match;
  s->image_width = msg->width;
  s->image_height = msg->height;
  s->iterations = static_cast<std::uint32_t>(r.iterations);
  s->processing_time_ms = static_cast<float>(r.time_ms);
  state_pub_.publish(s);
  if (timing_pub_.getNumSubscribers() > 0)
  {
    convoy_msgs::StageTimingPtr timing(new convoy_msgs::StageTiming);
    timing->header.stamp = msg->header.stamp;
    timing->stage = "tracker";
    timing->cpu_ms = clock.cpuMs();
    timing->start_mono_s = clock.startMonoS();
    timing->end_mono_s = convoy_common::StageClock::monoS();
    timing_pub_.publish(timing);
  }
  // the debug overlay: only watched, at most overlay_rate_hz (by image time, so a replay draws the same frames)
  if (overlay_pub_.getNumSubscribers() > 0 && view_.valid() &&
      (last_overlay_stamp_.isZero() || msg->header.stamp < last_overlay_stamp_ ||
       (msg->header.stamp - last_overlay_stamp_).toSec() >= 1.0 / options_.overlay_rate_hz - 1e-4))
  {
    last_overlay_stamp_ = msg->header.stamp;
    publishOverlay(*msg, r);
  }
  diagnostics_.update();
  const std::uint64_t cpu_ns = threadCpuNs() - cpu0;
  if (callback_cpu_ms_.size() < kTimingWindow)
    callback_cpu_ms_.push_back(cpu_ns * 1e-6);
  else
    callback_cpu_ms_[callback_cpu_next_] = cpu_ns * 1e-6;
  callback_cpu_next_ = (callback_cpu_next_ + 1) % kTimingWindow;
  if (options_.publish_timing)
  {
    std_msgs::UInt64MultiArrayPtr t(new std_msgs::UInt64MultiArray);
    t->data = { msg->header.stamp.toNSec(), cpu_ns };
    timing_pub_.publish(t);
  }
}

void SnakeTrackerRos::publishOverlay(const sensor_msgs::Image& in, const SnakeResult& r)
{
  // the input frame in its own encoding and step (one copy: a received message is never written
  // into), the contour drawn into the outgoing message's buffer; allocated first, sent by pointer
  sensor_msgs::ImagePtr out(new sensor_msgs::Image);
  out->header = in.header;
  out->width = in.width;
  out->height = in.height;
  out->encoding = in.encoding;
  out->is_bigendian = in.is_bigendian;
  out->step = in.step;
  out->data.assign(view_.data(), view_.data() + static_cast<size_t>(in.step) * in.height);
  const int w = static_cast<int>(in.width), h = static_cast<int>(in.height);
  // yellow while tracking, red while lost
  const std::uint8_t colour[3] = { 255, static_cast<std::uint8_t>(r.status == SnakeStatus::Tracking ? 255 : 0), 0 };
  const PixelFormat format = view_.format();
  auto plot = [&](int x, int y) {
    if (x >= 0 && y >= 0 && x < w && y < h)
      pixels::putRgb(out->data.data(), out->step, format, x, y, colour);
  };
  const size_t n = r.contour.size();
  for (size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d a = r.contour[i], b = r.contour[(i + 1) % n];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm())));
    for (int k = 0; k <= steps; ++k)
    {
      const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(k) / steps);
      plot(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
    }
  }
  if (r.status == SnakeStatus::Tracking)
    for (int d = -4; d <= 4; ++d)
    {
      plot(static_cast<int>(std::lround(r.moments.xc)) + d, static_cast<int>(std::lround(r.moments.yc)));
      plot(static_cast<int>(std::lround(r.moments.xc)), static_cast<int>(std::lround(r.moments.yc)) + d);
    }
  overlay_pub_.publish(out);
}

void SnakeTrackerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  // called from imageCallback (snake_mutex_ held) or the updater's own timer-less update
  if (last_.status == SnakeStatus::Tracking)
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "tracking");
  else
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%s (%s)", statusName(last_.status),
                  reasonName(last_.reason));
  stat.add("frames", frames_);
  stat.add("lost frames", lost_frames_);
  stat.add("zero copy", last_zero_copy_);
  stat.add("pixel access", last_access_);
  stat.add("last time ms", last_.time_ms);
  if (!callback_cpu_ms_.empty())
  {
    std::vector<double> v = callback_cpu_ms_;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    stat.add("callback cpu ms (median of the last frames)", v[v.size() / 2]);
  }
  stat.add("iterations", last_.iterations);
  stat.add("undistorting (camera_info D)", rectifier_.active());
  stat.add("last image error", last_error_);
}

}  // namespace convoy_tracking
