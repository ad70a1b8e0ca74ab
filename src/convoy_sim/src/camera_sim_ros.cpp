#include <convoy_sim/camera_sim_ros.h>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>

namespace convoy_sim
{
namespace
{
geometry_msgs::TransformStamped toTransform(const Eigen::Isometry3d& T, const std::string& parent,
                                            const std::string& child, const ros::Time& stamp)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = T.translation().x();
  t.transform.translation.y = T.translation().y();
  t.transform.translation.z = T.translation().z();
  const Eigen::Quaterniond q(T.linear());
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}
}  // namespace

CameraSimParams loadCameraSimParams(const ros::NodeHandle& pnh)
{
  CameraSimParams p;
  pnh.param("scenario_file", p.scenario_file, p.scenario_file);
  pnh.param("follower", p.follower, p.follower);
  Scenario scenario;
  if (!p.scenario_file.empty())
    scenario = loadScenario(p.scenario_file);
  else
  {
    Follower f;
    f.name = p.follower;
    scenario.followers.push_back(f);
  }
  p.setup = cameraSetupFromScenario(scenario, p.follower);
  pnh.param("follower_truth_topic", p.follower_truth_topic, p.follower_truth_topic);
  pnh.param("leader_truth_topic", p.leader_truth_topic, p.leader_truth_topic);
  pnh.param("other_vehicle_topics", p.other_vehicle_topics, p.other_vehicle_topics);
  p.base_frame = p.follower + "/base_link";
  p.camera_frame = p.follower + "/camera_link";
  p.optical_frame = p.follower + "/camera_optical_frame";
  pnh.param("base_frame", p.base_frame, p.base_frame);
  pnh.param("camera_frame", p.camera_frame, p.camera_frame);
  pnh.param("optical_frame", p.optical_frame, p.optical_frame);
  pnh.param("publish_tf", p.publish_tf, p.publish_tf);
  pnh.param("render_leader_body", p.render_leader_body, p.render_leader_body);
  pnh.param("max_extrapolation_s", p.max_extrapolation_s, p.max_extrapolation_s);
  pnh.param("pose_timeout_s", p.pose_timeout_s, p.pose_timeout_s);
  // plain overrides of the scenario's camera
  CameraSetup& s = p.setup;
  pnh.param("rate_hz", s.rate_hz, s.rate_hz);
  pnh.param("width", s.camera.width, s.camera.width);
  pnh.param("height", s.camera.height, s.camera.height);
  pnh.param("fx", s.camera.fx, s.camera.fx);
  pnh.param("fy", s.camera.fy, s.camera.fy);
  s.camera.cx = 0.5 * s.camera.width;  // re-derived from an overridden width unless given
  s.camera.cy = 0.5 * s.camera.height;
  if (scenario.camera.cx >= 0.0)
    s.camera.cx = scenario.camera.cx;
  if (scenario.camera.cy >= 0.0)
    s.camera.cy = scenario.camera.cy;
  pnh.param("cx", s.camera.cx, s.camera.cx);
  pnh.param("cy", s.camera.cy, s.camera.cy);
  pnh.param("noise_std", s.noise_std, s.noise_std);
  pnh.param("mount_x", s.mount.x, s.mount.x);
  pnh.param("mount_y", s.mount.y, s.mount.y);
  pnh.param("mount_z", s.mount.z, s.mount.z);
  pnh.param("background_texture", s.scene.backdrop.textured, s.scene.backdrop.textured);
  p.validate();
  return p;
}

CameraSimRos::CameraSimRos(ros::NodeHandle nh, ros::NodeHandle pnh) : params_(loadCameraSimParams(pnh))
{
  renderer_ = std::make_unique<Renderer>(params_.setup.camera, params_.setup.scene);
  ROS_INFO_STREAM(params_.describe());
  image_pub_ = nh.advertise<sensor_msgs::Image>("camera/image_raw", 2);
  info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 2);
  truth_pub_ = nh.advertise<geometry_msgs::PoseStamped>("camera/target_truth", 2);
  follower_sub_ = nh.subscribe(params_.follower_truth_topic, 10, &CameraSimRos::followerCallback, this,
                               ros::TransportHints().tcpNoDelay());
  leader_sub_ = nh.subscribe(params_.leader_truth_topic, 10, &CameraSimRos::leaderCallback, this,
                             ros::TransportHints().tcpNoDelay());
  others_.resize(params_.other_vehicle_topics.size());
  for (std::size_t k = 0; k < params_.other_vehicle_topics.size(); ++k)
    other_subs_.push_back(nh.subscribe<nav_msgs::Odometry>(
        params_.other_vehicle_topics[k], 10, [this, k](const nav_msgs::Odometry::ConstPtr& m) { otherCallback(m, k); }));
  if (params_.publish_tf)
    publishStaticTf();
  timer_ = nh.createTimer(ros::Duration(1.0 / params_.setup.rate_hz), &CameraSimRos::renderTimer, this);
}

