#include "convoy_tracking/interface_ros.h"

#include <convoy_common/validation.h>
#include "convoy_tracking/interface_conversions.h"

#include <convoy_common/stage_clock.h>
#include <convoy_msgs/StageTiming.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <sys/stat.h>

#include <Eigen/Geometry>
#include <camera_info_manager/camera_info_manager.h>
#include <convoy_msgs/Breadcrumb.h>
#include <image_geometry/pinhole_camera_model.h>
#include <ros/package.h>

namespace convoy_tracking
{
namespace
{
/// ROS_HOME, or ~/.ros as roslaunch and camera_info_manager take it.
std::string rosHome()
{
  const char* home = std::getenv("ROS_HOME");
  if (home && *home)
    return home;
  const char* user = std::getenv("HOME");
  return std::string(user ? user : "") + "/.ros";
}

bool fileExists(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/// The canonical form of `path`'s longest existing ancestor (or of path itself) plus the rest.
std::string canonical(const std::string& path)
{
  std::string head = path, tail;
  while (!head.empty())
  {
    char buf[PATH_MAX];
    if (::realpath(head.c_str(), buf))
      return std::string(buf) + tail;
    const size_t slash = head.find_last_of('/');
    if (slash == std::string::npos)
      break;
    tail = head.substr(slash) + tail;
    head = head.substr(0, slash);
  }
  return path;
}
}  // namespace

InterfaceRos::InterfaceRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), diagnostics_(nh, pnh)
{
  InterfaceParams& p = params_;
  std::vector<std::string> known;
  const auto param = [&](const std::string& name, auto& field, const auto& fallback) {
    known.push_back(name);
    pnh_.param(name, field, fallback);
  };
  param("depth_gain", p.depth_gain, p.depth_gain);
  param("focal_length_px", p.focal_length_px, p.focal_length_px);
  double switch_deg = p.switch_angle_rad * 180.0 / M_PI;
  param("switch_angle_deg", switch_deg, switch_deg);
  p.switch_angle_rad = switch_deg * M_PI / 180.0;
  param("depth_axis", p.depth_axis, p.depth_axis);
  param("breadcrumb_rate_hz", p.breadcrumb_rate_hz, p.breadcrumb_rate_hz);
  param("camera_x", p.camera_in_body.x(), p.camera_in_body.x());
  param("camera_y", p.camera_in_body.y(), p.camera_in_body.y());
  param("camera_z", p.camera_in_body.z(), p.camera_in_body.z());
  param("use_tf", use_tf_, use_tf_);
  param("max_state_age_s", max_state_age_s_, max_state_age_s_);
  param("focal_tolerance", p.focal_tolerance, p.focal_tolerance);
  param("calibration_file", calibration_file_, std::string());
  param("camera_info_url", camera_info_url_, std::string());
  param("camera_info_wait_s", camera_info_wait_s_, camera_info_wait_s_);
  known.push_back("calibration_timeout_s");  // read by the calibrate service
  std::string ns = nh_.getNamespace();
  while (!ns.empty() && ns.front() == '/')
    ns.erase(0, 1);
  // the user's calibration (what the calibrate service wrote) overrides the launch file's values
  param("user_calibration_file", user_calibration_file_,
        rosHome() + "/convoy/" + (ns.empty() ? std::string("default") : ns) + "/calibration.yaml");
  bool load_user = true;
  param("load_user_calibration", load_user, load_user);
  std::string calibration_source = calibration_file_.empty() ? "parameters" : calibration_file_;
  if (load_user && fileExists(user_calibration_file_))
  {
    std::string yerr;
    if (!readCalibrationYaml(user_calibration_file_, &p.focal_length_px, &p.depth_gain, &yerr))
      throw std::invalid_argument("parameter 'user_calibration_file': " + yerr +
                                  " (fix or remove it, or set load_user_calibration: false)");
    calibration_source = user_calibration_file_;
  }
  param("base_frame", base_frame_, ns.empty() ? std::string("base_link") : ns + "/base_link");
  {
    using convoy_common::Range;
    convoy_common::ParamErrors errors;
    errors.merge(p.validate());
    errors.check("camera_info_wait_s", camera_info_wait_s_, Range::closed(0.0, 3600.0), "s");
    errors.check("max_state_age_s", max_state_age_s_, Range::leftOpen(0.0, 3600.0), "s");
    errors.require(!base_frame_.empty() && base_frame_.front() != '/', "base_frame", "'" + base_frame_ + "'",
                   "a tf2 frame name (non-empty, no leading '/')");
    // a misspelled key is an error, as an out-of-range value is (named with the nearest known key)
    std::vector<std::string> given;
    pnh_.getParamNames(given);
    errors.merge(convoy_common::unknownNames(convoy_common::namesUnder(given, pnh_.getNamespace()), known));
    convoy_common::throwIfInvalid(errors.str(), "interface " + pnh_.getNamespace() + ": invalid parameters");
  }
  ROS_INFO_STREAM("interface: depth gain "
                  << p.depth_gain << " m px, focal length " << p.focal_length_px << " px (from " << calibration_source
                  << "; a CameraInfo fx more than " << 100 * p.focal_tolerance << " % off it is refused), depth axis "
                  << p.depth_axis << ", switch at " << switch_deg << " deg, breadcrumbs at " << p.breadcrumb_rate_hz
                  << " Hz in " << base_frame_);

  diagnostics_.setHardwareID("interface");
  diagnostics_.add("breadcrumbs", this, &InterfaceRos::diagnose);
  if (use_tf_)
    tf_listener_.reset(new tf2_ros::TransformListener(tf_buffer_, nh_, false));  // on this queue, in order
  crumb_pub_ = nh_.advertise<convoy_msgs::Breadcrumb>("breadcrumb", 10);
  position_pub_ = nh_.advertise<convoy_msgs::Breadcrumb>("leader_position", 10);
  timing_pub_ = nh_.advertise<convoy_msgs::StageTiming>("pipeline_timing", 20);
  schedule_.reset(new BreadcrumbSchedule(p.breadcrumb_rate_hz));

  reconfigure_server_.reset(new dynamic_reconfigure::Server<InterfaceConfig>(reconfigure_mutex_, pnh_));
  InterfaceConfig cfg;
  cfg.breadcrumb_rate_hz = p.breadcrumb_rate_hz;
  cfg.depth_axis = p.depth_axis;
  cfg.switch_angle_deg = switch_deg;
  reconfigure_server_->updateConfig(cfg);
  last_config_ = cfg;
  reconfigure_server_->setCallback([this](InterfaceConfig& c, uint32_t level) { reconfigure(c, level); });

  ros::AdvertiseServiceOptions opts = ros::AdvertiseServiceOptions::create<convoy_msgs::Calibrate>(
      "calibrate",
      [this](convoy_msgs::Calibrate::Request& req, convoy_msgs::Calibrate::Response& res) {
        return calibrate(req, res);
      },
      ros::VoidConstPtr(), &service_queue_);
  calibrate_srv_ = nh_.advertiseService(opts);
  service_spinner_.reset(new ros::AsyncSpinner(1, &service_queue_));
  service_spinner_->start();

  // Subscriptions and timers last: in a nodelet manager their callbacks run on the worker threads at
  // once, and must find every member built (subscribing before schedule_ existed crashed the manager
  // when a snake_state arrived during a slow start-up).
  if (camera_info_url_.empty())
    info_sub_ = nh_.subscribe("camera/camera_info", 2, &InterfaceRos::infoCallback, this);
  else
  {
    // the intrinsics from a calibration file (e.g. camera_calibration's ost.yaml); the topic is not used.
    // camera_info_manager also offers ~camera_info/set_camera_info, which stores into that URL.
    info_manager_.reset(new camera_info_manager::CameraInfoManager(ros::NodeHandle(pnh_, "camera_info"), "camera"));
    if (!info_manager_->validateURL(camera_info_url_) || !info_manager_->loadCameraInfo(camera_info_url_))
      ROS_ERROR_STREAM("interface: parameter 'camera_info_url' = '" << camera_info_url_ << "' cannot be loaded");
    urlTimerCallback(ros::WallTimerEvent());
    url_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), &InterfaceRos::urlTimerCallback, this);
  }
  state_sub_ = nh_.subscribe("snake_state", 5, &InterfaceRos::stateCallback, this);
}

