// tracking_eval: the tracker's benchmark, accuracy evaluation and depth-error study on frames
// rendered by convoy_sim_render (fixed seeds; every number is measured when run).
//
//   tracking_eval bench [--frames N] [--out FILE.csv]
//       snake vs OpenCV (cvtColor HSV + inRange + findContours + moments) vs hue mask (ViSP
//       RGBa->HSV + threshold) + vpDot2, on the same pre-rendered frames at 320x240, 640x480,
//       1280x960, 1920x1080 (f = 835.235 px at every size: the target keeps its image size); then the
//       snake at 640x480 on the same frames in every encoding it reads (read in place; mono8 in mode
//       value, learned from an ROI inside the plate on the first frame: in grey the room has the plate's
//       brightness everywhere, so no colour search), with rows padded by 64 bytes for bgr8_pad64.
//   tracking_eval accuracy [--out FILE.csv]
//       accuracy vs ground truth and robustness; one row per metric with its goal and pass/fail.
//   tracking_eval snapshot [--out FILE.png]
//       the snake's contour drawn on a yawed plate and on a 30 % occluded plate (docs/images/tracking_overlay.png).
//   tracking_eval video --out FILE.avi|FILE.png [--frames N] [--plate-px P] [--fps F] [--noise STD]
//       a 640x480 MJPG video of the plate (P px wide, default 100) moving and yawing over the
//       distractor room with noise, for Debian's image_publisher (the nodelet benchmark's bgr8 source);
//       FILE.png: the first frame only (the still plate, facing the camera, centred).
//   tracking_eval sensing --scenario FILE [--realism R] [--only EFFECT] [--study stationary|yaw|both] [--csv]
//       the breadcrumb scatter of a standing target and of the 0-80 deg yaw study through the simulated
//       camera device with a sensing profile (sensing_eval.h, docs/sensing.md).
//   tracking_eval depth-study [--out FILE.csv] [--step DEG]
//       Fig 3.6-3.9: depth error of the major, minor and switching strategies vs yaw, for discrete
//       roll and pitch angles, from rendered images through the snake (and from analytic moments).
// Exit status: 0, or 1 when a metric of `accuracy` misses its goal, 2 on bad usage.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <visp3/blob/vpDot2.h>
#include <visp3/core/vpImageConvert.h>

#include "convoy_tracking/image_encode.h"
#include "eval_common.h"
#include "sensing_eval.h"

using namespace convoy_tracking;
using namespace convoy_tracking_eval;
using Clock = std::chrono::steady_clock;

