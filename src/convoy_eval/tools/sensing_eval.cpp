// tracking_eval sensing (sensing_eval.h): the thesis's breadcrumb-scatter tests through the simulated
// camera device. Every frame is what the vehicle_sim nodelet would publish for the scenario's first
// follower (convoy_sim::SimCamera with the scenario's sensing profile, its CameraInfo with the lens
// distortion), tracked by the snake as the tracker nodelet does (colour model from the target colour,
// the contour rectified through the CameraInfo, ContourRectifier) and turned into a breadcrumb by the
// interface's maths (computeRelativePosition with the CameraInfo's intrinsics), at 1 Hz by the
// interface's BreadcrumbSchedule.
//   stationary: the target stands `distance` m ahead of the standing follower (the thesis's Sec 4.2
//               measurement behind its 5 cm = 3 sigma uniqueness radius: sigma ~1.7 cm), 60 s;
//   yaw:        the target turns in place 0 -> 80 -> 0 deg over 36 s, held by hand (roll and pitch
//               wander 2 deg, the circle scenario's hand-held jitter; the thesis's Fig 3.10: 2.5 cm).
// The scatter is sqrt(var x + var y) of the body-frame positions (the radius the uniqueness test
// compares), of the 1 Hz breadcrumbs and of every frame's position.
// --pan-amplitude-deg A (--pan-period-s T): the camera on the simulated pan joint (docs/pan.md) turns
// A sin(2 pi t / T) meanwhile, and every position goes into the body through the pan at its image
// stamp, as the interface does through tf; the mean error against the true target position then
// says whether a moving camera still gives correct crumbs (the issue-11 "pan moving vs still" table),
// and fixed_mount_error_cm what a fixed-mount assumption would have made of the same frames.
#include "sensing_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <sensor_msgs/CameraInfo.h>

#include <convoy_sim/camera_model.h>
#include <convoy_sim/camera_scenario.h>
#include <convoy_sim/pan_joint.h>
#include <convoy_sim/scenario.h>
#include <convoy_sim/sim_camera.h>

#include "convoy_tracking/breadcrumb_schedule.h"
#include "convoy_tracking/contour_rectifier.h"
#include "eval_common.h"