InterfaceRos::~InterfaceRos()
{
  if (service_spinner_)
    service_spinner_->stop();
}

void InterfaceRos::reconfigure(InterfaceConfig& c, uint32_t)
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  InterfaceParams p = params_;
  p.breadcrumb_rate_hz = c.breadcrumb_rate_hz;
  p.depth_axis = c.depth_axis;
  p.switch_angle_rad = c.switch_angle_deg * M_PI / 180.0;
  const std::string err = p.validate();
  if (!err.empty())
  {
    // refused, never clamped: the server goes back to the last valid configuration
    ROS_ERROR_STREAM("interface: reconfigure refused: " << err << "; kept the last valid configuration");
    c = last_config_;
    return;
  }
  last_config_ = c;
  if (p.breadcrumb_rate_hz != params_.breadcrumb_rate_hz)
    schedule_->setRate(p.breadcrumb_rate_hz);
  params_ = p;
}

void InterfaceRos::stateCallback(const convoy_msgs::SnakeStateConstPtr& msg)
{
  const convoy_common::StageClock clock;
  // a breadcrumb when this state is the first at or after a point of the breadcrumb grid; and the
  // same relative position for every state on leader_position, not a breadcrumb (the planner's fit
  // takes those at breadcrumb_rate_hz): for whoever needs to know where the leader is now
  convoy_msgs::BreadcrumbPtr crumb, pos;
  std::string camera_frame;
  Eigen::Vector3d camera_point = Eigen::Vector3d::Zero();
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    if (latest_ && msg->header.stamp < latest_->header.stamp)
      ROS_WARN_THROTTLE(2.0, "interface: snake_state time went backwards (%.3f < %.3f); using the newer state",
                        msg->header.stamp.toSec(), latest_->header.stamp.toSec());
    latest_ = msg;
    ++state_count_;
    if (schedule_->due(static_cast<std::int64_t>(msg->header.stamp.toNSec())))
    {
      crumb.reset(new convoy_msgs::Breadcrumb);
      fillCrumb(*msg, crumb.get(), &camera_frame, &camera_point);
      was_lost_ = !crumb->valid;
      ++crumbs_;
      valid_crumbs_ += crumb->valid ? 1 : 0;
      if (crumb->valid)
        last_depth_m_ = crumb->depth_m;
    }
    if (position_pub_.getNumSubscribers() > 0)
    {
      pos.reset(new convoy_msgs::Breadcrumb);
      fillCrumb(*msg, pos.get(), &camera_frame, &camera_point);
    }
  }
  calibration_cv_.notify_all();
  // the frame's breadcrumb before its leader position: a planner that cycles on leader_position has it then
  if (crumb)
  {
    toBase(crumb.get(), camera_frame, camera_point);
    crumb_pub_.publish(crumb);
  }
  if (pos)
  {
    toBase(pos.get(), camera_frame, camera_point);
    position_pub_.publish(pos);
  }
  if (timing_pub_.getNumSubscribers() > 0)
  {
    convoy_msgs::StageTimingPtr timing(new convoy_msgs::StageTiming);
    timing->header.stamp = msg->header.stamp;
    timing->stage = "interface";
    timing->cpu_ms = clock.cpuMs();
    timing->start_mono_s = clock.startMonoS();
    timing->end_mono_s = convoy_common::StageClock::monoS();
    timing_pub_.publish(timing);
  }
  if (crumb)
    diagnostics_.update();
}

