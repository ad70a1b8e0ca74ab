// ROS wrapper of the pan controller (docs/pan.md). In the follower's namespace:
//   sub  snake_state (convoy_msgs/SnakeState)     every frame: the centroid, the lost flag
//   sub  camera/camera_info                       the intrinsics for the centroid's bearing
//                                                 (else ~focal_length_px and the image centre)
//   tf   ~base_frame <- the snake state's frame_id (the optical frame) at the image stamp: the
//        camera's pan then (the yaw of its optical axis in the body)
//   pub  pan/command (sensor_msgs/JointState)      one per snake state, stamped with its image:
//        name ["pan"], position [absolute pan, rad, + left], velocity [the slew limit, rad/s]
// Parameters (config/pan.yaml, units in the names): PanControllerParams in deg, plus base_frame.
#pragma once

#include "convoy_tracking/pan_controller.h"

#include <convoy_msgs/SnakeState.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>

namespace convoy_tracking
{
/// PanControllerParams from ~deadband_deg, ~max_rate_dps, ~limit_deg, ~search_rate_dps, ~search_delay_s.
PanControllerParams loadPanControllerParams(const ros::NodeHandle& pnh);

class PanControllerRos
{
public:
  /// Throws std::invalid_argument naming a bad parameter.
  PanControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  // both on the nodelet's single-threaded queue (the tf listener too: a frame's tf comes before it)
  void stateCallback(const convoy_msgs::SnakeState::ConstPtr& msg);
  void infoCallback(const sensor_msgs::CameraInfo::ConstPtr& msg);

  ros::NodeHandle nh_;
  std::unique_ptr<PanController> controller_;
  std::string base_frame_;
  double focal_length_px_ = 835.235;  ///< px: the calibrated focal length (Table 6.1) until a CameraInfo comes
  double fx_ = 0.0, cx_ = -1.0;       ///< from camera_info (fx 0: none yet)
  double command_rad_ = 0.0;          ///< the last command (held while the pan is not known)
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber state_sub_, info_sub_;
  ros::Publisher command_pub_;
};

}  // namespace convoy_tracking