namespace convoy_tracking_eval
{
namespace
{
std::string arg(int argc, char** argv, const std::string& name, const std::string& def)
{
  for (int i = 2; i + 1 < argc; ++i)
    if (argv[i] == name)
      return argv[i + 1];
  return def;
}
bool flag(int argc, char** argv, const std::string& name)
{
  for (int i = 2; i < argc; ++i)
    if (argv[i] == name)
      return true;
  return false;
}

/// The scatter radius sqrt(var x + var y) of points, m.
double scatter(const std::vector<Eigen::Vector2d>& p)
{
  if (p.size() < 2)
    return NAN;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : p)
    mean += q;
  mean /= static_cast<double>(p.size());
  double s = 0.0;
  for (const auto& q : p)
    s += (q - mean).squaredNorm();
  return std::sqrt(s / static_cast<double>(p.size() - 1));
}

/// The same radius from the median absolute deviations (1.4826 MAD per axis: the std for normal data),
/// which one lost-and-reacquired outlier does not dominate, m.
double robustScatter(const std::vector<Eigen::Vector2d>& p)
{
  if (p.size() < 2)
    return NAN;
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  double s2 = 0.0;
  for (int axis = 0; axis < 2; ++axis)
  {
    std::vector<double> v;
    for (const auto& q : p)
      v.push_back(q[axis]);
    const double m = median(v);
    for (double& x : v)
      x = std::fabs(x - m);
    const double sigma = 1.4826 * median(v);
    s2 += sigma * sigma;
  }
  return std::sqrt(s2);
}

sensor_msgs::CameraInfo cameraInfo(const convoy_sim::PinholeCamera& c)
{
  // what vehicle_sim publishes
  sensor_msgs::CameraInfo info;
  info.width = c.width;
  info.height = c.height;
  info.distortion_model = "plumb_bob";
  info.D = { c.distortion.k1, c.distortion.k2, c.distortion.p1, c.distortion.p2, c.distortion.k3 };
  info.K = { c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0 };
  info.R = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  info.P = { c.fx, 0.0, c.cx, 0.0, 0.0, c.fy, c.cy, 0.0, 0.0, 0.0, 1.0, 0.0 };
  return info;
}

struct Result
{
  double crumb_scatter_m = NAN, crumb_robust_m = NAN, frame_scatter_m = NAN, mean_depth_error_m = NAN,
         mean_lateral_error_m = NAN;
  double rms_error_m = NAN;              ///< every frame's position against the true target position
  double fixed_mount_rms_error_m = NAN;  ///< the same frames through the fixed mount (ignoring the pan)
  int crumbs = 0, frames = 0, lost_frames = 0;
};

struct PanMotion
{
  double amplitude_rad = 0.0;  ///< 0: the camera stays still
  double period_s = 4.0;
};

Result run(const convoy_sim::Scenario& scenario, bool yaw_study, double distance_m, double seconds, bool trace,
           const PanMotion& pan_motion)
{
  convoy_sim::CameraSetup setup = convoy_sim::cameraSetupFromScenario(scenario, scenario.followers.front().name);
  // a plate on a stand (stationary) or held by hand (yaw: the circle scenario's wander, roll and pitch)
  setup.jitter = convoy_sim::PlateJitter();
  if (yaw_study)
  {
    setup.jitter.roll_rad = 2.0 * M_PI / 180.0;
    setup.jitter.pitch_rad = 2.0 * M_PI / 180.0;
    setup.jitter.period_s = 4.0;
  }
  convoy_sim::SimCamera cam(setup);
  // the VC-C4's joint, commanded every frame to the sinusoid's value one frame on (its slew, 90 deg/s,
  // is faster than the sinusoid's peak rate for the amplitudes used): angleAt is the pan at any instant
  convoy_sim::PanJoint pan(convoy_sim::PanJoint::Limits{ 98.0 * M_PI / 180.0, 90.0 * M_PI / 180.0 });
  if (pan_motion.amplitude_rad > 0.0)
    cam.setPan(&pan);
  Eigen::Isometry3d link_to_optical = Eigen::Isometry3d::Identity();
  link_to_optical.linear() = convoy_sim::cameraLinkToOptical();
  const convoy_sim::PinholeCamera& c = cam.camera();
  ContourRectifier rectifier;
  std::string err;
  rectifier.setCameraInfo(cameraInfo(c), &err);
  if (!err.empty())
    throw std::runtime_error("sensing: CameraInfo: " + err);
  Intrinsics k;
  k.fx = c.fx;
  k.fy = c.fy;
  k.cx = c.cx;
  k.cy = c.cy;
  InterfaceParams ip;
  ip.camera_in_body = Eigen::Vector3d(setup.mount.x, setup.mount.y, setup.mount.z);
  SnakeParams sp;
  Snake snake(sp);
  snake.setColourModel(targetColourModel(sp));
  BreadcrumbSchedule schedule(ip.breadcrumb_rate_hz);
  ImageView view;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(4) * c.width * c.height);