void InterfaceRos::infoCallback(const sensor_msgs::CameraInfoConstPtr& msg)
{
  applyCameraInfo(*msg, "camera/camera_info");
}

void InterfaceRos::urlTimerCallback(const ros::WallTimerEvent&)
{
  const std::string source = "camera_info_url " + camera_info_url_;
  if (info_manager_->isCalibrated())
  {
    applyCameraInfo(info_manager_->getCameraInfo(), source);
    return;
  }
  sensor_msgs::CameraInfo none;  // K = 0: refused as "not positive (an uncalibrated camera)"
  applyCameraInfo(none, source + " (no calibration there: a missing or unreadable file)");
}

void InterfaceRos::applyCameraInfo(const sensor_msgs::CameraInfo& msg, const std::string& source)
{
  // runs on a worker thread (topic) or the wall timer (camera_info_url)
  Intrinsics k;
  std::string err = intrinsicsFromMsg(msg, &k);
  bool changed = false, refused = false;
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    last_info_k_ = k;
    last_info_w_ = msg.width > 0 ? msg.width : (latest_ ? latest_->image_width : 0);
    last_info_h_ = msg.height > 0 ? msg.height : (latest_ ? latest_->image_height : 0);
    have_last_info_ = true;
    const bool was_refused = info_refused_, had_info = have_info_;
    const std::string old_error = info_error_;
    info_source_ = source;
    if (err.empty())
      recheckIntrinsics();
    else
    {
      info_refused_ = true;
      have_info_ = false;
      info_error_ = err;
    }
    refused = info_refused_;
    err = info_error_;
    changed = was_refused != info_refused_ || had_info != have_info_ || old_error != info_error_;
  }
  if (refused)
    ROS_ERROR_STREAM_THROTTLE(
        5.0, "interface: " << source << " refused: " << err << "; no breadcrumbs until a plausible CameraInfo arrives");
  else if (changed)
    ROS_INFO_STREAM("interface: intrinsics from " << source << ": fx " << k.fx << ", fy " << k.fy
                                                  << ", principal point (" << k.cx << ", " << k.cy << ") px");
  if (changed)
    diagnostics_.force_update();  // an ERROR (or its end) is seen at once, not at the next breadcrumb
}

