// ROS wrapper of the interface (thesis Sec 3.3): SnakeState + CameraInfo -> convoy_msgs/Breadcrumb.
//
// Topics (relative to the vehicle namespace): sub `snake_state`, `camera/camera_info`; pub `breadcrumb`
// at ~breadcrumb_rate_hz (Table 6.1: 1 Hz): the first snake state at or after each point of that
// grid of image stamps (BreadcrumbSchedule), stamped with its image time; `leader_position` (the same
// relative position for every snake state, after the frame's breadcrumb); `pipeline_timing`
// (convoy_msgs/StageTiming, stage "interface"); service `calibrate` (convoy_msgs/Calibrate).
// Threads: subscriptions, the tf listener and dynamic_reconfigure run on the nodelet's single-threaded
// queue, in arrival order; the calibrate service has its own callback queue and spinner thread (it
// waits for snake states).
// `state_mutex_` guards the latest state, intrinsics and parameters; `calibration_cv_` signals new states.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>

#include <convoy_msgs/Breadcrumb.h>
#include <convoy_msgs/Calibrate.h>
#include <convoy_msgs/SnakeState.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "convoy_tracking/InterfaceConfig.h"
#include "convoy_tracking/breadcrumb_schedule.h"
#include "convoy_tracking/relative_position.h"

namespace convoy_tracking
{
class InterfaceRos
{
public:
  InterfaceRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~InterfaceRos();

private:
  void stateCallback(const convoy_msgs::SnakeStateConstPtr& msg);
  void infoCallback(const sensor_msgs::CameraInfoConstPtr& msg);
  /// The relative position of snake state s as a breadcrumb (valid or not) in base_frame_; the caller
  /// holds state_mutex_. camera_frame / camera_point: for the tf mount correction (toBase).
  void fillCrumb(const convoy_msgs::SnakeState& s, convoy_msgs::Breadcrumb* crumb, std::string* camera_frame,
                 Eigen::Vector3d* camera_point) const;
  void toBase(convoy_msgs::Breadcrumb* crumb, const std::string& camera_frame, const Eigen::Vector3d& camera_point);
  bool calibrate(convoy_msgs::Calibrate::Request& req, convoy_msgs::Calibrate::Response& res);
  void reconfigure(InterfaceConfig& config, uint32_t level);
  Intrinsics currentIntrinsics(const convoy_msgs::SnakeState& s) const;
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber state_sub_, info_sub_;
  ros::Publisher crumb_pub_;
  ros::Publisher position_pub_;  // leader_position: every snake state's relative position (only when subscribed)
  ros::Publisher timing_pub_;
  ros::CallbackQueue service_queue_;
  std::unique_ptr<ros::AsyncSpinner> service_spinner_;
  ros::ServiceServer calibrate_srv_;
  std::unique_ptr<dynamic_reconfigure::Server<InterfaceConfig>> reconfigure_server_;
  boost::recursive_mutex reconfigure_mutex_;
  diagnostic_updater::Updater diagnostics_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  mutable std::mutex state_mutex_;  // protects everything below
  std::condition_variable calibration_cv_;
  InterfaceParams params_;
  std::string base_frame_, calibration_file_;
  bool use_tf_ = true;
  double max_state_age_s_ = 0.5;
  convoy_msgs::SnakeStateConstPtr latest_;
  std::unique_ptr<BreadcrumbSchedule> schedule_;
  bool was_lost_ = false;
  bool have_info_ = false;
  Intrinsics info_intrinsics_;
  unsigned long state_count_ = 0;
  unsigned long crumbs_ = 0, valid_crumbs_ = 0;
  double last_depth_m_ = 0.0;
};

}  // namespace convoy_tracking