namespace
{
double ms(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double percentile(std::vector<double> v, double q)
{
  if (v.empty())
    return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

double mean(const std::vector<double>& v)
{
  double s = 0;
  for (double x : v)
    s += x;
  return v.empty() ? NAN : s / v.size();
}

std::string argValue(int argc, char** argv, const std::string& name, const std::string& def)
{
  for (int i = 2; i + 1 < argc; ++i)
    if (argv[i] == name)
      return argv[i + 1];
  return def;
}

struct Frame
{
  convoy_sim::RgbaImage img;
  convoy_sim::PlateGroundTruth gt;
};

/// A moving, yawing plate over the distractor room with noise.
std::vector<Frame> benchFrames(int w, int h, int n)
{
  std::vector<Frame> frames;
  convoy_sim::PlateShot shot;
  shot.camera = camera(w, h);
  shot.background = convoy_sim::PlateShot::Background::Distractors;
  shot.noise_std = 2.0;
  shot.seed = 3;
  for (int k = 0; k < n; ++k)
  {
    const double t = k / 120.0;  // the same motion whatever n: one cycle every 120 frames (4 s at 30 Hz)
    shot.T_camera_plate = convoy_sim::plateFacingCamera(1.0 + 0.2 * t, 0.5 * std::sin(2 * M_PI * t), 0.0,
                                                        0.05 * std::sin(4 * M_PI * t), 0.1 * std::sin(2 * M_PI * t),
                                                        0.0);
    shot.frame_index = k;
    Frame f;
    f.img = convoy_sim::renderPlateShot(shot, &f.gt);
    frames.push_back(std::move(f));
  }
  return frames;
}

int bench(int argc, char** argv)
{
  const int n = std::stoi(argValue(argc, argv, "--frames", "60"));
  const std::string out_path = argValue(argc, argv, "--out", "");
  const std::vector<std::pair<int, int>> sizes{ { 320, 240 }, { 640, 480 }, { 1280, 960 }, { 1920, 1080 } };
  std::ostringstream csv;
  csv << "method,encoding,width,height,frames,median_ms,mean_ms,p95_ms,tracked_frames,mean_centroid_err_px\n";
  std::printf("%-22s %10s %10s %10s %10s %8s %10s\n", "method", "size", "median ms", "mean ms", "p95 ms", "tracked",
              "err px");
  const Hsv target = rgbToHsv(230, 40, 140);
  for (const auto& sz : sizes)
  {
    const std::vector<Frame> frames = benchFrames(sz.first, sz.second, n);
    std::map<std::string, std::vector<double>> times, errs;
    std::map<std::string, int> tracked;
    // --- the snake: zero-copy view of each frame, the configured target colour, no ROI ---
    {
      SnakeParams p;
      Snake snake(p);
      snake.setColourModel(targetColourModel(p));
      ImageView view;
      for (size_t k = 0; k < frames.size(); ++k)
      {
        const Frame& f = frames[k];
        view.set(f.img.data.data(), f.img.data.size(), f.img.width, f.img.height, f.img.step, "rgba8");
        const auto t0 = Clock::now();
        const SnakeResult r = snake.track(view);
        const auto t1 = Clock::now();
        if (k == 0)
          continue;  // the first frame is the acquisition (coarse search), not tracking
        times["snake"].push_back(ms(t0, t1));
        if (r.status == SnakeStatus::Tracking)
        {
          ++tracked["snake"];
          errs["snake"].push_back((Eigen::Vector2d(r.moments.xc, r.moments.yc) - f.gt.inner_centroid_px).norm());
        }
      }
    }
    // --- OpenCV: full-frame HSV, inRange, findContours, moments of the largest contour ---
    {
      const double hue = target.h / 2.0;  // OpenCV 8-bit hue is 0..180
      for (size_t k = 1; k < frames.size(); ++k)
      {
        const Frame& f = frames[k];
        cv::Mat rgba(f.img.height, f.img.width, CV_8UC4, const_cast<std::uint8_t*>(f.img.data.data()), f.img.step);
        const auto t0 = Clock::now();
        cv::Mat rgb, hsv, mask, mask2;
        cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
        cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
        // hue within +-6 (12 deg) with wrap, S and V above 80
        const double lo = hue - 6, hi = hue + 6;
        cv::inRange(hsv, cv::Scalar(std::max(0.0, lo), 80, 80), cv::Scalar(std::min(180.0, hi), 255, 255), mask);
        if (hi > 180)
        {
          cv::inRange(hsv, cv::Scalar(0, 80, 80), cv::Scalar(hi - 180, 255, 255), mask2);
          mask |= mask2;
        }
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
        double best = 0;
        cv::Moments mo;
        for (const auto& c : contours)
        {
          const cv::Moments m = cv::moments(c);
          if (m.m00 > best)
          {
            best = m.m00;
            mo = m;
          }
        }
        const auto t1 = Clock::now();
        times["opencv_inrange"].push_back(ms(t0, t1));
        if (best > 0)
        {
          ++tracked["opencv_inrange"];
          errs["opencv_inrange"].push_back(
              (Eigen::Vector2d(mo.m10 / mo.m00, mo.m01 / mo.m00) - f.gt.inner_centroid_px).norm());
        }
      }
    }
    // --- hue mask (ViSP full-frame RGBa -> HSV, threshold) + vpDot2 ---
    {
      vpDot2 dot;
      dot.setGraphics(false);
      dot.setGrayLevelMin(128);
      dot.setGrayLevelMax(255);
      dot.setEllipsoidShapePrecision(0.0);
      dot.setComputeMoments(true);
      bool initialised = false;
      const int w = sz.first, h = sz.second;
      std::vector<unsigned char> H(w * h), S(w * h), V(w * h);
      vpImage<unsigned char> mask(h, w);
      for (size_t k = 0; k < frames.size(); ++k)
      {
        const Frame& f = frames[k];
        const auto t0 = Clock::now();
        vpImageConvert::RGBaToHSV(f.img.data.data(), H.data(), S.data(), V.data(), w * h);
        const int th = static_cast<int>(std::lround(target.h / 360.0 * 255.0));
        for (int i = 0; i < w * h; ++i)
        {
          int d = std::abs(static_cast<int>(H[i]) - th);
          d = std::min(d, 255 - d);
          mask.bitmap[i] = (d <= 8 && S[i] > 80 && V[i] > 80) ? 255 : 0;
        }
        bool ok = true;
        try
        {
          if (!initialised)
          {
            dot.initTracking(mask, vpImagePoint(f.gt.inner_centroid_px.y(), f.gt.inner_centroid_px.x()));
            initialised = true;
          }
          else
            dot.track(mask);
        }
        catch (const std::exception&)
        {
          ok = false;
          initialised = false;
        }
        const auto t1 = Clock::now();
        if (k == 0)
          continue;
        times["huemask_vpdot2"].push_back(ms(t0, t1));
        if (ok)
        {
          ++tracked["huemask_vpdot2"];
          const vpImagePoint c = dot.getCog();
          errs["huemask_vpdot2"].push_back((Eigen::Vector2d(c.get_u(), c.get_v()) - f.gt.inner_centroid_px).norm());
        }
      }
    }
    for (const std::string m : { "snake", "opencv_inrange", "huemask_vpdot2" })
    {
      const auto& t = times[m];
      char line[256];
      std::snprintf(line, sizeof(line), "%s,%s,%d,%d,%zu,%.4f,%.4f,%.4f,%d,%.4f\n", m.c_str(),
                    m == "snake" ? "rgba8" : "rgba8 (converted by the method)", sz.first, sz.second, t.size(),
                    percentile(t, 0.5), mean(t), percentile(t, 0.95), tracked[m], mean(errs[m]));
      csv << line;
      std::printf("%-22s %4dx%-5d %10.4f %10.4f %10.4f %8d %10.3f\n", m.c_str(), sz.first, sz.second,
                  percentile(t, 0.5), mean(t), percentile(t, 0.95), tracked[m], mean(errs[m]));
    }
  }
  // --- the snake at 640x480 in every encoding it reads, in place (the same frames, re-encoded once) ---
  {
    const std::vector<Frame> frames = benchFrames(640, 480, n);
    for (const std::string enc : { "rgba8", "bgra8", "rgb8", "bgr8", "mono8", "yuv422", "yuv422_yuy2", "bgr8_pad64" })
    {
      const bool padded = enc == "bgr8_pad64";
      const std::string layout = padded ? "bgr8" : enc;
      const bool grey = layout == "mono8";
      SnakeParams p;
      if (grey)
        p.mode = ColourMode::ValueOnly;
      Snake snake(p);
      if (!grey)
        snake.setColourModel(targetColourModel(p));
      std::vector<double> times, errs;
      int tracked = 0;
      for (size_t k = 0; k < frames.size(); ++k)
      {
        const Frame& f = frames[k];
        std::size_t step = 0;
        const std::vector<std::uint8_t> buf = encodeRgba8(f.img.data.data(), f.img.width, f.img.height, f.img.step,
                                                          layout, padded ? 64 : 0, &step);
        ImageView view;
        if (!view.set(buf.data(), buf.size(), f.img.width, f.img.height, step, layout))
          throw std::runtime_error("bench: " + enc + ": " + view.error());
        if (grey && k == 0)
        {
          // the middle 60 % of the plate's bounding box (ground truth) on the first frame
          double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
          for (const auto& c : f.gt.inner_corners_px)
          {
            x0 = std::min(x0, c.x());
            y0 = std::min(y0, c.y());
            x1 = std::max(x1, c.x());
            y1 = std::max(y1, c.y());
          }
          const Roi roi{ static_cast<int>(x0 + 0.2 * (x1 - x0)), static_cast<int>(y0 + 0.2 * (y1 - y0)),
                         static_cast<int>(0.6 * (x1 - x0)), static_cast<int>(0.6 * (y1 - y0)) };
          std::string err;
          if (!snake.initFromRoi(view, roi, &err))
            throw std::runtime_error("bench: mono8 ROI: " + err);
        }
        const auto t0 = Clock::now();
        const SnakeResult r = snake.track(view);
        const auto t1 = Clock::now();
        if (k == 0)
          continue;  // the acquisition
        times.push_back(ms(t0, t1));
        if (r.status == SnakeStatus::Tracking)
        {
          ++tracked;
          errs.push_back((Eigen::Vector2d(r.moments.xc, r.moments.yc) - f.gt.inner_centroid_px).norm());
        }
      }
      char line[256];
      std::snprintf(line, sizeof(line), "snake_encoding,%s,640,480,%zu,%.4f,%.4f,%.4f,%d,%.4f\n",
                    grey ? "mono8 (mode value; ROI)" : enc.c_str(), times.size(), percentile(times, 0.5), mean(times),
                    percentile(times, 0.95), tracked, mean(errs));
      csv << line;
      std::printf("%-22s %-9s %10.4f %10.4f %10.4f %8d %10.3f\n", "snake 640x480", enc.c_str(), percentile(times, 0.5),
                  mean(times), percentile(times, 0.95), tracked, mean(errs));
    }
  }
  if (!out_path.empty())
  {
    std::ofstream(out_path) << csv.str();
    std::printf("wrote %s\n", out_path.c_str());
  }
  return 0;
}

int video(int argc, char** argv)
{
  const std::string out_path = argValue(argc, argv, "--out", "");
  const int n = std::stoi(argValue(argc, argv, "--frames", "300"));
  const double plate_px = std::stod(argValue(argc, argv, "--plate-px", "100"));
  const double fps = std::stod(argValue(argc, argv, "--fps", "30"));
  const double noise = std::stod(argValue(argc, argv, "--noise", "2"));
  if (out_path.empty() || n < 1 || !(plate_px > 5) || !(fps > 0) || !(noise >= 0))
    throw std::invalid_argument("video: need --out FILE.avi, --frames >= 1, --plate-px > 5, --fps > 0, --noise >= 0");
  convoy_sim::PlateShot shot;
  shot.camera = camera(640, 480);
  shot.background = convoy_sim::PlateShot::Background::Distractors;
  shot.noise_std = noise;
  shot.seed = 5;
  const double depth = shot.camera.fx * shot.plate.width_m / plate_px;  // the plate's width in the image
  const bool png = out_path.size() > 4 && out_path.compare(out_path.size() - 4, 4, ".png") == 0;
  cv::VideoWriter writer;
  if (!png)
    writer.open(out_path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(640, 480), true);
  if (!png && !writer.isOpened())
    throw std::runtime_error("video: cannot open " + out_path + " for MJPG writing");
  for (int k = 0; k < n; ++k)
  {
    const double t = k / (4.0 * fps);  // one cycle every 4 s
    shot.T_camera_plate = convoy_sim::plateFacingCamera(depth * (1.0 + 0.1 * std::sin(2 * M_PI * t)),
                                                        0.4 * std::sin(2 * M_PI * t), 0.0, 0.0,
                                                        0.08 * std::sin(2 * M_PI * t), 0.0);
    shot.frame_index = k;
    const convoy_sim::RgbaImage img = renderPlateShot(shot);
    cv::Mat rgba(img.height, img.width, CV_8UC4, const_cast<std::uint8_t*>(img.data.data()), img.step), bgr;
    cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
    if (png)
    {
      if (!cv::imwrite(out_path, bgr))
        throw std::runtime_error("video: cannot write " + out_path);
      std::printf("wrote %s: 640x480, plate %.1f px wide (depth %.3f m)\n", out_path.c_str(), plate_px, depth);
      return 0;
    }
    writer.write(bgr);
  }
  std::printf("wrote %s: %d frames 640x480 MJPG at %.0f fps, plate %.0f px wide (depth %.2f m)\n", out_path.c_str(), n,
              fps, plate_px, depth);
  return 0;
}

struct Metric
{
  std::string name;
  double value;
  std::string goal_text;
  bool pass;
};

int accuracy(int argc, char** argv)
{
  const std::string out_path = argValue(argc, argv, "--out", "");
  std::vector<Metric> metrics;
  auto add = [&](const std::string& name, double v, double goal, bool less, const std::string& unit) {
    char g[64];
    std::snprintf(g, sizeof(g), "%s %g %s", less ? "<=" : ">=", goal, unit.c_str());
    metrics.push_back({ name, v, g, less ? v <= goal : v >= goal });
  };
  const convoy_sim::PinholeCamera cam = camera(640, 480);
  Intrinsics k;
  k.fx = cam.fx;
  k.fy = cam.fy;
  k.cx = cam.cx;
  k.cy = cam.cy;
  InterfaceParams ip;
  ip.camera_in_body = Eigen::Vector3d::Zero();

  // 1. accuracy on a moving, rotating (roll), yawing plate over distractors with noise
  {
    convoy_sim::PlateShot shot;
    shot.camera = cam;
    shot.background = convoy_sim::PlateShot::Background::Distractors;
    shot.noise_std = 2.0;
    shot.seed = 11;
    SnakeParams p;
    Snake snake(p);
    snake.setColourModel(targetColourModel(p));
    ImageView view;
    std::vector<double> ec, ea, ep, el, eh;
    int lost = 0;
    const int n = 120;
    for (int f = 0; f < n; ++f)
    {
      const double t = static_cast<double>(f) / n;
      shot.T_camera_plate = convoy_sim::plateFacingCamera(
          1.0 + 0.5 * t, 40.0 * M_PI / 180 * std::sin(M_PI * t), 2.0 * M_PI / 180 * std::sin(3 * M_PI * t),
          15.0 * M_PI / 180 * std::sin(2 * M_PI * t), 0.15 * std::sin(2 * M_PI * t), 0.03 * std::cos(2 * M_PI * t));
      shot.frame_index = f;
      convoy_sim::PlateGroundTruth gt;
      const convoy_sim::RgbaImage img = convoy_sim::renderPlateShot(shot, &gt);
      view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8");
      const SnakeResult r = snake.track(view);
      if (r.status != SnakeStatus::Tracking)
      {
        ++lost;
        continue;
      }
      const Errors e = compare(r.moments, truthMoments(gt));
      ec.push_back(e.centroid_px);
      ea.push_back(e.area_rel * 100);
      ep.push_back(e.phi_deg);
      el.push_back(e.l_rel * 100);
      eh.push_back(e.h_rel * 100);
    }
    add("moving: lost frames", lost, 0, true, "frames");
    add("moving: centroid error p95", percentile(ec, 0.95), 0.5, true, "px");
    add("moving: area error p95", percentile(ea, 0.95), 2.0, true, "%");
    add("moving: Phi error p95", percentile(ep, 0.95), 0.5, true, "deg");
    add("moving: l error p95", percentile(el, 0.95), 2.0, true, "%");
    add("moving: h error p95", percentile(eh, 0.95), 2.0, true, "%");
    add("moving: centroid error max", percentile(ec, 1.0), 0.5, true, "px");
  }
  // 2. relative position of a plate held at 1.0 m (textured room, noise), 60 frames
  {
    convoy_sim::PlateShot shot;
    shot.camera = cam;
    shot.background = convoy_sim::PlateShot::Background::Textured;
    shot.noise_std = 2.0;
    shot.seed = 5;
    shot.T_camera_plate = convoy_sim::plateFacingCamera(1.0);
    SnakeParams p;
    Snake snake(p);
    snake.setColourModel(targetColourModel(p));
    ImageView view;
    std::vector<double> depth, x, y;
    for (int f = 0; f < 61; ++f)
    {
      shot.frame_index = f;
      const convoy_sim::RgbaImage img = convoy_sim::renderPlateShot(shot);
      view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8");
      const SnakeResult r = snake.track(view);
      if (f == 0 || r.status != SnakeStatus::Tracking)
        continue;
      const RelativePosition rp = computeRelativePosition(
          { r.moments.xc, r.moments.yc, r.moments.l, r.moments.h, r.moments.phi }, k, ip);
      depth.push_back(rp.depth_m);
      x.push_back(rp.body.x());
      y.push_back(rp.body.y());
    }
    const double md = mean(depth);
    double vx = 0, vy = 0;
    const double mx = mean(x), my = mean(y);
    for (size_t i = 0; i < x.size(); ++i)
    {
      vx += (x[i] - mx) * (x[i] - mx);
      vy += (y[i] - my) * (y[i] - my);
    }
    add("static 1.0 m: tracked frames", depth.size(), 60, false, "of 60");
    add("static 1.0 m: depth error", std::fabs(md - 1.0) * 100, 2.0, true, "%");
    add("static 1.0 m: breadcrumb std", std::sqrt((vx + vy) / std::max<size_t>(1, x.size())) * 100, 1.0, true, "cm");
  }
  // 3. the thesis's test (Fig 3.10): plate at 1.0 m yawed 0 -> 80 -> 0 deg by hand (small roll and
  // pitch wander), switching rule: breadcrumb std (thesis: 2.5 cm)
  {
    convoy_sim::PlateShot shot;
    shot.camera = cam;
    shot.background = convoy_sim::PlateShot::Background::Textured;
    shot.noise_std = 2.0;
    shot.seed = 9;
    SnakeParams p;
    Snake snake(p);
    snake.setColourModel(targetColourModel(p));
    ImageView view;
    std::vector<double> x, y;
    int lost = 0;
    const int n = 90;
    for (int f = 0; f <= n; ++f)
    {
      const double yaw = 80.0 * std::sin(M_PI * f / n) * M_PI / 180;
      shot.T_camera_plate = convoy_sim::plateFacingCamera(1.0, yaw, 2.0 * M_PI / 180 * std::sin(0.3 * f),
                                                          2.0 * M_PI / 180 * std::cos(0.2 * f));
      shot.frame_index = f;
      const convoy_sim::RgbaImage img = convoy_sim::renderPlateShot(shot);
      view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8");
      const SnakeResult r = snake.track(view);
      if (r.status != SnakeStatus::Tracking)
      {
        ++lost;
        continue;
      }
      const RelativePosition rp = computeRelativePosition(
          { r.moments.xc, r.moments.yc, r.moments.l, r.moments.h, r.moments.phi }, k, ip);
      x.push_back(rp.body.x());
      y.push_back(rp.body.y());
    }
    double vx = 0, vy = 0;
    const double mx = mean(x), my = mean(y);
    for (size_t i = 0; i < x.size(); ++i)
    {
      vx += (x[i] - mx) * (x[i] - mx);
      vy += (y[i] - my) * (y[i] - my);
    }
    add("yaw 0-80-0 at 1.0 m: lost frames", lost, 0, true, "frames");
    add("yaw 0-80-0 at 1.0 m: breadcrumb std (switching)", std::sqrt((vx + vy) / std::max<size_t>(1, x.size())) * 100,
        2.5, true, "cm");
  }
  // 4. robustness: hue-only mode while the brightness ramps down to 40 %
  {
    convoy_sim::PlateShot shot;
    shot.camera = cam;
    shot.background = convoy_sim::PlateShot::Background::Distractors;
    shot.noise_std = 2.0;
    shot.seed = 13;
    shot.T_camera_plate = convoy_sim::plateFacingCamera(1.2, 0.2, 0.0, 0.05, 0.05);
    SnakeParams p;
    p.mode = ColourMode::HueOnly;
    Snake snake(p);
    snake.setColourModel(targetColourModel(p));
    ImageView view;
    int lost = 0;
    std::vector<double> ec;
    for (int f = 0; f <= 60; ++f)
    {
      shot.gain = 1.0 - 0.6 * f / 60.0;
      shot.frame_index = f;
      convoy_sim::PlateGroundTruth gt;
      const convoy_sim::RgbaImage img = convoy_sim::renderPlateShot(shot, &gt);
      view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8");
      const SnakeResult r = snake.track(view);
      if (r.status != SnakeStatus::Tracking)
        ++lost;
      else
        ec.push_back(compare(r.moments, truthMoments(gt)).centroid_px);
    }
    add("hue-only, brightness 100 -> 40 %: lost frames", lost, 0, true, "frames");
    add("hue-only, brightness 100 -> 40 %: centroid error max", percentile(ec, 1.0), 0.5, true, "px");
  }
  // 4b. the hsv model (default mode) through the corner_obstacle scenario's dip: 100 -> 60 % over
  // 7 s at 30 Hz and back (the model's S/V adaptation follows it)
  {
    convoy_sim::PlateShot shot;
    shot.camera = cam;
    shot.background = convoy_sim::PlateShot::Background::Distractors;
    shot.noise_std = 2.0;
    shot.seed = 15;
    shot.T_camera_plate = convoy_sim::plateFacingCamera(1.2, 0.2, 0.0, 0.05, 0.05);
    SnakeParams p;
    Snake snake(p);
    snake.setColourModel(targetColourModel(p));
    ImageView view;
    int lost = 0;
    for (int f = 0; f <= 420; f += 2)
    {
      shot.gain = f <= 210 ? 1.0 - 0.4 * f / 210.0 : 0.6 + 0.4 * (f - 210) / 210.0;
      shot.frame_index = f;
      const convoy_sim::RgbaImage img = convoy_sim::renderPlateShot(shot);
      view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8");
      for (int rep = 0; rep < 2; ++rep)  // 30 Hz: two frames per rendered gain step
        lost += snake.track(view).status != SnakeStatus::Tracking ? 1 : 0;
    }
    add("hsv (adaptive S/V), brightness 100 -> 60 -> 100 % over 14 s: lost frames", lost, 0, true, "frames");
  }
  // 5. robustness: 30 % of the plate occluded (a box between camera and plate, from image right)
  {
    convoy_sim::PlateShot shot;
    shot.camera = cam;
    shot.background = convoy_sim::PlateShot::Background::Textured;
    shot.noise_std = 2.0;
    shot.seed = 17;
    shot.T_camera_plate = convoy_sim::plateFacingCamera(1.0);
    SnakeParams p;
    Snake snake(p);
    snake.setColourModel(targetColourModel(p));
    ImageView view;
    int partial = 0, tracking = 0, n = 0;
    for (int f = 0; f < 20; ++f)
    {
      if (f == 5)
      {
        // world: camera at (0, 0, 0.3) looking along +x; the plate spans world y in [-0.045, 0.045]
        // at x = 1. Occlude 30 % of its width from image right (world -y) with a box at x = 0.7.
        const double edge = (-0.045 + 0.3 * 0.09) * 0.7;
        convoy_sim::BoxObstacle b;
        b.x = 0.7;
        b.size_x = 0.02;
        b.size_y = 0.6;
        b.y = edge - 0.3;
        b.height = 1.2;
        shot.obstacles = { b };
      }
      shot.frame_index = f;
      const convoy_sim::RgbaImage img = convoy_sim::renderPlateShot(shot);
      view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8");
      const SnakeResult r = snake.track(view);
      if (f < 8)
        continue;  // let it settle on the occluded shape
      ++n;
      tracking += r.status == SnakeStatus::Tracking ? 1 : 0;
      partial += (r.status == SnakeStatus::Tracking && (r.flags & kFlagPartial)) ? 1 : 0;
    }
    add("30 % occluded: tracked frames", tracking, n, false, "of " + std::to_string(n));
    add("30 % occluded: flagged partial", partial, n, false, "of " + std::to_string(n));
  }
  // 6. robustness: the plate leaves the image (to the right) and comes back
  {
    convoy_sim::PlateShot shot;
    shot.camera = cam;
    shot.background = convoy_sim::PlateShot::Background::Distractors;
    shot.noise_std = 2.0;
    shot.seed = 19;
    SnakeParams p;
    Snake snake(p);
    snake.setColourModel(targetColourModel(p));
    ImageView view;
    int tracked_while_out = 0, late_reacquire = 0, out_frames = 0;
    bool prev_out = false;
    int back_at = -1, reacquired_at = -1;
    const int n = 100;
    for (int f = 0; f <= n; ++f)
    {
      const double right = 0.7 * std::sin(M_PI * f / n);  // 0 -> 0.7 m -> 0 at 1.0 m
      shot.T_camera_plate = convoy_sim::plateFacingCamera(1.0, 0.0, 0.0, 0.0, right);
      shot.frame_index = f;
      convoy_sim::PlateGroundTruth gt;
      const convoy_sim::RgbaImage img = convoy_sim::renderPlateShot(shot, &gt);
      view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8");
      const SnakeResult r = snake.track(view);
      double minu = 1e9;
      for (const auto& c : gt.inner_corners_px)
        minu = std::min(minu, c.x());
      const bool out = minu > cam.width - 0.5;  // the whole inner plate is right of the image
      if (out)
      {
        ++out_frames;
        if (r.status == SnakeStatus::Tracking)
          ++tracked_while_out;
      }
      if (prev_out && !out && gt.inside_image == false)
        back_at = -1;
      if (!out && gt.inside_image && back_at < 0 && out_frames > 0)
        back_at = f;  // first frame fully back in the image
      if (back_at >= 0 && reacquired_at < 0 && r.status == SnakeStatus::Tracking)
        reacquired_at = f;
      prev_out = out;
    }
    late_reacquire = (back_at < 0 || reacquired_at < 0) ? 99 : reacquired_at - back_at;
    add("leaving the image: frames out", out_frames, 1, false, "frames");
    add("leaving the image: tracked while out", tracked_while_out, 0, true, "frames");
    add("leaving the image: frames to re-acquire once fully back", late_reacquire, 0, true, "frames");
  }

  std::ostringstream csv;
  csv << "metric,value,goal,pass\n";
  int failed = 0;
  for (const auto& m : metrics)
  {
    std::printf("%-60s %10.4f   goal %-12s %s\n", m.name.c_str(), m.value, m.goal_text.c_str(),
                m.pass ? "ok" : "MISSED");
    csv << "\"" << m.name << "\"," << m.value << ",\"" << m.goal_text << "\"," << (m.pass ? "yes" : "no") << "\n";
    failed += m.pass ? 0 : 1;
  }
  if (!out_path.empty())
  {
    std::ofstream(out_path) << csv.str();
    std::printf("wrote %s\n", out_path.c_str());
  }
  std::printf("%d of %zu metrics meet their goal\n", static_cast<int>(metrics.size()) - failed, metrics.size());
  return failed ? 1 : 0;
}

/// Draws the snake's contour (yellow; red while lost) and centroid into a BGR copy of the frame.
cv::Mat overlay(const convoy_sim::RgbaImage& img, const SnakeResult& r)
{
  cv::Mat rgba(img.height, img.width, CV_8UC4, const_cast<std::uint8_t*>(img.data.data()), img.step), bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  std::vector<cv::Point> pts;
  for (const auto& p : r.contour)
    pts.emplace_back(static_cast<int>(std::lround(p.x() * 4)), static_cast<int>(std::lround(p.y() * 4)));
  const cv::Scalar colour = r.status == SnakeStatus::Tracking ? cv::Scalar(0, 255, 255) : cv::Scalar(0, 0, 255);
  cv::polylines(bgr, std::vector<std::vector<cv::Point>>{ pts }, true, colour, 1, cv::LINE_AA, 2);
  const cv::Point c(static_cast<int>(std::lround(r.moments.xc)), static_cast<int>(std::lround(r.moments.yc)));
  cv::drawMarker(bgr, c, colour, cv::MARKER_CROSS, 8, 1);
  return bgr;
}

/// docs/images/tracking_overlay.png: the snake on a yawed, rolled plate over distractors, and on a
/// 30 % occluded plate (crops around the plate, magnified).
int snapshot(int argc, char** argv)
{
  const std::string out_path = argValue(argc, argv, "--out", "tracking_overlay.png");
  std::vector<cv::Mat> panels;
  for (int k = 0; k < 2; ++k)
  {
    convoy_sim::PlateShot shot;
    shot.camera = camera(640, 480);
    shot.background = convoy_sim::PlateShot::Background::Distractors;
    shot.noise_std = 2.0;
    shot.seed = 31;
    shot.T_camera_plate = k == 0 ? convoy_sim::plateFacingCamera(1.0, 35 * M_PI / 180, 0.0, 8 * M_PI / 180)
                                 : convoy_sim::plateFacingCamera(1.0);
    SnakeParams p;
    Snake snake(p);
    snake.setColourModel(targetColourModel(p));
    ImageView view;
    SnakeResult r;
    convoy_sim::RgbaImage img;
    for (int f = 0; f < 12; ++f)
    {
      if (k == 1 && f == 4)
      {
        convoy_sim::BoxObstacle b;  // covers 30 % of the plate's width from image right (see accuracy)
        b.x = 0.7;
        b.size_x = 0.02;
        b.size_y = 0.6;
        b.y = (-0.045 + 0.3 * 0.09) * 0.7 - 0.3;
        b.height = 1.2;
        b.colour = { 90.f, 90.f, 200.f };
        shot.obstacles = { b };
      }
      shot.frame_index = f;
      img = convoy_sim::renderPlateShot(shot);
      view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8");
      r = snake.track(view);
    }
    cv::Mat full = overlay(img, r);
    const cv::Rect crop(static_cast<int>(r.moments.xc) - 80, static_cast<int>(r.moments.yc) - 60, 160, 120);
    cv::Mat big;
    cv::resize(full(crop & cv::Rect(0, 0, full.cols, full.rows)), big, cv::Size(480, 360), 0, 0, cv::INTER_NEAREST);
    char text[160];
    std::snprintf(text, sizeof(text), "%s  %s%s  A=%.0f px2  Phi=%.1f deg",
                  k == 0 ? "yaw 35, roll 8 deg" : "30 % occluded", statusName(r.status),
                  (r.flags & kFlagPartial) ? " (partial)" : "", r.moments.m00, r.moments.phi * 180 / M_PI);
    cv::putText(big, text, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    panels.push_back(big);
  }
  cv::Mat both;
  cv::hconcat(panels, both);
  if (!cv::imwrite(out_path, both))
  {
    std::cerr << "tracking_eval: cannot write " << out_path << "\n";
    return 2;
  }
  std::printf("wrote %s\n", out_path.c_str());
  return 0;
}

int depthStudy(int argc, char** argv)
{
  const std::string out_path = argValue(argc, argv, "--out", "");
  const double step = std::stod(argValue(argc, argv, "--step", "5"));
  DepthStudy study(1.0, 2.0);
  std::ostringstream csv;
  csv << "series,yaw_deg,pitch_deg,roll_deg,tracked,phi_deg,err_major,err_minor,err_switch,an_err_major,an_err_minor,"
         "an_err_switch\n";
  std::printf("gamma (snake) minor %.3f major %.3f; (analytic) minor %.3f major %.3f m px\n", study.gains().minor,
              study.gains().major, study.gains().an_minor, study.gains().an_major);
  auto row = [&](const char* series, const DepthPoint& p) {
    char line[512];
    std::snprintf(line, sizeof(line), "%s,%g,%g,%g,%d,%.4f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f\n", series, p.yaw_deg,
                  p.pitch_deg, p.roll_deg, p.tracked ? 1 : 0, p.phi_deg, p.err_major, p.err_minor, p.err_switch,
                  p.an_err_major, p.an_err_minor, p.an_err_switch);
    csv << line;
  };
  for (double r : { 0.0, 5.0, 10.0, 15.0, 20.0 })
    for (double y = 0; y <= 90.0 + 1e-9; y += step)
      row("roll", study.run(y, 0.0, r));
  for (double pt : { 5.0, 10.0, 15.0, 20.0 })
    for (double y = 0; y <= 90.0 + 1e-9; y += step)
      row("pitch", study.run(y, pt, 0.0));
  if (!out_path.empty())
  {
    std::ofstream(out_path) << csv.str();
    std::printf("wrote %s\n", out_path.c_str());
  }
  else
    std::cout << csv.str();
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  const std::string cmd = argc > 1 ? argv[1] : "";
  try
  {
    if (cmd == "bench")
      return bench(argc, argv);
    if (cmd == "accuracy")
      return accuracy(argc, argv);
    if (cmd == "depth-study")
      return depthStudy(argc, argv);
    if (cmd == "snapshot")
      return snapshot(argc, argv);
    if (cmd == "video")
      return video(argc, argv);
    if (cmd == "sensing")
      return sensingEval(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << "tracking_eval: " << e.what() << "\n";
    return 2;
  }
  std::cerr
      << "usage: tracking_eval bench|accuracy|depth-study|snapshot|video|sensing [--out FILE.csv] [--frames N] [--step DEG]\n";
  return 2;
}
