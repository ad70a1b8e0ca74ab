#include "convoy_tracking/pan_controller_ros.h"

#include <image_geometry/pinhole_camera_model.h>
#include <sensor_msgs/JointState.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace convoy_tracking
{
namespace
{
constexpr double kDeg = M_PI / 180.0;
}

PanControllerParams loadPanControllerParams(const ros::NodeHandle& pnh)
{
  PanControllerParams p;
  double deadband_deg = p.deadband_rad / kDeg, rate_dps = p.max_rate_rps / kDeg, limit_deg = p.limit_rad / kDeg,
         search_dps = p.search_rate_rps / kDeg;
  pnh.param("deadband_deg", deadband_deg, deadband_deg);
  pnh.param("max_rate_dps", rate_dps, rate_dps);
  pnh.param("limit_deg", limit_deg, limit_deg);
  pnh.param("search_rate_dps", search_dps, search_dps);
  pnh.param("search_delay_s", p.search_delay_s, p.search_delay_s);
  p.deadband_rad = deadband_deg * kDeg;
  p.max_rate_rps = rate_dps * kDeg;
  p.limit_rad = limit_deg * kDeg;
  p.search_rate_rps = search_dps * kDeg;
  return p;
}

PanControllerRos::PanControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh)
{
  const PanControllerParams p = loadPanControllerParams(pnh);
  std::string err = p.validate();
  if (!err.empty())
    throw std::invalid_argument(err + " (the parameters are in deg, deg/s: " + pnh.getNamespace() + ")");
  std::string ns = nh_.getNamespace();
  while (!ns.empty() && ns.front() == '/')
    ns.erase(0, 1);
  pnh.param("base_frame", base_frame_, ns.empty() ? std::string("base_link") : ns + "/base_link");
  pnh.param("focal_length_px", focal_length_px_, focal_length_px_);
  if (base_frame_.empty() || base_frame_.front() == '/')
    throw std::invalid_argument("parameter 'base_frame' = '" + base_frame_ +
                                "' must be non-empty and not start with '/'");
  if (!(focal_length_px_ > 0.0 && std::isfinite(focal_length_px_)))
    throw std::invalid_argument("parameter 'focal_length_px' = " + std::to_string(focal_length_px_) +
                                " must be > 0 px");
  controller_.reset(new PanController(p));
  ROS_INFO_STREAM("pan controller: deadband " << p.deadband_rad / kDeg << " deg, slew " << p.max_rate_rps / kDeg
                                              << " deg/s, limits +-" << p.limit_rad / kDeg << " deg, search sweep "
                                              << p.search_rate_rps / kDeg << " deg/s after " << p.search_delay_s
                                              << " s lost; pan from tf " << base_frame_ << " <- the image's frame");
  tf_listener_.reset(new tf2_ros::TransformListener(tf_buffer_, nh_, false));  // on this queue, in order
  command_pub_ = nh_.advertise<sensor_msgs::JointState>("pan/command", 10);
  info_sub_ = nh_.subscribe("camera/camera_info", 2, &PanControllerRos::infoCallback, this);
  state_sub_ = nh_.subscribe("snake_state", 5, &PanControllerRos::stateCallback, this);
}

void PanControllerRos::infoCallback(const sensor_msgs::CameraInfo::ConstPtr& msg)
{
  image_geometry::PinholeCameraModel model;
  try
  {
    if (model.fromCameraInfo(*msg) && model.fx() > 0.0 && std::isfinite(model.fx()) && std::isfinite(model.cx()))
    {
      fx_ = model.fx();
      cx_ = model.cx();
      return;
    }
  }
  catch (const std::exception&)
  {}
  ROS_WARN_THROTTLE(10.0, "pan controller: camera/camera_info without a usable fx, cx: using focal_length_px");
}

void PanControllerRos::stateCallback(const convoy_msgs::SnakeState::ConstPtr& msg)
{
  PanController::Input in;
  in.t_s = msg->header.stamp.toSec();
  in.tracking = msg->status == convoy_msgs::SnakeState::STATUS_TRACKING;
  const double fx = fx_ > 0.0 ? fx_ : focal_length_px_;
  const double cx = fx_ > 0.0 ? cx_ : (msg->image_width > 0 ? msg->image_width - 1.0 : 639.0) / 2.0;
  in.bearing_rad = std::atan2(cx - msg->xc_px, fx);  // + left: a centroid left of the centre
  bool have_pan = false;
  try
  {
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(base_frame_, msg->header.frame_id,
                                                                         msg->header.stamp);
    const Eigen::Quaterniond q(t.transform.rotation.w, t.transform.rotation.x, t.transform.rotation.y,
                               t.transform.rotation.z);
    const Eigen::Vector3d axis = q * Eigen::Vector3d::UnitZ();  // the optical axis in the body
    in.pan_rad = std::atan2(axis.y(), axis.x());
    have_pan = std::isfinite(in.pan_rad);
  }
  catch (const tf2::TransformException& e)
  {
    ROS_WARN_STREAM_THROTTLE(5.0, "pan controller: no tf " << base_frame_ << " <- " << msg->header.frame_id << " at "
                                                           << msg->header.stamp << " (" << e.what()
                                                           << "): the pan holds");
  }
  // no pan known: the direction of the target is unknown; the command holds (a lost target would
  // otherwise start a sweep away from one that is still in view)
  if (have_pan)
    command_rad_ = controller_->update(in).command_rad;
  sensor_msgs::JointStatePtr cmd(new sensor_msgs::JointState);
  cmd->header.stamp = msg->header.stamp;
  cmd->name = { "pan" };
  cmd->position = { command_rad_ };
  cmd->velocity = { controller_->params().max_rate_rps };
  command_pub_.publish(cmd);
}

}  // namespace convoy_tracking
