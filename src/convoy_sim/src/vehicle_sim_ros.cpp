#include <convoy_sim/vehicle_sim_ros.h>

#include "odometry_msg.h"

#include <convoy_common/stage_clock.h>
#include <convoy_sim/CameraPose.h>
#include <convoy_msgs/StageTiming.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_msgs/TFMessage.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Header.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

PlanarPose planar(const geometry_msgs::Pose2D& p)
{
  return PlanarPose{ p.x, p.y, p.theta };
}

bool finite(const geometry_msgs::Pose2D& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

/// Index of `name` in the state's vehicles, or -1.
int find(const convoy_sim::WorldState& s, const std::string& name)
{
  for (std::size_t i = 0; i < s.vehicles.size(); ++i)
    if (s.vehicles[i].name == name)
      return static_cast<int>(i);
  return -1;
}
}  // namespace

VehicleSimParams loadVehicleSimParams(const ros::NodeHandle& pnh)
{
  VehicleSimParams p;
  pnh.param("scenario_file", p.scenario_file, p.scenario_file);
  pnh.param("vehicle", p.vehicle, p.vehicle);
  pnh.param("realism", p.realism, p.realism);
  Scenario scenario;
  if (!p.scenario_file.empty())
    scenario = loadScenario(p.scenario_file, p.realism);
  else
  {
    Follower f;
    f.name = p.vehicle;
    scenario.followers.push_back(f);
    if (!p.realism.empty())
    {
      scenario.realism = parseRealism(p.realism, "parameter 'realism'");
      scenario.sensing = sensingProfile(scenario.realism);
      scenario.camera = cameraProfile(scenario.realism);
    }
  }
  p.setup = cameraSetupFromScenario(scenario, p.vehicle);  // throws when the vehicle is not a follower
  for (const Follower& f : scenario.followers)
    if (f.name == p.vehicle)
      p.target = f.follows;
  pnh.param("target", p.target, p.target);
  pnh.param("state_topic", p.state_topic, p.state_topic);
  pnh.param("camera", p.camera, p.camera);
  pnh.param("odom_topic", p.odom_topic, p.odom_topic);
  p.odom_frame = p.vehicle + "/odom";
  p.base_frame = p.vehicle + "/base_link";
  p.camera_frame = p.vehicle + "/camera_link";
  p.optical_frame = p.vehicle + "/camera_optical_frame";
  p.pan_frame = p.vehicle + "/camera_pan";
  pnh.param("odom_frame", p.odom_frame, p.odom_frame);
  pnh.param("base_frame", p.base_frame, p.base_frame);
  pnh.param("camera_frame", p.camera_frame, p.camera_frame);
  pnh.param("optical_frame", p.optical_frame, p.optical_frame);
  pnh.param("pan_frame", p.pan_frame, p.pan_frame);
  pnh.param("world_frame", p.world_frame, p.world_frame);
  pnh.param("publish_tf", p.publish_tf, p.publish_tf);
  pnh.param("render_leader_body", p.render_leader_body, p.render_leader_body);
  // plain overrides of the scenario's camera
  CameraSetup& s = p.setup;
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
  pnh.param("fault_camera_silent_from_s", p.fault_camera_silent_from_s, p.fault_camera_silent_from_s);
  pnh.param("fault_camera_silent_to_s", p.fault_camera_silent_to_s, p.fault_camera_silent_to_s);
  pnh.param("fault_odom_old_from_s", p.fault_odom_old_from_s, p.fault_odom_old_from_s);
  pnh.param("fault_odom_old_to_s", p.fault_odom_old_to_s, p.fault_odom_old_to_s);
  pnh.param("fault_odom_age_s", p.fault_odom_age_s, p.fault_odom_age_s);
  p.validate();
  return p;
}

