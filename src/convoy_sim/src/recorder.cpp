// Run recorder (docs/metrics.md): trace.csv rows at a fixed sim rate, metrics.json at the end.
#include "convoy_sim/recorder.h"

#include <tf2/utils.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace convoy_sim
{
static_assert(int(convoy_msgs::SnakeState::STATUS_TRACKING) == int(SNAKE_TRACKING), "SnakeState constants changed");
static_assert(int(convoy_msgs::SnakeState::STATUS_LOST) == int(SNAKE_LOST), "SnakeState constants changed");

namespace
{
const char* const kFollowerColumns[] = {
  "x", "y", "yaw", "odom_x", "odom_y", "odom_yaw", "odom_v", "odom_omega", "des_status", "des_x", "des_y",
  "des_path_angle", "des_speed", "des_path_angle_rate", "desired_error", "path_deviation", "gap_error", "clearance",
  "snake_status", "snake_phi", "snake_area", "crumb_new", "crumb_valid", "crumb_x", "crumb_y", "crumb_odom_x",
  "crumb_odom_y", "cmd_v", "cmd_omega", "ctrl_status", "ctrl_err_x", "ctrl_err_y", "ctrl_err_th", "ctrl_s_x",
  "ctrl_s_y", "ctrl_s_th", "ctrl_ueq_r", "ctrl_ueq_l", "ctrl_wr", "ctrl_wl"
};

void require(bool ok, const char* name, double value, const char* range)
{
  if (!ok)
  {
    std::ostringstream os;
    os << "~" << name << " = " << value << " out of range: must be " << range;
    throw std::invalid_argument(os.str());
  }
}

bool makeDirs(const std::string& dir)
{
  std::string path;
  std::stringstream ss(dir);
  std::string part;
  if (!dir.empty() && dir[0] == '/')
    path = "/";
  while (std::getline(ss, part, '/'))
  {
    if (part.empty())
      continue;
    path += part + "/";
    if (mkdir(path.c_str(), 0775) != 0 && errno != EEXIST)
      return false;
  }
  return true;
}

bool writeFileAtomically(const std::string& path, const std::string& text)
{
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out)
      return false;
    out << text;
    if (!out)
      return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

double yawOf(const geometry_msgs::Quaternion& q)
{
  const double n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!std::isfinite(n) || n < 1e-12)
    return NAN;
  return tf2::getYaw(tf2::Quaternion(q.x, q.y, q.z, q.w));
}

bool finitePose(const nav_msgs::Odometry& m)
{
  const auto& p = m.pose.pose.position;
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(yawOf(m.pose.pose.orientation));
}

/// One CSV field: %.9g, "nan" for a missing value.
void field(std::string& line, double v)
{
  char buf[40];
  if (std::isfinite(v))
    std::snprintf(buf, sizeof buf, ",%.9g", v);
  else
    std::snprintf(buf, sizeof buf, ",nan");
  line += buf;
}

double opt(const std::optional<double>& v)
{
  return v ? *v : NAN;
}
}  // namespace

void RecorderParams::validate() const
{
  if (scenario_file.empty())
    throw std::invalid_argument("~scenario_file is empty: give the scenario YAML file");
  if (out_dir.empty())
    throw std::invalid_argument("~out_dir is empty: give the output directory");
  require(std::isfinite(rate_hz) && rate_hz > 0.0 && rate_hz <= 1000.0, "rate_hz", rate_hz, "in (0, 1000] Hz");
  require(std::isfinite(footprint_radius_m) && footprint_radius_m >= 0.0, "footprint_radius_m", footprint_radius_m,
          ">= 0 m");
  require(std::isfinite(settle_threshold_m) && settle_threshold_m > 0.0, "settle_threshold_m", settle_threshold_m,
          "> 0 m");
  require(std::isfinite(odom_history_s) && odom_history_s > 0.0, "odom_history_s", odom_history_s, "> 0 s");
  if (leader_ns.empty() || odom_topic.empty())
    throw std::invalid_argument("~leader_ns and ~odom_topic must not be empty");
}