void CameraSimRos::publishStaticTf()
{
  const ros::Time now = ros::Time::now();
  Eigen::Isometry3d link_to_optical = Eigen::Isometry3d::Identity();
  link_to_optical.linear() = cameraLinkToOptical();
  static_tf_.sendTransform({ toTransform(baseToCameraLink(params_.setup.mount), params_.base_frame, params_.camera_frame, now),
                             toTransform(link_to_optical, params_.camera_frame, params_.optical_frame, now) });
}

void CameraSimRos::followerCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  storePose(msg, params_.follower_truth_topic.c_str(), &follower_);
}

void CameraSimRos::leaderCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  storePose(msg, params_.leader_truth_topic.c_str(), &leader_);
}

void CameraSimRos::otherCallback(const nav_msgs::Odometry::ConstPtr& msg, std::size_t index)
{
  storePose(msg, params_.other_vehicle_topics[index].c_str(), &others_[index]);
}

void CameraSimRos::storePose(const nav_msgs::Odometry::ConstPtr& msg, const char* topic, TimedPose* out)
{
  const auto& p = msg->pose.pose;
  const auto& q = p.orientation;
  const auto& tw = msg->twist.twist;
  const double qn = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(qn) || qn < 1e-6 ||
      !std::isfinite(tw.linear.x) || !std::isfinite(tw.linear.y) || !std::isfinite(tw.angular.z))
  {
    ROS_WARN_THROTTLE(2.0, "camera_sim: ignoring %s: non-finite pose/twist or zero quaternion", topic);
    return;
  }
  if (!msg->header.frame_id.empty() && msg->header.frame_id != "world")
    ROS_WARN_THROTTLE(10.0, "camera_sim: %s is in frame '%s'; expected 'world' (using it as world)", topic,
                      msg->header.frame_id.c_str());
  TimedPose t;
  t.valid = true;
  t.stamp = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
  t.pose.x = p.position.x;
  t.pose.y = p.position.y;
  t.pose.yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)) ;
  t.vx = tw.linear.x;
  t.vy = tw.linear.y;
  t.wz = tw.angular.z;
  std::lock_guard<std::mutex> lock(pose_mutex_);
  *out = t;
}

bool CameraSimRos::poseAt(const TimedPose& p, const ros::Time& stamp, double max_age_s, PlanarPose* out,
                          const char* what) const
{
  if (!p.valid)
    return false;
  const double dt = (stamp - p.stamp).toSec();
  if (dt > max_age_s)
  {
    ROS_WARN_THROTTLE(2.0, "camera_sim: the %s pose is %.2f s old at the image stamp (> %.2f s): dropped", what, dt,
                      max_age_s);
    return false;
  }
  if (std::fabs(dt) <= params_.max_extrapolation_s)
    *out = extrapolate(p.pose, p.vx, p.vy, p.wz, dt);
  else
  {
    ROS_WARN_THROTTLE(2.0, "camera_sim: the %s pose is %.2f s from the image stamp: held, not extrapolated", what, dt);
    *out = p.pose;
  }
  return true;
}