VehicleSimRos::VehicleSimRos(ros::NodeHandle nh, ros::NodeHandle pnh) : params_(loadVehicleSimParams(pnh))
{
  if (params_.camera)
    camera_ = std::make_unique<SimCamera>(params_.setup);
  const CameraPan& pan = params_.setup.scenario.camera.pan;
  if (params_.camera && pan.enabled)
  {
    pan_ = std::make_unique<PanJoint>(
        PanJoint::Limits{ pan.limit_deg * M_PI / 180.0, pan.max_rate_dps * M_PI / 180.0 });
    camera_->setPan(pan_.get());
  }
  ROS_INFO_STREAM(params_.describe());
  if (pan_)
    ROS_INFO_STREAM("vehicle_sim [" << params_.vehicle << "]: camera on a pan joint: +-" << pan.limit_deg << " deg, "
                                    << pan.max_rate_dps << " deg/s; absolute commands on pan/command "
                                    << "(sensor_msgs/JointState, rad) act " << params_.setup.scenario.pipeline_latency_s
                                    << " s after their stamp; tf " << params_.base_frame << " -> " << params_.pan_frame
                                    << " at every frame");
  odom_pub_ = nh.advertise<nav_msgs::Odometry>(params_.odom_topic, 10);
  tf_pub_ = nh.advertise<tf2_msgs::TFMessage>("/tf", 100);
  truth_pub_ = nh.advertise<nav_msgs::Odometry>("base_pose_ground_truth", 10);
  if (params_.camera)
  {
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 2);
    image_pub_ = nh.advertise<sensor_msgs::Image>("camera/image_raw", 2);
    target_pub_ = nh.advertise<geometry_msgs::PoseStamped>("camera/target_truth", 2);
    camera_pose_pub_ = nh.advertise<convoy_sim::CameraPose>("camera/pose_truth", 2);
    timing_pub_ = nh.advertise<convoy_msgs::StageTiming>("pipeline_timing", 20);
    if (params_.publish_tf)
      publishStaticTf();
  }
  if (pan_)
  {
    pan_state_pub_ = nh.advertise<sensor_msgs::JointState>("pan/state", 10);
    pan_ack_pub_ = nh.advertise<std_msgs::Header>("pan/ack", 100);
    pan_sub_ = nh.subscribe("pan/command", 100, &VehicleSimRos::panCallback, this, ros::TransportHints().tcpNoDelay());
  }
  // every state in order, none dropped (the pipeline behind depends on seeing each frame)
  state_sub_ = nh.subscribe(params_.state_topic, 1000, &VehicleSimRos::stateCallback, this,
                            ros::TransportHints().tcpNoDelay());
}

void VehicleSimRos::publishStaticTf()
{
  Eigen::Isometry3d link_to_optical = Eigen::Isometry3d::Identity();
  link_to_optical.linear() = cameraLinkToOptical();
  if (pan_)
    // base_link -> camera_pan moves (published at every frame); camera_link sits on the pan joint
    static_tf_.sendTransform(
        { toTransform(Eigen::Isometry3d::Identity(), params_.pan_frame, params_.camera_frame, ros::Time(0)),
          toTransform(link_to_optical, params_.camera_frame, params_.optical_frame, ros::Time(0)) });
  else
    static_tf_.sendTransform(
        { toTransform(baseToCameraLink(params_.setup.mount), params_.base_frame, params_.camera_frame, ros::Time(0)),
          toTransform(link_to_optical, params_.camera_frame, params_.optical_frame, ros::Time(0)) });
}

void VehicleSimRos::panCallback(const sensor_msgs::JointState::ConstPtr& msg)
{
  // runs on the nodelet's queue, in order with the world's states. The pan controller sends one
  // command per frame; the acknowledgement tells a lock-step world that the command is here.
  std_msgs::HeaderPtr ack = boost::make_shared<std_msgs::Header>();
  ack->stamp = msg->header.stamp;
  if (msg->position.empty() || !std::isfinite(msg->position[0]) || msg->header.stamp.isZero())
    ROS_WARN_THROTTLE(2.0, "vehicle_sim [%s]: pan/command needs a stamp and a finite position[0] (rad): ignored",
                      params_.vehicle.c_str());
  else
  {
    const double t = msg->header.stamp.toSec() + params_.setup.scenario.pipeline_latency_s;
    if (!pan_->command(t, msg->position[0]))
      ROS_WARN_THROTTLE(2.0, "vehicle_sim [%s]: pan/command stamped %.3f s is older than the last one: ignored",
                        params_.vehicle.c_str(), msg->header.stamp.toSec());
    pan_->forgetBefore(msg->header.stamp.toSec() - 1.0);  // frames render at most ~0.1 s in the past
  }
  pan_ack_pub_.publish(ack);
}

void VehicleSimRos::publishPan(const ros::Time& stamp)
{
  const double a = pan_->angleAt(stamp.toSec());
  if (params_.publish_tf)
  {
    Eigen::Isometry3d T = baseToCameraLink(params_.setup.mount);
    T.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tf2_msgs::TFMessagePtr tf = boost::make_shared<tf2_msgs::TFMessage>();
    tf->transforms.push_back(toTransform(T, params_.base_frame, params_.pan_frame, stamp));
    tf_pub_.publish(tf);
  }
  sensor_msgs::JointStatePtr js = boost::make_shared<sensor_msgs::JointState>();
  js->header.stamp = stamp;
  js->name = { "pan" };
  js->position = { a };
  pan_state_pub_.publish(js);
}