void InterfaceRos::recheckIntrinsics()
{
  if (!have_last_info_)
    return;
  const std::string why = checkIntrinsics(last_info_k_, last_info_w_, last_info_h_, params_);
  info_refused_ = !why.empty();
  have_info_ = why.empty();
  info_error_ = why;
  if (have_info_)
    info_intrinsics_ = last_info_k_;
}

Intrinsics InterfaceRos::currentIntrinsics(const convoy_msgs::SnakeState& s, std::string* refused) const
{
  if (refused)
    *refused = info_refused_ ? "camera intrinsics refused (" + info_source_ + "): " + info_error_ : std::string();
  if (info_refused_)
    return last_info_k_;
  if (have_info_)
    return info_intrinsics_;
  // no CameraInfo yet: the camera's may still be on its way (it and the image travel separately)
  if (first_state_stamp_.isZero() || s.header.stamp < first_state_stamp_)
    first_state_stamp_ = s.header.stamp;
  if (refused && (s.header.stamp - first_state_stamp_).toSec() < camera_info_wait_s_)
    *refused = "no camera_info yet (the calibrated focal length is used if none arrives within camera_info_wait_s = " +
               std::to_string(camera_info_wait_s_) + " s)";
  return nominalIntrinsics(params_.focal_length_px, s.image_width, s.image_height);
}