std::vector<std::string> Recorder::columns(const std::vector<std::string>& follower_names)
{
  std::vector<std::string> c = { "t", "leader_x", "leader_y", "leader_yaw", "leader_v" };
  for (const std::string& n : follower_names)
    for (const char* col : kFollowerColumns)
      c.push_back(n + "_" + col);
  return c;
}

Recorder::Recorder(ros::NodeHandle nh, ros::NodeHandle pnh)
{
  pnh.param("scenario_file", params_.scenario_file, params_.scenario_file);
  pnh.param("out_dir", params_.out_dir, params_.out_dir);
  pnh.param("rate_hz", params_.rate_hz, params_.rate_hz);
  pnh.param("leader_ns", params_.leader_ns, params_.leader_ns);
  pnh.param("odom_topic", params_.odom_topic, params_.odom_topic);
  pnh.param("footprint_radius_m", params_.footprint_radius_m, params_.footprint_radius_m);
  pnh.param("settle_threshold_m", params_.settle_threshold_m, params_.settle_threshold_m);
  pnh.param("odom_history_s", params_.odom_history_s, params_.odom_history_s);
  try
  {
    params_.validate();
    scenario_ = loadScenario(params_.scenario_file);
    metrics_params_.footprint_radius_m = params_.footprint_radius_m;
    metrics_params_.settle_threshold_m = params_.settle_threshold_m;
    metrics_params_.validate();
    leader_path_ = LeaderPath(metrics_params_);
  }
  catch (const ScenarioError& e)
  {
    ROS_FATAL("recorder: scenario %s: %s", params_.scenario_file.c_str(), e.what());
    return;
  }
  catch (const std::invalid_argument& e)
  {
    ROS_FATAL("recorder: %s", e.what());
    return;
  }
  if (!makeDirs(params_.out_dir))
  {
    ROS_FATAL("recorder: cannot create ~out_dir %s: %s", params_.out_dir.c_str(), std::strerror(errno));
    return;
  }
  const std::string trace_path = params_.out_dir + "/trace.csv";
  trace_ = std::fopen(trace_path.c_str(), "w");
  if (!trace_)
  {
    ROS_FATAL("recorder: cannot write %s: %s", trace_path.c_str(), std::strerror(errno));
    return;
  }
  std::vector<std::string> names;
  for (const Follower& f : scenario_.followers)
    names.push_back(f.name);
  const std::vector<std::string> cols = columns(names);
  for (std::size_t i = 0; i < cols.size(); ++i)
    std::fprintf(trace_, "%s%s", i ? "," : "", cols[i].c_str());
  std::fprintf(trace_, "\n");

  // absolute topic names: the recorder may be started in any namespace
  const std::string leader = "/" + params_.leader_ns + "/";
  clock_sub_ = nh.subscribe("/clock", 100, &Recorder::clockCallback, this);
  // ~start_gate: never published; the world can wait for a subscriber here before it starts the clock
  // (world.launch wait_for lists Twist topics), so no row of the run is missed
  gate_sub_ = pnh.subscribe<geometry_msgs::Twist>(
      "start_gate", 1, boost::function<void(const geometry_msgs::TwistConstPtr&)>([](const geometry_msgs::TwistConstPtr&) {}));
  leader_sub_ = nh.subscribe(leader + "base_pose_ground_truth", 50, &Recorder::leaderCallback, this);
  for (const Follower& fs : scenario_.followers)
  {
    auto f = std::make_unique<FollowerState>();
    FollowerState* fp = f.get();
    f->name = fs.name;
    f->metrics = std::make_unique<FollowerMetrics>(fs.name, fs.follow_distance_m, scenario_.obstacles, metrics_params_);
    f->path = LeaderPath(metrics_params_);
    f->reference = &leader_path_;
    for (const auto& ahead : followers_)
      if (ahead->name == fs.follows)
        f->reference = &ahead->path;  // a convoy: gap and path deviation against the vehicle ahead
    const std::string ns = "/" + fs.name + "/";
    f->subs.push_back(nh.subscribe<nav_msgs::Odometry>(
        ns + "base_pose_ground_truth", 50, [this, fp](const nav_msgs::OdometryConstPtr& m) { truthCallback(fp, m); }));
    f->subs.push_back(nh.subscribe<nav_msgs::Odometry>(
        ns + params_.odom_topic, 50, [this, fp](const nav_msgs::OdometryConstPtr& m) { odomCallback(fp, m); }));
    f->subs.push_back(nh.subscribe<convoy_msgs::DesiredState>(
        ns + "desired_state", 50, [fp](const convoy_msgs::DesiredStateConstPtr& m) { fp->desired = m; }));
    f->subs.push_back(nh.subscribe<convoy_msgs::Breadcrumb>(
        ns + "breadcrumb", 50, [this, fp](const convoy_msgs::BreadcrumbConstPtr& m) { crumbCallback(fp, m); }));
    f->subs.push_back(nh.subscribe<convoy_msgs::SnakeState>(
        ns + "snake_state", 50, [fp](const convoy_msgs::SnakeStateConstPtr& m) { fp->snake = m; }));
    f->subs.push_back(nh.subscribe<convoy_msgs::ControllerState>(
        ns + "controller_state", 50, [fp](const convoy_msgs::ControllerStateConstPtr& m) { fp->ctrl = m; }));
    f->subs.push_back(nh.subscribe<geometry_msgs::Twist>(
        ns + "cmd_vel", 50, [fp](const geometry_msgs::TwistConstPtr& m) { fp->cmd = m; }));
    followers_.push_back(std::move(f));
  }
  ROS_INFO("recorder: scenario '%s' (%zu follower(s), %.1f s of sim time), %.1f rows/s of sim time into %s, "
           "footprint radius %.3f m",
           scenario_.name.c_str(), followers_.size(), scenario_.duration_s, params_.rate_hz, trace_path.c_str(),
           params_.footprint_radius_m);
  ok_ = true;
}

