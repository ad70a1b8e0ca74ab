// Run recorder (docs/metrics.md): trace.csv rows at a fixed sim rate, metrics.json at the end.
#include "convoy_sim/recorder.h"

#include <geometry_msgs/Twist.h>
#include <std_msgs/Header.h>
#include <geometry_msgs/TwistStamped.h>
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
static_assert(int(convoy_msgs::SnakeState::STATUS_ACQUIRING) == int(SNAKE_ACQUIRING), "SnakeState constants changed");

namespace
{
const char* const kFollowerColumns[] = { "x",
                                         "y",
                                         "yaw",
                                         "odom_x",
                                         "odom_y",
                                         "odom_yaw",
                                         "odom_v",
                                         "odom_omega",
                                         "des_status",
                                         "des_x",
                                         "des_y",
                                         "des_path_angle",
                                         "des_speed",
                                         "des_path_angle_rate",
                                         "desired_error",
                                         "path_deviation",
                                         "gap_error",
                                         "clearance",
                                         "snake_status",
                                         "snake_phi",
                                         "snake_area",
                                         "crumb_new",
                                         "crumb_valid",
                                         "crumb_x",
                                         "crumb_y",
                                         "crumb_odom_x",
                                         "crumb_odom_y",
                                         "cmd_v",
                                         "cmd_omega",
                                         "ctrl_status",
                                         "ctrl_err_x",
                                         "ctrl_err_y",
                                         "ctrl_err_th",
                                         "ctrl_s_x",
                                         "ctrl_s_y",
                                         "ctrl_s_th",
                                         "ctrl_ueq_r",
                                         "ctrl_ueq_l",
                                         "ctrl_wr",
                                         "ctrl_wl",
                                         "snake_x",
                                         "snake_y",
                                         "tracked_ahead",
                                         "vehicle_gap",
                                         "leader_path_deviation" };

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
  require(std::isfinite(lag_s) && lag_s >= 0.0 && lag_s <= 60.0, "lag_s", lag_s, "in [0, 60] s");
  if (leader_ns.empty())
    throw std::invalid_argument("~leader_ns must not be empty");
}

std::vector<std::string> Recorder::columns(const std::vector<std::string>& follower_names)
{
  std::vector<std::string> c = { "t", "leader_x", "leader_y", "leader_yaw", "leader_v" };
  for (const std::string& n : follower_names)
    for (const char* col : kFollowerColumns)
      c.push_back(n + "_" + col);
  return c;
}