void InterfaceRos::fillCrumb(const convoy_msgs::SnakeState& s, convoy_msgs::Breadcrumb* crumb,
                             std::string* camera_frame, Eigen::Vector3d* camera_point) const
{
  crumb->header.stamp = s.header.stamp;
  crumb->header.frame_id = base_frame_;
  crumb->phi_rad = s.phi_rad;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  crumb->position.x = crumb->position.y = crumb->position.z = nan;
  crumb->position_camera.x = crumb->position_camera.y = crumb->position_camera.z = nan;
  crumb->depth_m = crumb->bearing_rad = nan;
  const double age = (ros::Time::now() - s.header.stamp).toSec();
  const StateGate gate = gateState(s, age, max_state_age_s_);
  bool valid = gate == StateGate::Ok;
  if (gate == StateGate::TooOld)
  {
    ROS_WARN_THROTTLE(5.0, "interface: latest snake_state is %.2f s old (> max_state_age_s %.2f): invalid breadcrumb",
                      age, max_state_age_s_);
    valid = false;
  }
  if (valid)
  {
    const SnakeMeasurement m = measurementFromMsg(s);
    std::string refused;
    const Intrinsics k = currentIntrinsics(s, &refused);
    const RelativePosition rp = refused.empty() ? computeRelativePosition(m, k, params_) : RelativePosition();
    if (!refused.empty())
    {
      if (info_refused_)
        ROS_ERROR_STREAM_THROTTLE(5.0, "interface: invalid breadcrumb: " << refused);
      else
        ROS_WARN_STREAM_THROTTLE(5.0, "interface: invalid breadcrumb: " << refused);
      valid = false;
    }
    else if (!rp.valid)
    {
      ROS_WARN_STREAM_THROTTLE(5.0, "interface: snake_state unusable: " << rp.error);
      valid = false;
    }
    else
    {
      crumb->depth_m = rp.depth_m;
      crumb->bearing_rad = rp.bearing_rad;
      crumb->depth_axis = rp.axis == DepthAxis::Major ? convoy_msgs::Breadcrumb::AXIS_MAJOR
                                                      : convoy_msgs::Breadcrumb::AXIS_MINOR;
      crumb->position_camera.x = rp.camera.x();
      crumb->position_camera.y = rp.camera.y();
      crumb->position_camera.z = rp.camera.z();
      crumb->position.x = rp.body.x();
      crumb->position.y = rp.body.y();
      crumb->position.z = rp.body.z();
      *camera_frame = s.header.frame_id;
      *camera_point = rp.camera;
      crumb->flags |= crumbFlags(s, was_lost_);
    }
  }
  crumb->valid = valid;
}

void InterfaceRos::toBase(convoy_msgs::Breadcrumb* crumb, const std::string& camera_frame,
                          const Eigen::Vector3d& camera_point)
{
  // the camera in the body through tf at the image's stamp: a camera on a pan joint (docs/pan.md)
  // turns between frames, so the mount of another instant would put the crumb elsewhere
  if (!crumb->valid || !use_tf_ || camera_frame.empty())
    return;
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf_buffer_.lookupTransform(base_frame_, camera_frame, crumb->header.stamp);
  }
  catch (const tf2::TransformException& e)
  {
    // a fixed mount (static transforms only) is the same at every time; a moving one is not
    bool fixed = false;
    try
    {
      t = tf_buffer_.lookupTransform(base_frame_, camera_frame, ros::Time(0));
      fixed = t.header.stamp.isZero();
    }
    catch (const tf2::TransformException&)
    {
      ROS_WARN_STREAM_THROTTLE(10.0, "interface: no tf " << base_frame_ << " <- " << camera_frame << " (" << e.what()
                                                         << "); using the camera_x/y/z parameters");
      return;
    }
    if (!fixed)
    {
      ROS_WARN_STREAM_THROTTLE(2.0, "interface: no tf " << base_frame_ << " <- " << camera_frame
                                                        << " at the image stamp " << crumb->header.stamp << " ("
                                                        << e.what() << ") and the camera moves: invalid breadcrumb");
      crumb->valid = false;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      crumb->position.x = crumb->position.y = crumb->position.z = nan;
      return;
    }
  }
  const Eigen::Quaterniond q(t.transform.rotation.w, t.transform.rotation.x, t.transform.rotation.y,
                             t.transform.rotation.z);
  const Eigen::Vector3d tr(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z);
  const Eigen::Vector3d b = q * camera_point + tr;
  if (b.allFinite())
  {
    crumb->position.x = b.x();
    crumb->position.y = b.y();
    crumb->position.z = b.z();
  }
}

void InterfaceRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  if (info_refused_)
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "camera intrinsics refused (%s): %s; no breadcrumbs",
                  info_source_.c_str(), info_error_.c_str());
  else if (!latest_)
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no snake_state yet");
  else if (was_lost_)
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "target lost: breadcrumbs invalid");
  else
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "breadcrumbs valid");
  stat.add("breadcrumbs", crumbs_);
  stat.add("valid breadcrumbs", valid_crumbs_);
  stat.add("last depth m", last_depth_m_);
  stat.add("intrinsics", have_info_ ? info_source_ : info_refused_ ? "refused" : "calibrated focal length");
  if (have_info_ || info_refused_)
  {
    const Intrinsics& k = info_refused_ ? last_info_k_ : info_intrinsics_;
    stat.addf("camera fx fy cx cy px", "%g %g %g %g", k.fx, k.fy, k.cx, k.cy);
  }
  stat.add("camera_info refused", info_refused_ ? info_error_ : std::string("no"));
  stat.add("depth gain m px", params_.depth_gain);
  stat.add("focal length px", params_.focal_length_px);
  stat.add("user calibration file", user_calibration_file_);
}