Recorder::~Recorder()
{
  if (trace_)
    std::fclose(trace_);
}

Recorder::Pose Recorder::fromOdometry(const nav_msgs::Odometry& msg)
{
  Pose p;
  p.x = msg.pose.pose.position.x;
  p.y = msg.pose.pose.position.y;
  p.yaw = yawOf(msg.pose.pose.orientation);
  p.t = msg.header.stamp.toSec();
  p.v = std::isfinite(msg.twist.twist.linear.x) ? msg.twist.twist.linear.x : 0.0;
  p.omega = std::isfinite(msg.twist.twist.angular.z) ? msg.twist.twist.angular.z : 0.0;
  return p;
}

void Recorder::leaderCallback(const nav_msgs::OdometryConstPtr& msg)
{
  if (!finitePose(*msg))
  {
    ROS_WARN_THROTTLE(5.0, "recorder: /%s/base_pose_ground_truth: non-finite pose ignored", params_.leader_ns.c_str());
    return;
  }
  leader_ = fromOdometry(*msg);
  leader_v_ = msg->twist.twist.linear.x;
}

void Recorder::truthCallback(FollowerState* f, const nav_msgs::OdometryConstPtr& msg)
{
  if (!finitePose(*msg))
  {
    ROS_WARN_THROTTLE(5.0, "recorder: /%s/base_pose_ground_truth: non-finite pose ignored", f->name.c_str());
    return;
  }
  f->truth = fromOdometry(*msg);
}

void Recorder::odomCallback(FollowerState* f, const nav_msgs::OdometryConstPtr& msg)
{
  if (!finitePose(*msg))
  {
    ROS_WARN_THROTTLE(5.0, "recorder: /%s/%s: non-finite pose ignored", f->name.c_str(), params_.odom_topic.c_str());
    return;
  }
  const Pose p = fromOdometry(*msg);
  f->odom = p;
  f->odom_v = msg->twist.twist.linear.x;
  f->odom_omega = msg->twist.twist.angular.z;
  const double t = msg->header.stamp.toSec();
  if (!f->odom_history.empty() && t < f->odom_history.back().t)
  {
    ROS_WARN_THROTTLE(5.0, "recorder: /%s/%s: stamp went backwards (%.3f after %.3f): odometry history reset",
                      f->name.c_str(), params_.odom_topic.c_str(), t, f->odom_history.back().t);
    f->odom_history.clear();
  }
  f->odom_history.push_back({ t, p });
  while (!f->odom_history.empty() && f->odom_history.front().t < t - params_.odom_history_s)
    f->odom_history.pop_front();
}