void CameraSimRos::renderTimer(const ros::TimerEvent& ev)
{
  // Stamps on the timer's grid (multiples of 1/rate_hz of ROS time) while the timer keeps up; when
  // the callback is late by half a period or more (start-up before /clock, a starved CPU, a clock
  // jump) the frame shows the scene at the current time instead.
  const ros::Time now = ros::Time::now();
  if (now.isZero())
    return;  // sim time has not started
  const double period = 1.0 / params_.setup.rate_hz;
  ros::Time stamp = ev.current_expected;
  if (stamp.isZero() || std::fabs((now - stamp).toSec()) >= 0.5 * period)
    stamp = now;
  if (!last_stamp_.isZero() && stamp <= last_stamp_)
  {
    ROS_WARN_THROTTLE(2.0, "camera_sim: time went backwards (%.3f after %.3f): dropping old poses", stamp.toSec(),
                      last_stamp_.toSec());
    std::lock_guard<std::mutex> lock(pose_mutex_);
    if (stamp < last_stamp_)
    {
      follower_ = TimedPose();
      leader_ = TimedPose();
    }
    last_stamp_ = stamp;
    return;
  }
  PlanarPose follower, leader;
  bool have_follower, have_leader;
  std::vector<PlanarPose> others;
  {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    have_follower = poseAt(follower_, stamp, 1e9, &follower, "follower");
    have_leader = poseAt(leader_, stamp, params_.pose_timeout_s, &leader, "leader");
    for (const auto& o : others_)
    {
      PlanarPose p;
      if (poseAt(o, stamp, params_.pose_timeout_s, &p, "other vehicle"))
        others.push_back(p);
    }
  }
  if (!have_follower)
  {
    ROS_WARN_THROTTLE(5.0, "camera_sim: no pose on %s yet: not rendering", follower_sub_.getTopic().c_str());
    return;
  }
  if (!have_leader)
    ROS_WARN_THROTTLE(5.0, "camera_sim: no pose on %s: rendering without the plate", leader_sub_.getTopic().c_str());
  last_stamp_ = stamp;

  const CameraSetup& s = params_.setup;
  FrameInput in;
  in.T_world_camera = cameraInWorld(follower, s.mount);
  in.plate_present = have_leader;
  if (have_leader)
  {
    in.T_world_plate = plateInWorld(leader, s.mount.z, jitterAngles(s.jitter, stamp.toSec(), s.jitter_seed));
    if (params_.render_leader_body)
      in.vehicle_boxes = leaderBody(leader, s.mount.z - 0.5 * s.scene.plate.height_m - s.scene.plate.border_m, s.mount.z);
  }
  const double plate_bottom = s.mount.z - 0.5 * s.scene.plate.height_m - s.scene.plate.border_m;
  for (const auto& o : others)
  {
    in.other_plates_in_world.push_back(plateInWorld(o, s.mount.z, Eigen::Vector3d::Zero()));
    if (params_.render_leader_body)
      for (const auto& b : leaderBody(o, plate_bottom, s.mount.z))
        in.vehicle_boxes.push_back(b);
  }
  in.gain = std::max(0.0, s.scenario.lightingGain(stamp.toSec()));
  in.noise_std = s.noise_std;
  in.frame_index = static_cast<std::uint64_t>(std::llround(stamp.toSec() * s.rate_hz));

  const int w = s.camera.width, h = s.camera.height;
  sensor_msgs::ImagePtr img = boost::make_shared<sensor_msgs::Image>();
  img->header.stamp = stamp;
  img->header.frame_id = params_.optical_frame;
  img->width = w;
  img->height = h;
  img->encoding = sensor_msgs::image_encodings::RGBA8;
  img->is_bigendian = 0;
  img->step = 4 * w;
  img->data.resize(static_cast<std::size_t>(img->step) * h);
  PlateGroundTruth gt;
  try
  {
    gt = renderer_->render(in, img->data.data(), w, h, img->step);
  }
  catch (const std::exception& e)
  {
    ROS_WARN_THROTTLE(2.0, "camera_sim: frame not rendered: %s", e.what());
    return;
  }

  sensor_msgs::CameraInfoPtr info = boost::make_shared<sensor_msgs::CameraInfo>();
  info->header = img->header;
  info->width = w;
  info->height = h;
  info->distortion_model = "plumb_bob";
  info->D.assign(5, 0.0);
  info->K = { s.camera.fx, 0.0, s.camera.cx, 0.0, s.camera.fy, s.camera.cy, 0.0, 0.0, 1.0 };
  info->R = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  info->P = { s.camera.fx, 0.0, s.camera.cx, 0.0, 0.0, s.camera.fy, s.camera.cy, 0.0, 0.0, 0.0, 1.0, 0.0 };

  image_pub_.publish(img);
  info_pub_.publish(info);
  if (gt.present)
  {
    geometry_msgs::PoseStampedPtr truth = boost::make_shared<geometry_msgs::PoseStamped>();
    truth->header = img->header;
    const Eigen::Vector3d t = gt.T_camera_plate.translation();
    const Eigen::Quaterniond q(gt.T_camera_plate.linear());
    truth->pose.position.x = t.x();
    truth->pose.position.y = t.y();
    truth->pose.position.z = t.z();
    truth->pose.orientation.x = q.x();
    truth->pose.orientation.y = q.y();
    truth->pose.orientation.z = q.z();
    truth->pose.orientation.w = q.w();
    truth_pub_.publish(truth);
  }
}

}  // namespace convoy_sim