void VehicleSimRos::stateCallback(const convoy_sim::WorldState::ConstPtr& msg)
{
  const ros::Time stamp = msg->header.stamp;
  if (!last_stamp_.isZero() && stamp <= last_stamp_)
  {
    if (stamp == last_stamp_)
      return;  // a repeated state
    ROS_WARN_STREAM("vehicle_sim [" << params_.vehicle << "]: world state time went backwards (" << last_stamp_
                                    << " -> " << stamp << " s): the world restarted; following it");
  }
  const int self = find(*msg, params_.vehicle);
  if (self < 0 || !finite(msg->vehicles[static_cast<std::size_t>(self)].truth) ||
      !finite(msg->vehicles[static_cast<std::size_t>(self)].odom))
  {
    ROS_WARN_STREAM_THROTTLE(5.0, "vehicle_sim [" << params_.vehicle << "]: " << params_.state_topic
                                                  << " has no finite state of this vehicle: ignored");
    return;
  }
  last_stamp_ = stamp;
  publishOdometry(*msg, msg->vehicles[static_cast<std::size_t>(self)]);
  if (msg->frame && params_.camera)
  {
    if (!params_.cameraSilentAt(stamp.toSec()))
      renderFrame(*msg, static_cast<std::size_t>(self));
    else
    {
      // an injected fault: no frame; a lock-step world is told not to wait for its command
      convoy_msgs::StageTimingPtr timing = boost::make_shared<convoy_msgs::StageTiming>();
      timing->header.stamp = stamp;
      timing->stage = "camera_silent";
      timing_pub_.publish(timing);
      ROS_WARN_STREAM_THROTTLE(1.0, "vehicle_sim [" << params_.vehicle << "]: FAULT: camera silent at " << stamp
                                                    << " s (until " << params_.fault_camera_silent_to_s << " s)");
    }
  }
}

void VehicleSimRos::publishOdometry(const convoy_sim::WorldState& s, const convoy_sim::VehicleState& v)
{
  nav_msgs::OdometryPtr odom = boost::make_shared<nav_msgs::Odometry>();
  fillOdometry(*odom, s.header.stamp, params_.odom_frame, params_.base_frame, v.odom.x, v.odom.y, v.odom.theta,
               v.odom_v, v.odom_omega);
  setPlanarCovariance(*odom);
  if (params_.odomOldAt(s.header.stamp.toSec()))
  {
    // an injected fault: the pose of now with a stamp fault_odom_age_s in the past (tf keeps the true stamp)
    odom->header.stamp = s.header.stamp - ros::Duration(std::min(params_.fault_odom_age_s, s.header.stamp.toSec()));
    ROS_WARN_STREAM_THROTTLE(1.0, "vehicle_sim [" << params_.vehicle << "]: FAULT: odometry of " << s.header.stamp
                                                  << " s stamped " << odom->header.stamp << " s");
  }

  nav_msgs::OdometryPtr truth = boost::make_shared<nav_msgs::Odometry>();
  fillOdometry(*truth, s.header.stamp, params_.world_frame, params_.base_frame, v.truth.x, v.truth.y, v.truth.theta,
               v.truth_v, v.truth_omega);

  if (params_.publish_tf)
  {
    // published as a shared pointer, not with tf2_ros::TransformBroadcaster: that one publishes by
    // value, which roscpp serialises and hands to the manager's subscribers later from its poll thread,
    // so the planner could see a frame before that frame's tf. A shared pointer reaches them at once.
    tf2_msgs::TFMessagePtr tf = boost::make_shared<tf2_msgs::TFMessage>();
    tf->transforms.resize(1);
    geometry_msgs::TransformStamped& t = tf->transforms[0];
    t.header = odom->header;
    t.header.stamp = s.header.stamp;  // the true stamp even when the odometry's is a fault's
    t.child_frame_id = odom->child_frame_id;
    t.transform.translation.x = v.odom.x;
    t.transform.translation.y = v.odom.y;
    t.transform.rotation = odom->pose.pose.orientation;
    tf_pub_.publish(tf);
  }
  odom_pub_.publish(odom);
  truth_pub_.publish(truth);
}