void Recorder::crumbCallback(FollowerState* f, const convoy_msgs::BreadcrumbConstPtr& msg)
{
  f->crumb = msg;
  f->crumb_new = true;
  f->crumb_odom_x = f->crumb_odom_y = NAN;
  const double bx = msg->position.x, by = msg->position.y;
  if (!msg->valid || !std::isfinite(bx) || !std::isfinite(by) || f->odom_history.empty())
    return;
  // the odometry pose nearest the crumb's (image) stamp
  const double t = msg->header.stamp.toSec();
  const StampedPose* best = &f->odom_history.front();
  for (const StampedPose& s : f->odom_history)
    if (std::abs(s.t - t) < std::abs(best->t - t))
      best = &s;
  const double c = std::cos(best->pose.yaw), s = std::sin(best->pose.yaw);
  f->crumb_odom_x = best->pose.x + c * bx - s * by;
  f->crumb_odom_y = best->pose.y + s * bx + c * by;
}

void Recorder::clockCallback(const rosgraph_msgs::ClockConstPtr& msg)
{
  if (finished_)
    return;
  const double t = msg->clock.toSec();
  if (!std::isfinite(t))
    return;
  if (last_clock_t_ && t < *last_clock_t_)
  {
    ROS_WARN_THROTTLE(5.0, "recorder: /clock went backwards (%.3f after %.3f): ignored until it passes %.3f", t,
                      *last_clock_t_, *last_clock_t_);
    return;
  }
  last_clock_t_ = t;
  if (!start_t_)
  {
    start_t_ = t;
    wall_start_ = std::chrono::steady_clock::now();
    next_row_ = static_cast<long>(std::ceil(t * params_.rate_hz - 1e-9));
  }
  const double end_t = *start_t_ + scenario_.duration_s;
  // every grid time k / rate_hz up to now (and not past the end) gets a row of the latest values
  for (;;)
  {
    const double row_t = static_cast<double>(next_row_) / params_.rate_hz;
    if (row_t > t + 1e-9 || row_t > end_t + 1e-9)
      break;
    writeRow(row_t);
    ++next_row_;
  }
  writeProgress(t, false);
  if (t >= end_t - 1e-9)
    finish(end_t);  // the clock may have passed the end between two callbacks: the run is duration_s long
}