Recorder::Recorder(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh)
{
  pnh.param("scenario_file", params_.scenario_file, params_.scenario_file);
  pnh.param("out_dir", params_.out_dir, params_.out_dir);
  pnh.param("rate_hz", params_.rate_hz, params_.rate_hz);
  pnh.param("leader_ns", params_.leader_ns, params_.leader_ns);
  pnh.param("footprint_radius_m", params_.footprint_radius_m, params_.footprint_radius_m);
  pnh.param("settle_threshold_m", params_.settle_threshold_m, params_.settle_threshold_m);
  pnh.param("lag_s", params_.lag_s, params_.lag_s);
  pnh.param("gate_topics", params_.gate_topics, params_.gate_topics);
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

  // absolute topic names: the recorder may be started in any namespace; queues long enough that
  // nothing is dropped while the rows wait lag_s for the slowest topic
  constexpr uint32_t kQueue = 1000;
  state_sub_ = nh.subscribe("/world/state", kQueue, &Recorder::stateCallback, this, ros::TransportHints().tcpNoDelay());
  ack_pub_ = pnh.advertise<std_msgs::Header>("frame_ack", 100);
  for (const Follower& fs : scenario_.followers)
  {
    auto f = std::make_unique<FollowerState>();
    FollowerState* fp = f.get();
    f->name = fs.name;
    f->metrics = std::make_unique<FollowerMetrics>(fs.name, fs.follow_distance_m, scenario_.obstacles, metrics_params_);
    f->metrics->setTimeHeadway(fs.time_headway_s);  // the gap error against the policy the follower runs
    f->path = LeaderPath(metrics_params_);
    f->reference = &leader_path_;
    for (const auto& ahead : followers_)
      if (ahead->name == fs.follows)
        f->reference = &ahead->path;  // a convoy: gap and path deviation against the vehicle ahead
    f->follows = fs.follows;
    f->metrics->setConvoy(fs.follows, scenario_.camera,
                          0.5 * scenario_.leader.target.width_m + scenario_.leader.target.border_m);
    const std::string ns = "/" + fs.name + "/";
    f->subs.push_back(nh.subscribe<convoy_msgs::DesiredState>(
        ns + "desired_state", kQueue,
        [fp](const convoy_msgs::DesiredStateConstPtr& m) { fp->desired.add(m->header.stamp.toSec(), m); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    f->subs.push_back(nh.subscribe<convoy_msgs::Breadcrumb>(
        ns + "breadcrumb", kQueue,
        [fp](const convoy_msgs::BreadcrumbConstPtr& m) { fp->crumbs.add(m->header.stamp.toSec(), m); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    f->subs.push_back(nh.subscribe<convoy_msgs::SnakeState>(
        ns + "snake_state", kQueue,
        [fp](const convoy_msgs::SnakeStateConstPtr& m) { fp->snake.add(m->header.stamp.toSec(), m); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    f->subs.push_back(nh.subscribe<convoy_sim::CameraPose>(
        ns + "camera/pose_truth", kQueue,
        [fp](const convoy_sim::CameraPoseConstPtr& m) { fp->camera_pose.add(m->header.stamp.toSec(), m); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    f->subs.push_back(nh.subscribe<convoy_msgs::ControllerState>(
        ns + "controller_state", kQueue,
        [this, fp](const convoy_msgs::ControllerStateConstPtr& m) {
          fp->ctrl.add(m->header.stamp.toSec(), m);
          fp->last_ctrl = std::max(fp->last_ctrl, m->header.stamp);
          ackFrames();
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    f->subs.push_back(nh.subscribe<topic_tools::ShapeShifter>(
        ns + "cmd_vel", kQueue,
        boost::function<void(const topic_tools::ShapeShifter::ConstPtr&)>(
            [this, fp](const topic_tools::ShapeShifter::ConstPtr& m) { cmdCallback(fp, m); }),
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    f->subs.push_back(nh.subscribe<convoy_msgs::StageTiming>(
        ns + "pipeline_timing", kQueue, [fp](const convoy_msgs::StageTimingConstPtr& m) {
          fp->timing.add(m->stage, static_cast<std::int64_t>(m->header.stamp.toNSec()), m->cpu_ms, m->start_mono_s,
                         m->end_mono_s);
        }));
    followers_.push_back(std::move(f));
  }
  gate_timer_ = nh.createWallTimer(ros::WallDuration(0.05), &Recorder::gateTimer, this);
  ROS_INFO(
      "recorder: scenario '%s' (%zu follower(s), %.1f s of sim time), %.1f rows/s of sim time into %s, "
      "%.2f s behind the world's state, footprint radius %.3f m",
      scenario_.name.c_str(), followers_.size(), scenario_.duration_s, params_.rate_hz, trace_path.c_str(),
      params_.lag_s, params_.footprint_radius_m);
  ok_ = true;
}

Recorder::~Recorder()
{
  if (trace_)
    std::fclose(trace_);
}

void Recorder::gateTimer(const ros::WallTimerEvent&)
{
  // ~start_gate once every topic asked for has a publisher connected (the world waits for it)
  std::string missing;
  if (state_sub_.getNumPublishers() == 0)
    missing += " /world/state";
  for (const auto& f : followers_)
    for (const ros::Subscriber& s : f->subs)
      for (const std::string& t : params_.gate_topics)
        if (s.getTopic() == "/" + f->name + "/" + t && s.getNumPublishers() == 0)
          missing += " " + s.getTopic();
  if (!missing.empty())
  {
    // wall-time throttle: sim time stands still until the gate opens
    const auto now = std::chrono::steady_clock::now();
    if (now - last_gate_log_ > std::chrono::seconds(5))
    {
      ROS_INFO("recorder: waiting for publishers on%s", missing.c_str());
      last_gate_log_ = now;
    }
    return;
  }
  gate_timer_.stop();
  gate_sub_ = pnh_.subscribe<geometry_msgs::Twist>(
      "start_gate", 1,
      boost::function<void(const geometry_msgs::TwistConstPtr&)>([](const geometry_msgs::TwistConstPtr&) {}));
  ROS_INFO("recorder: every input connected: ~start_gate open");
}

void Recorder::ackFrames()
{
  while (!pending_frames_.empty())
  {
    const ros::Time frame = pending_frames_.front();
    for (const auto& f : followers_)
      if (f->last_ctrl < frame)
        return;  // a follower's frame still on its way
    std_msgs::HeaderPtr ack(new std_msgs::Header);
    ack->stamp = frame;
    ack_pub_.publish(ack);
    pending_frames_.pop_front();
  }
}

void Recorder::cmdCallback(FollowerState* f, const topic_tools::ShapeShifter::ConstPtr& msg)
{
  Command c;
  double t = ros::Time::now().toSec();  // an unstamped Twist: when it arrived
  try
  {
    if (msg->getDataType() == "geometry_msgs/TwistStamped")
    {
      const auto m = msg->instantiate<geometry_msgs::TwistStamped>();
      c.v = m->twist.linear.x;
      c.omega = m->twist.angular.z;
      t = m->header.stamp.toSec();
    }
    else if (msg->getDataType() == "geometry_msgs/Twist")
    {
      const auto m = msg->instantiate<geometry_msgs::Twist>();
      c.v = m->linear.x;
      c.omega = m->angular.z;
    }
    else
      return;
  }
  catch (const std::exception&)
  {
    return;
  }
  f->cmd.add(t, c);
}

std::optional<Recorder::Pose> Recorder::vehicleAt(std::size_t index, double t, bool odom) const
{
  // the newest state at or before t with a finite pose of this vehicle, no older than kMaxAlignS
  const auto& items = states_.items();
  for (auto it = items.rbegin(); it != items.rend(); ++it)
  {
    if (it->first > t + 1e-9)
      continue;
    if (it->first < t - kMaxAlignS - 1e-9)
      break;
    const convoy_sim::WorldState& s = *it->second;
    if (index >= s.vehicles.size())
      return std::nullopt;
    const convoy_sim::VehicleState& v = s.vehicles[index];
    Pose p;
    p.t = it->first;
    const geometry_msgs::Pose2D& q = odom ? v.odom : v.truth;
    p.x = q.x;
    p.y = q.y;
    p.yaw = q.theta;
    p.v = odom ? v.odom_v : v.truth_v;
    p.omega = odom ? v.odom_omega : v.truth_omega;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw))
    {
      ROS_WARN_THROTTLE(5.0, "recorder: /world/state at %.3f s: non-finite pose of %s ignored", it->first,
                        v.name.c_str());
      continue;
    }
    if (!std::isfinite(p.v))
      p.v = 0.0;
    if (!std::isfinite(p.omega))
      p.omega = 0.0;
    return alignToTime(p, t, kMaxAlignS);
  }
  return std::nullopt;
}

void Recorder::stateCallback(const convoy_sim::WorldStateConstPtr& msg)
{
  if (finished_)
    return;
  const double t = msg->header.stamp.toSec();
  if (!std::isfinite(t))
    return;
  if (last_state_t_ && t <= *last_state_t_)
  {
    ROS_WARN_THROTTLE(5.0, "recorder: /world/state went backwards (%.3f after %.3f): ignored until it passes %.3f", t,
                      *last_state_t_, *last_state_t_);
    return;
  }
  if (!indexed_)
  {
    leader_index_ = kNoVehicle;
    for (auto& f : followers_)
      f->vehicle = kNoVehicle;
    for (std::size_t i = 0; i < msg->vehicles.size(); ++i)
    {
      if (msg->vehicles[i].name == params_.leader_ns)
        leader_index_ = i;
      for (auto& f : followers_)
        if (msg->vehicles[i].name == f->name)
          f->vehicle = i;
    }
    indexed_ = true;
  }
  last_state_t_ = t;
  states_.add(t, msg);
  if (msg->lockstep && msg->frame)
  {
    pending_frames_.push_back(msg->header.stamp);
    ackFrames();
  }
  if (!start_t_)
  {
    start_t_ = t;
    wall_start_ = std::chrono::steady_clock::now();
    next_row_ = static_cast<long>(std::ceil(t * params_.rate_hz - 1e-9));
  }
  const double end_t = *start_t_ + scenario_.duration_s;
  // every grid time k / rate_hz that the world has passed by lag_s (everything stamped up to it has
  // arrived) and not past the end gets a row
  for (;;)
  {
    const double row_t = static_cast<double>(next_row_) / params_.rate_hz;
    if (row_t > t - params_.lag_s + 1e-9 || row_t > end_t + 1e-9)
      break;
    writeRow(row_t, static_cast<double>(next_row_ - 1) / params_.rate_hz);
    ++next_row_;
  }
  writeProgress(std::min(t, end_t), false);
  if (t >= end_t + params_.lag_s - 1e-9)
    finish(end_t);  // the run is duration_s long
}

void Recorder::writeRow(double t, double previous_t)
{
  std::string line;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  line = buf;
  const std::optional<Pose> leader = vehicleAt(leader_index_, t, false);
  if (leader)
  {
    leader_path_.add(Eigen::Vector2d(leader->x, leader->y), leader->yaw);
    field(line, leader->x);
    field(line, leader->y);
    field(line, leader->yaw);
    field(line, leader->v);
  }
  else
  {
    for (int i = 0; i < 4; ++i)
      field(line, NAN);
  }
  for (auto& fp : followers_)
  {
    FollowerState& f = *fp;
    const std::optional<Pose> truth_opt = vehicleAt(f.vehicle, t, false);
    const std::optional<Pose> odom_opt = vehicleAt(f.vehicle, t, true);
    const Pose truth = truth_opt ? *truth_opt : Pose{ NAN, NAN, NAN, t };
    const Pose odom = odom_opt ? *odom_opt : Pose{ NAN, NAN, NAN, t };
    const convoy_msgs::DesiredStateConstPtr* dp = f.desired.at(t);
    const convoy_msgs::DesiredStateConstPtr desired = dp ? *dp : nullptr;
    const convoy_msgs::SnakeStateConstPtr* sp = f.snake.at(t);
    const convoy_msgs::SnakeStateConstPtr snake = sp ? *sp : nullptr;
    const convoy_msgs::ControllerStateConstPtr* cp = f.ctrl.at(t);
    const convoy_msgs::ControllerStateConstPtr ctrl = cp ? *cp : nullptr;
    const Command* cmd = f.cmd.at(t);
    const convoy_msgs::BreadcrumbConstPtr* crp = f.crumbs.at(t);
    const convoy_msgs::BreadcrumbConstPtr crumb = crp ? *crp : nullptr;
    const bool crumb_new = crumb && crumb->header.stamp.toSec() > previous_t + 1e-9;
    double crumb_odom_x = NAN, crumb_odom_y = NAN;
    if (crumb && crumb->valid && std::isfinite(crumb->position.x) && std::isfinite(crumb->position.y))
    {
      // the crumb into odom with the odometry at its (image) stamp
      const std::optional<Pose> then = vehicleAt(f.vehicle, crumb->header.stamp.toSec(), true);
      if (then)
      {
        const double c = std::cos(then->yaw), s = std::sin(then->yaw);
        crumb_odom_x = then->x + c * crumb->position.x - s * crumb->position.y;
        crumb_odom_y = then->y + s * crumb->position.x + c * crumb->position.y;
      }
    }
    // the desired point moves along its path angle at its speed
    double des_x = NAN, des_y = NAN;
    if (desired)
    {
      const double dt = std::clamp(t - desired->header.stamp.toSec(), -kMaxAlignS, kMaxAlignS);
      const double v = std::isfinite(desired->speed) ? desired->speed : 0.0;
      des_x = desired->x + v * dt * std::cos(desired->path_angle);
      des_y = desired->y + v * dt * std::sin(desired->path_angle);
    }
    FollowerSample sample;
    sample.t_s = t;
    if (truth_opt)
    {
      sample.truth = Eigen::Vector2d(truth.x, truth.y);
      sample.truth_yaw = truth.yaw;
      sample.truth_speed = truth.v;
    }
    // every other vehicle's true pose: contacts, and whose plate the tracker is on
    const convoy_sim::WorldStateConstPtr* st = states_.at(t);
    if (st)
      for (std::size_t i = 0; i < (*st)->vehicles.size(); ++i)
        if (i != f.vehicle)
          if (const std::optional<Pose> o = vehicleAt(i, t, false))
            sample.others.emplace_back((*st)->vehicles[i].name, Pose2D{ o->x, o->y, o->yaw });
    if (snake && snake->status == convoy_msgs::SnakeState::STATUS_TRACKING && std::isfinite(snake->xc_px) &&
        std::isfinite(snake->yc_px))
    {
      sample.snake_centroid_px = Eigen::Vector2d(snake->xc_px, snake->yc_px);
      // the camera that took this snake state's image, and the others where that image shows them
      const double image_t = snake->header.stamp.toSec();
      const convoy_sim::CameraPoseConstPtr* cpp = f.camera_pose.at(image_t);
      if (cpp && std::abs((*cpp)->header.stamp.toSec() - image_t) < 1e-6)
      {
        const geometry_msgs::Pose& q = (*cpp)->pose;
        const Eigen::Quaterniond r(q.orientation.w, q.orientation.x, q.orientation.y, q.orientation.z);
        if (std::isfinite(q.position.x) && std::isfinite(q.position.y) && std::isfinite(q.position.z) &&
            std::isfinite(r.norm()) && r.norm() > 0.5)
        {
          FollowerSample::ImageTruth it;
          it.T_world_optical.linear() = r.normalized().toRotationMatrix();
          it.T_world_optical.translation() = Eigen::Vector3d(q.position.x, q.position.y, q.position.z);
          const double exposure_t = (*cpp)->exposure_mid.toSec();
          if (st)
            for (std::size_t i = 0; i < (*st)->vehicles.size(); ++i)
              if (i != f.vehicle)
                if (const std::optional<Pose> o = vehicleAt(i, exposure_t, false))
                  it.others.emplace_back((*st)->vehicles[i].name, Pose2D{ o->x, o->y, o->yaw });
          sample.image_truth = std::move(it);
        }
      }
    }
    sample.leader_moving = leader && std::abs(leader->v) > 1e-3;
    if (odom_opt)
      sample.odom = Eigen::Vector2d(odom.x, odom.y);
    const bool des_ok = desired && desired->status != convoy_msgs::DesiredState::STATUS_IDLE;
    if (des_ok && std::isfinite(des_x) && std::isfinite(des_y))
      sample.desired = Eigen::Vector2d(des_x, des_y);
    if (desired)
    {
      sample.crumbs_accepted = desired->crumbs_accepted;
      sample.crumbs_refused = desired->crumbs_refused;
    }
    if (snake)
      sample.snake_status = snake->status;
    if (truth_opt)
      f.path.add(Eigen::Vector2d(truth.x, truth.y), truth.yaw);
    const FollowerRowMetrics m = f.metrics->update(sample, *f.reference, &leader_path_);

    field(line, truth.x);
    field(line, truth.y);
    field(line, truth.yaw);
    field(line, odom.x);
    field(line, odom.y);
    field(line, odom.yaw);
    field(line, odom_opt ? odom.v : NAN);
    field(line, odom_opt ? odom.omega : NAN);
    field(line, desired ? desired->status : NAN);
    field(line, des_x);
    field(line, des_y);
    field(line, desired ? desired->path_angle : NAN);
    field(line, desired ? desired->speed : NAN);
    field(line, desired ? desired->path_angle_rate : NAN);
    field(line, opt(m.desired_error));
    field(line, opt(m.path_deviation));
    field(line, opt(m.gap_error));
    field(line, opt(m.clearance));
    field(line, snake ? snake->status : NAN);
    field(line, snake ? snake->phi_rad : NAN);
    field(line, snake ? snake->area_px2 : NAN);
    field(line, crumb_new ? 1.0 : 0.0);
    field(line, crumb ? (crumb->valid ? 1.0 : 0.0) : NAN);
    field(line, crumb && crumb->valid ? crumb->position.x : NAN);
    field(line, crumb && crumb->valid ? crumb->position.y : NAN);
    field(line, crumb_odom_x);
    field(line, crumb_odom_y);
    field(line, cmd ? cmd->v : NAN);
    field(line, cmd ? cmd->omega : NAN);
    field(line, ctrl ? ctrl->status : NAN);
    for (int i = 0; i < 3; ++i)
      field(line, ctrl ? ctrl->error[i] : NAN);
    for (int i = 0; i < 3; ++i)
      field(line, ctrl ? ctrl->sliding_surface[i] : NAN);
    for (int i = 0; i < 2; ++i)
      field(line, ctrl ? ctrl->u_eq[i] : NAN);
    for (int i = 0; i < 2; ++i)
      field(line, ctrl ? ctrl->wheel_rates[i] : NAN);
    field(line, sample.snake_centroid_px ? sample.snake_centroid_px->x() : NAN);
    field(line, sample.snake_centroid_px ? sample.snake_centroid_px->y() : NAN);
    field(line, m.tracked_vehicle ? (*m.tracked_vehicle == f.follows ? 1.0 : 0.0) : NAN);
    field(line, opt(m.vehicle_gap));
    field(line, opt(m.leader_path_deviation));
    // what later rows can no longer ask for
    f.desired.prune(t);
    f.snake.prune(t);
    f.camera_pose.prune(t - 1.0);  // looked up at the snake state's (image) stamp, which is older than t
    f.ctrl.prune(t);
    f.cmd.prune(t);
    f.crumbs.prune(t);
  }
  // crumbs look their odometry up at their stamp, up to a few seconds back
  states_.prune(t - 5.0);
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
  std::snprintf(buf, sizeof buf,
                "{\"sim_t\": %.3f, \"elapsed_s\": %.3f, \"duration_s\": %.3f, \"wall_s\": %.3f, "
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
  {
    FollowerSummary s = f->metrics->summary();
    s.pipeline_ms = f->timing.latencyMs();
    s.stage_cpu_ms = f->timing.stageCpuMs();
    // string stability: this follower's gap-error norms against the vehicle ahead's (a follower of a follower)
    for (const FollowerSummary& ahead : run.followers)
      if (ahead.name == f->follows)
      {
        if (s.gap_error_l2 && ahead.gap_error_l2 && *ahead.gap_error_l2 > 0.0)
          s.gap_error_ratio_l2 = *s.gap_error_l2 / *ahead.gap_error_l2;
        if (s.gap_error_peak_m && ahead.gap_error_peak_m && *ahead.gap_error_peak_m > 0.0)
          s.gap_error_ratio_peak = *s.gap_error_peak_m / *ahead.gap_error_peak_m;
      }
    run.followers.push_back(s);
  }
  const std::string path = params_.out_dir + "/metrics.json";
  if (!writeFileAtomically(path, toJson(run)))
    ROS_ERROR("recorder: cannot write %s", path.c_str());
  else
    ROS_INFO("recorder: %.1f s of sim time in %.1f s wall (real-time factor %.2f): wrote %s", run.sim_duration_s, wall,
             run.real_time_factor ? *run.real_time_factor : NAN, path.c_str());
  ros::shutdown();
}

}  // namespace convoy_sim