void VehicleSimRos::renderFrame(const convoy_sim::WorldState& s, std::size_t self)
{
  const convoy_common::StageClock clock;
  const ros::Time stamp = s.header.stamp;
  const int target = find(s, params_.target);
  const bool have_target = target >= 0 && finite(s.vehicles[static_cast<std::size_t>(target)].truth);
  if (!have_target && !warned_missing_)
  {
    ROS_WARN_STREAM("vehicle_sim [" << params_.vehicle << "]: no vehicle '" << params_.target << "' in "
                                    << params_.state_topic << ": rendering without its plate");
    warned_missing_ = true;
  }
  auto motion = [&](std::size_t i) {
    const convoy_sim::VehicleState& v = s.vehicles[i];
    return VehicleMotion{ planar(v.truth), v.truth_v, v.truth_omega };
  };
  VehicleMotion target_motion;
  if (have_target)
    target_motion = motion(static_cast<std::size_t>(target));
  std::vector<VehicleMotion> others;
  for (std::size_t i = 0; i < s.vehicles.size(); ++i)
    if (i != self && static_cast<int>(i) != target && finite(s.vehicles[i].truth))
      others.push_back(motion(i));

  const CameraSetup& cs = params_.setup;
  const int w = cs.camera.width, h = cs.camera.height;
  sensor_msgs::ImagePtr img = boost::make_shared<sensor_msgs::Image>();
  // stamped with the frame's instant, as a driver stamps a frame when it has it; the exposure was
  // the sensing profile's latency earlier (SimCamera)
  img->header.stamp = stamp;
  img->header.frame_id = params_.optical_frame;
  img->width = w;
  img->height = h;
  img->encoding = sensor_msgs::image_encodings::RGBA8;
  img->is_bigendian = 0;
  img->step = 4 * w;
  img->data.resize(static_cast<std::size_t>(img->step) * h);
  SimCameraFrame frame;
  try
  {
    frame = camera_->render(motion(self), have_target ? &target_motion : nullptr, others, stamp.toSec(), s.frame_index,
                            params_.render_leader_body, img->data.data(), w, h, img->step);
  }
  catch (const std::exception& e)
  {
    // the renderer refuses only a malformed setup, which validate() already excludes: a bug, said loudly
    ROS_ERROR_THROTTLE(2.0, "vehicle_sim [%s]: frame at %.3f s not rendered: %s", params_.vehicle.c_str(),
                       stamp.toSec(), e.what());
    return;
  }
  const PlateGroundTruth& gt = frame.truth;

  sensor_msgs::CameraInfoPtr info = boost::make_shared<sensor_msgs::CameraInfo>();
  info->header = img->header;
  info->width = w;
  info->height = h;
  info->distortion_model = "plumb_bob";
  const LensDistortion& d = camera_->camera().distortion;
  info->D = { d.k1, d.k2, d.p1, d.p2, d.k3 };
  info->K = { cs.camera.fx, 0.0, cs.camera.cx, 0.0, cs.camera.fy, cs.camera.cy, 0.0, 0.0, 1.0 };
  info->R = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  info->P = { cs.camera.fx, 0.0, cs.camera.cx, 0.0, 0.0, cs.camera.fy, cs.camera.cy, 0.0, 0.0, 0.0, 1.0, 0.0 };

  // the pan at the image stamp, then camera_info before the image: the interface has both before
  // the frame's snake state
  if (pan_)
    publishPan(stamp);
  info_pub_.publish(info);
  image_pub_.publish(img);
  if (gt.present)
  {
    geometry_msgs::PoseStampedPtr truth = boost::make_shared<geometry_msgs::PoseStamped>();
    truth->header = img->header;
    truth->pose = tf2::toMsg(gt.T_camera_plate);
    target_pub_.publish(truth);
  }
  {
    // where the camera truly was for this image (the identity judge of the recorder projects through it)
    convoy_sim::CameraPosePtr cam = boost::make_shared<convoy_sim::CameraPose>();
    cam->header.stamp = stamp;
    cam->header.frame_id = params_.world_frame;
    cam->exposure_mid.fromSec(std::max(0.0, frame.exposure_mid_s));
    cam->pose = tf2::toMsg(frame.T_world_camera);
    camera_pose_pub_.publish(cam);
  }
  if (timing_pub_.getNumSubscribers() > 0)
  {
    convoy_msgs::StageTimingPtr timing = boost::make_shared<convoy_msgs::StageTiming>();
    timing->header.stamp = stamp;
    timing->stage = "camera";
    timing->cpu_ms = clock.cpuMs();
    timing->start_mono_s = clock.startMonoS();
    timing->end_mono_s = convoy_common::StageClock::monoS();
    timing_pub_.publish(timing);
  }
}

}  // namespace convoy_sim