void Recorder::writeRow(double t)
{
  std::string line;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  line = buf;
  if (leader_)
  {
    const Pose leader = at(*leader_, t);
    leader_path_.add(Eigen::Vector2d(leader.x, leader.y), leader.yaw);
    field(line, leader.x);
    field(line, leader.y);
    field(line, leader.yaw);
    field(line, leader_v_);
  }
  else
  {
    for (int i = 0; i < 4; ++i)
      field(line, NAN);
  }
  for (auto& fp : followers_)
  {
    FollowerState& f = *fp;
    const Pose truth = f.truth ? at(*f.truth, t) : Pose{ NAN, NAN, NAN, t };
    const Pose odom = f.odom ? at(*f.odom, t) : Pose{ NAN, NAN, NAN, t };
    // the desired point moves along its path angle at its speed
    double des_x = NAN, des_y = NAN;
    if (f.desired)
    {
      const double dt = std::clamp(t - f.desired->header.stamp.toSec(), -kMaxAlignS, kMaxAlignS);
      const double v = std::isfinite(f.desired->speed) ? f.desired->speed : 0.0;
      des_x = f.desired->x + v * dt * std::cos(f.desired->path_angle);
      des_y = f.desired->y + v * dt * std::sin(f.desired->path_angle);
    }
    FollowerSample sample;
    sample.t_s = t;
    if (f.truth)
      sample.truth = Eigen::Vector2d(truth.x, truth.y);
    if (f.odom)
      sample.odom = Eigen::Vector2d(odom.x, odom.y);
    const bool des_ok = f.desired && f.desired->status != convoy_msgs::DesiredState::STATUS_IDLE;
    if (des_ok && std::isfinite(des_x) && std::isfinite(des_y))
      sample.desired = Eigen::Vector2d(des_x, des_y);
    if (f.desired)
      sample.crumbs_accepted = f.desired->crumbs_accepted;
    if (f.snake)
      sample.snake_status = f.snake->status;
    if (f.truth)
      f.path.add(Eigen::Vector2d(truth.x, truth.y), truth.yaw);
    const FollowerRowMetrics m = f.metrics->update(sample, *f.reference);

    field(line, truth.x);
    field(line, truth.y);
    field(line, truth.yaw);
    field(line, odom.x);
    field(line, odom.y);
    field(line, odom.yaw);
    field(line, f.odom ? f.odom_v : NAN);
    field(line, f.odom ? f.odom_omega : NAN);
    field(line, f.desired ? f.desired->status : NAN);
    field(line, des_x);
    field(line, des_y);
    field(line, f.desired ? f.desired->path_angle : NAN);
    field(line, f.desired ? f.desired->speed : NAN);
    field(line, f.desired ? f.desired->path_angle_rate : NAN);
    field(line, opt(m.desired_error));
    field(line, opt(m.path_deviation));
    field(line, opt(m.gap_error));
    field(line, opt(m.clearance));
    field(line, f.snake ? f.snake->status : NAN);
    field(line, f.snake ? f.snake->phi_rad : NAN);
    field(line, f.snake ? f.snake->area_px2 : NAN);
    field(line, f.crumb_new ? 1.0 : 0.0);
    field(line, f.crumb ? (f.crumb->valid ? 1.0 : 0.0) : NAN);
    field(line, f.crumb && f.crumb->valid ? f.crumb->position.x : NAN);
    field(line, f.crumb && f.crumb->valid ? f.crumb->position.y : NAN);
    field(line, f.crumb_odom_x);
    field(line, f.crumb_odom_y);
    field(line, f.cmd ? f.cmd->linear.x : NAN);
    field(line, f.cmd ? f.cmd->angular.z : NAN);
    field(line, f.ctrl ? f.ctrl->status : NAN);
    for (int i = 0; i < 3; ++i)
      field(line, f.ctrl ? f.ctrl->error[i] : NAN);
    for (int i = 0; i < 3; ++i)
      field(line, f.ctrl ? f.ctrl->sliding_surface[i] : NAN);
    for (int i = 0; i < 2; ++i)
      field(line, f.ctrl ? f.ctrl->u_eq[i] : NAN);
    for (int i = 0; i < 2; ++i)
      field(line, f.ctrl ? f.ctrl->wheel_rates[i] : NAN);
    f.crumb_new = false;
  }
  line += "\n";
  std::fputs(line.c_str(), trace_);
}

void Recorder::writeProgress(double t, bool force)
{
  const double elapsed = t - *start_t_;
  const int percent = static_cast<int>(std::floor(100.0 * std::min(1.0, elapsed / scenario_.duration_s)));
  if (!force && percent == progress_percent_)
    return;
  progress_percent_ = percent;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  char buf[200];
  std::snprintf(buf, sizeof buf, "{\"sim_t\": %.3f, \"elapsed_s\": %.3f, \"duration_s\": %.3f, \"wall_s\": %.3f, "
                "\"real_time_factor\": %s}\n",
                t, elapsed, scenario_.duration_s, wall, wall > 0.0 ? std::to_string(elapsed / wall).c_str() : "null");
  writeFileAtomically(params_.out_dir + "/progress", buf);
  std::fflush(trace_);
}

void Recorder::finish(double t)
{
  finished_ = true;
  writeProgress(t, true);
  std::fflush(trace_);
  RunSummary run;
  run.scenario = scenario_.name;
  run.sim_duration_s = t - *start_t_;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  run.wall_duration_s = wall;
  if (wall > 0.0)
    run.real_time_factor = run.sim_duration_s / wall;
  for (const auto& f : followers_)
    run.followers.push_back(f->metrics->summary());
  const std::string path = params_.out_dir + "/metrics.json";
  if (!writeFileAtomically(path, toJson(run)))
    ROS_ERROR("recorder: cannot write %s", path.c_str());
  else
    ROS_INFO("recorder: %.1f s of sim time in %.1f s wall (real-time factor %.2f): wrote %s", run.sim_duration_s, wall,
             run.real_time_factor ? *run.real_time_factor : NAN, path.c_str());
  ros::shutdown();
}

}  // namespace convoy_sim
