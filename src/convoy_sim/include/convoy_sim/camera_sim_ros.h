// ROS wrapper of the simulated camera of one follower (docs/camera.md).
//
//   sub  base_pose_ground_truth (nav_msgs/Odometry, world)   this follower's true pose (param follower_truth_topic)
//   sub  /leader/base_pose_ground_truth (nav_msgs/Odometry)  the plate carrier (param leader_truth_topic)
//   sub  other_vehicle_topics[] (nav_msgs/Odometry)           other vehicles drawn in the scene (convoys)
//   pub  camera/image_raw (sensor_msgs/Image, rgba8, step 4*width, a new message per frame)
//   pub  camera/camera_info (sensor_msgs/CameraInfo, same stamp and frame)
//   pub  camera/target_truth (geometry_msgs/PoseStamped: plate centre pose in the optical frame)
//   tf   (static) <follower>/base_link -> <follower>/camera_link -> <follower>/camera_optical_frame
// Renders at rate_hz on ROS time (sim time under /use_sim_time); both poses are extrapolated with
// their twists to the exact image stamp.
#pragma once

#include <convoy_sim/camera_sim_params.h>
#include <convoy_sim/renderer.h>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace convoy_sim
{
/// Reads CameraSimParams from the private node handle (scenario_file + follower, then overrides).
/// Throws ScenarioError / std::invalid_argument with a message naming the parameter.
CameraSimParams loadCameraSimParams(const ros::NodeHandle& pnh);

class CameraSimRos
{
public:
  /// nh: the follower's namespace (topics); pnh: private parameters. Throws on bad parameters.
  CameraSimRos(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  struct TimedPose
  {
    bool valid = false;
    ros::Time stamp;
    PlanarPose pose;
    double vx = 0.0, vy = 0.0, wz = 0.0;
  };
  // Callbacks run on the nodelet's single-threaded queue; pose_mutex_ still guards the poses so a
  // multi-threaded manager is safe.
  void followerCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void leaderCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void otherCallback(const nav_msgs::Odometry::ConstPtr& msg, std::size_t index);
  void storePose(const nav_msgs::Odometry::ConstPtr& msg, const char* topic, TimedPose* out);
  /// The pose at `stamp` (extrapolated within max_extrapolation_s); false if none.
  bool poseAt(const TimedPose& p, const ros::Time& stamp, double max_age_s, PlanarPose* out, const char* what) const;
  void renderTimer(const ros::TimerEvent& ev);
  void publishStaticTf();

  CameraSimParams params_;
  std::unique_ptr<Renderer> renderer_;
  ros::Subscriber follower_sub_, leader_sub_;
  std::vector<ros::Subscriber> other_subs_;
  ros::Publisher image_pub_, info_pub_, truth_pub_;
  ros::Timer timer_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::mutex pose_mutex_;  ///< guards follower_, leader_, others_
  TimedPose follower_, leader_;
  std::vector<TimedPose> others_;
  ros::Time last_stamp_;
};

}  // namespace convoy_sim