bool InterfaceRos::calibrate(convoy_msgs::Calibrate::Request& req, convoy_msgs::Calibrate::Response& res)
{
  // runs on the service's own spinner thread; waits for snake states from the worker threads
  if (!(req.depth_m > 0 && std::isfinite(req.depth_m)) || !std::isfinite(req.lateral_m) || req.num_frames == 0)
  {
    res.success = false;
    res.message = "need depth_m > 0, a finite lateral_m and num_frames > 0";
    return true;
  }
  double timeout_s = 30.0;
  pnh_.param("calibration_timeout_s", timeout_s, timeout_s);
  std::string why;
  const std::string file = outputPath(req.output_file, &why);
  if (!why.empty())
  {
    res.success = false;
    res.message = why;
    return true;
  }
  std::unique_lock<std::mutex> lock(state_mutex_);
  if (info_refused_)
  {
    res.success = false;
    res.message = "camera intrinsics refused (" + info_source_ + "): " + info_error_ +
                  "; fix the camera's CameraInfo before calibrating the depth gain";
    return true;
  }
  std::unique_ptr<Calibrator> cal;
  unsigned long seen = state_count_;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!cal || cal->frames() < static_cast<int>(req.num_frames))
  {
    if (!calibration_cv_.wait_until(lock, deadline, [&] { return state_count_ != seen; }))
      break;
    seen = state_count_;
    if (!latest_ || latest_->status != convoy_msgs::SnakeState::STATUS_TRACKING)
      continue;
    if (!cal)
      cal.reset(new Calibrator(req.depth_m, req.lateral_m, currentIntrinsics(*latest_), params_));
    cal->add(measurementFromMsg(*latest_));
  }
  if (!cal)
  {
    res.success = false;
    res.message = "no tracked snake_state within " + std::to_string(timeout_s) + " s";
    return true;
  }
  const Calibrator::Result r = cal->result();
  res.frames_used = static_cast<std::uint32_t>(r.frames_used);
  res.focal_length_px = r.focal_length_px;
  res.depth_gain = r.depth_gain;
  res.success = r.success && r.frames_used >= static_cast<int>(req.num_frames);
  res.message = r.message;
  if (r.success && r.frames_used < static_cast<int>(req.num_frames))
    res.message = "timed out after " + std::to_string(r.frames_used) + " of " + std::to_string(req.num_frames) +
                  " frames; " + r.message;
  if (!res.success)
    return true;
  std::string err;
  if (!writeCalibrationYaml(file, r.focal_length_px, r.depth_gain, &err))
  {
    res.success = false;
    res.message = err;
    return true;
  }
  res.message += ", written to " + file;
  params_.focal_length_px = r.focal_length_px;
  params_.depth_gain = r.depth_gain;
  recheckIntrinsics();  // the CameraInfo is judged against the new calibration
  ROS_INFO_STREAM("interface: calibrated: " << res.message);
  return true;
}

std::string InterfaceRos::outputPath(const std::string& requested, std::string* why) const
{
  std::string path = requested.empty() ? user_calibration_file_ : requested;
  if (!path.empty() && path.front() != '/')
    path = rosHome() + "/" + path;  // relative: under ROS_HOME, as camera_info_manager does
  why->clear();
  const std::string pkg = ros::package::getPath("convoy_tracking");
  if (!pkg.empty())
  {
    const std::string dir = canonical(pkg) + "/", target = canonical(path);
    if (target.compare(0, dir.size(), dir) == 0)
      *why = "refusing to write the calibration into the package (" + path +
             "): give a user path (default: ~user_calibration_file under ROS_HOME)";
  }
  return path;
}

}  // namespace convoy_tracking