  const double rate = setup.rate_hz, turn_s = 36.0, peak = 80.0 * M_PI / 180.0;
  const double duration = yaw_study ? turn_s : seconds;
  const int n = static_cast<int>(std::lround(duration * rate));
  const convoy_sim::VehicleMotion self{ { 0.0, 0.0, 0.0 }, 0.0, 0.0 };
  std::vector<Eigen::Vector2d> crumbs, frames;
  Result out;
  double depth_err = 0.0, lateral_err = 0.0, sq_err = 0.0, sq_fixed = 0.0;
  for (int f = 0; f <= n; ++f)
  {
    const double t = f / rate;
    if (pan_motion.amplitude_rad > 0.0)
      pan.command(t, pan_motion.amplitude_rad * std::sin(2.0 * M_PI * (t + 1.0 / rate) / pan_motion.period_s));
    convoy_sim::VehicleMotion target{ { distance_m, 0.0, 0.0 }, 0.0, 0.0 };
    if (yaw_study)
    {
      target.pose.yaw = peak * std::sin(M_PI * t / turn_s);
      target.omega = peak * M_PI / turn_s * std::cos(M_PI * t / turn_s);
    }
    cam.render(self, &target, {}, t, static_cast<std::uint64_t>(f), true, img.data(), c.width, c.height, 4u * c.width);
    view.set(img.data(), img.size(), c.width, c.height, 4u * c.width, "rgba8");
    const SnakeResult r = snake.track(view);
    const bool crumb_due = schedule.due(static_cast<std::int64_t>(std::llround(t * 1e9)));
    if (t < 1.0)
      continue;  // acquisition and the auto-exposure's first frames
    ++out.frames;
    if (r.status != SnakeStatus::Tracking)
    {
      if (trace)
        std::printf("    lost  t %6.2f s  target yaw %5.1f deg  %s: %s  area %.0f px2\n", t,
                    target.pose.yaw * 180.0 / M_PI, statusName(r.status), reasonName(r.reason), r.moments.m00);
      ++out.lost_frames;
      continue;
    }
    const ContourMoments m = rectifier.active() ? rectifier.moments(r.contour) : r.moments;
    const RelativePosition rp = computeRelativePosition({ m.xc, m.yc, m.l, m.h, m.phi }, k, ip);
    if (!rp.valid)
    {
      ++out.lost_frames;
      continue;
    }
    // into the body through the pan at the image stamp (the interface: tf base_link <- optical at the stamp)
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.linear() = Eigen::AngleAxisd(pan.angleAt(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d body = convoy_sim::baseToCameraLink(setup.mount) * turn * link_to_optical * rp.camera;
    const Eigen::Vector3d fixed = convoy_sim::baseToOptical(setup.mount) * rp.camera;
    const Eigen::Vector2d p(body.x(), body.y()), truth(distance_m, 0.0);
    frames.push_back(p);
    depth_err += p.x() - distance_m;
    lateral_err += p.y();
    sq_err += (p - truth).squaredNorm();
    sq_fixed += (Eigen::Vector2d(fixed.x(), fixed.y()) - truth).squaredNorm();
    if (crumb_due)
    {
      crumbs.push_back(p);
      if (trace)
        std::printf("    crumb t %6.2f s  target yaw %5.1f deg  x %.4f m  y %+.4f m\n", t,
                    target.pose.yaw * 180.0 / M_PI, p.x(), p.y());
    }
  }
  out.crumbs = static_cast<int>(crumbs.size());
  out.crumb_scatter_m = scatter(crumbs);
  out.crumb_robust_m = robustScatter(crumbs);
  out.frame_scatter_m = scatter(frames);
  if (!frames.empty())
  {
    out.mean_depth_error_m = depth_err / static_cast<double>(frames.size());
    out.mean_lateral_error_m = lateral_err / static_cast<double>(frames.size());
    out.rms_error_m = std::sqrt(sq_err / static_cast<double>(frames.size()));
    out.fixed_mount_rms_error_m = std::sqrt(sq_fixed / static_cast<double>(frames.size()));
  }
  return out;
}
}  // namespace

int sensingEval(int argc, char** argv)
{
  const std::string file = arg(argc, argv, "--scenario", "");
  const std::string realism = arg(argc, argv, "--realism", "");
  const std::string only = arg(argc, argv, "--only", "");
  const std::string study = arg(argc, argv, "--study", "both");
  const double distance = std::stod(arg(argc, argv, "--distance", "1.5"));
  const double seconds = std::stod(arg(argc, argv, "--seconds", "60"));
  const int seed = std::stoi(arg(argc, argv, "--seed", "1"));
  const bool csv = flag(argc, argv, "--csv");
  const bool trace = flag(argc, argv, "--trace");
  PanMotion pan;
  pan.amplitude_rad = std::stod(arg(argc, argv, "--pan-amplitude-deg", "0")) * M_PI / 180.0;
  pan.period_s = std::stod(arg(argc, argv, "--pan-period-s", "4"));
  if (!(pan.amplitude_rad >= 0.0 && pan.amplitude_rad <= 60.0 * M_PI / 180.0) || !(pan.period_s >= 1.0))
  {
    std::fprintf(stderr, "tracking_eval sensing: --pan-amplitude-deg must be in [0, 60] deg, --pan-period-s >= 1 s\n");
    return 2;
  }
  if (file.empty() || !(distance > 0.3) || !(seconds >= 5.0) ||
      (study != "stationary" && study != "yaw" && study != "both"))
  {
    std::fprintf(
        stderr,
        "usage: tracking_eval sensing --scenario FILE [--realism clean|thesis_hardware] [--only EFFECT]\n"
        "       [--study stationary|yaw|both] [--distance M (> 0.3)] [--seconds S (>= 5)] [--seed N] [--csv] [--trace]\n"
        "       [--pan-amplitude-deg A (the camera pans A sin(2 pi t / T))] [--pan-period-s T]\n");
    return 2;
  }
  convoy_sim::Scenario s = convoy_sim::loadScenario(file, realism);
  s.seed = seed;
  std::string config = convoy_sim::realismName(s.realism);
  if (!only.empty())
  {
    convoy_sim::keepOnlyEffect(&s, realism.empty() ? convoy_sim::kDefaultRealism : convoy_sim::parseRealism(realism),
                               only);
    config = "clean+" + only;
  }
  if (!csv)
    std::printf("sensing: %s, camera %s, seed %d, target %.2f m ahead of the follower\n", file.c_str(), config.c_str(),
                seed, distance);
  for (const char* st : { "stationary", "yaw" })
  {
    if (study != "both" && study != st)
      continue;
    const Result r = run(s, std::string(st) == "yaw", distance, seconds, trace && !csv, pan);
    if (csv)
      std::printf("%s,%s,%d,%.4f,%.4f,%d,%d,%d,%.4f,%.4f,%.4f,%.1f,%.4f,%.4f\n", st, config.c_str(), seed,
                  100.0 * r.crumb_scatter_m, 100.0 * r.frame_scatter_m, r.crumbs, r.frames, r.lost_frames,
                  100.0 * r.mean_depth_error_m, 100.0 * r.mean_lateral_error_m, 100.0 * r.crumb_robust_m,
                  pan.amplitude_rad * 180.0 / M_PI, 100.0 * r.rms_error_m, 100.0 * r.fixed_mount_rms_error_m);
    else
      std::printf(
          "  %-10s breadcrumb scatter %.3f cm (robust %.3f cm; %d crumbs at 1 Hz), every frame %.3f cm (%d frames, %d lost), "
          "mean error depth %+.2f cm lateral %+.2f cm\n",
          st, 100.0 * r.crumb_scatter_m, 100.0 * r.crumb_robust_m, r.crumbs, 100.0 * r.frame_scatter_m, r.frames,
          r.lost_frames, 100.0 * r.mean_depth_error_m, 100.0 * r.mean_lateral_error_m);
    if (!csv && pan.amplitude_rad > 0.0)
      std::printf(
          "  %-10s pan %.1f deg amplitude, %.1f s period: rms error %.3f cm (through the fixed mount %.3f cm)\n", st,
          pan.amplitude_rad * 180.0 / M_PI, pan.period_s, 100.0 * r.rms_error_m, 100.0 * r.fixed_mount_rms_error_m);
  }
  return 0;
}

}  // namespace convoy_tracking_eval
