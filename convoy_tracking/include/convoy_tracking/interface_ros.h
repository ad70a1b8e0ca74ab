// ROS wrapper of the interface (thesis Sec 3.3): SnakeState + CameraInfo -> convoy_msgs/Breadcrumb.
//
// Topics (relative to the vehicle namespace): sub `snake_state`, `camera/camera_info`; pub `breadcrumb`
// at ~breadcrumb_rate_hz (Table 6.1: 1 Hz): the first snake state at or after each point of that
// grid of image stamps (BreadcrumbSchedule), stamped with its image time; `leader_position` (the same
// relative position for every snake state, after the frame's breadcrumb); `pipeline_timing`
// (convoy_msgs/StageTiming, stage "interface"); service `calibrate` (convoy_msgs/Calibrate).
// Intrinsics: from ~camera_info_url when set (camera_info_manager: file://, package://, ${ROS_HOME};
// e.g. the ost.yaml Debian's camera_calibration writes), else from camera/camera_info, else (no
// CameraInfo ever) the calibrated focal length and the image centre. Every CameraInfo goes through
// checkIntrinsics: an implausible one (placeholder K, fx inconsistent with the depth gain, principal
// point outside the image, non-finite, zero) is refused: breadcrumbs and leader positions are invalid
// while it stands and the diagnostic is ERROR naming the reason. Before any CameraInfo arrived the
// intrinsics count as unknown for ~camera_info_wait_s of image time (no guess while the camera's own
// CameraInfo may still be on its way), then the calibrated focal length is used.
// Calibration: the calibrate service writes ~user_calibration_file (default
// ${ROS_HOME}/convoy/<namespace>/calibration.yaml), never into the package; that file, when it exists,
// overrides depth_gain / focal_length_px at start-up (~load_user_calibration).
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

namespace camera_info_manager
{
class CameraInfoManager;
}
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
  /// Checks a CameraInfo (from `source`) and accepts or refuses it; logs and forces a diagnostic on a change.
  void applyCameraInfo(const sensor_msgs::CameraInfo& msg, const std::string& source);
  /// Re-runs checkIntrinsics on the last CameraInfo (after the calibration changed); caller holds state_mutex_.
  void recheckIntrinsics();
  /// ~camera_info_url: re-reads the camera_info_manager (picks up a set_camera_info), wall timer 1 Hz.
  void urlTimerCallback(const ros::WallTimerEvent&);
  /// The user calibration file or a refusal if it lies in the package directory (`why` non-empty).
  std::string outputPath(const std::string& requested, std::string* why) const;
  /// The relative position of snake state s as a breadcrumb (valid or not) in base_frame_; the caller
  /// holds state_mutex_. camera_frame / camera_point: for the tf mount correction (toBase).
  void fillCrumb(const convoy_msgs::SnakeState& s, convoy_msgs::Breadcrumb* crumb, std::string* camera_frame,
                 Eigen::Vector3d* camera_point) const;
  void toBase(convoy_msgs::Breadcrumb* crumb, const std::string& camera_frame, const Eigen::Vector3d& camera_point);
  bool calibrate(convoy_msgs::Calibrate::Request& req, convoy_msgs::Calibrate::Response& res);
  void reconfigure(InterfaceConfig& config, uint32_t level);
  /// The intrinsics in use for state s; `refused` (if given) gets the reason the CameraInfo is refused
  /// (empty when the intrinsics can be used). Caller holds state_mutex_.
  Intrinsics currentIntrinsics(const convoy_msgs::SnakeState& s, std::string* refused = nullptr) const;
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
  InterfaceConfig last_config_;  // the last valid configuration: a refused change goes back to it (state_mutex_)
  boost::recursive_mutex reconfigure_mutex_;
  diagnostic_updater::Updater diagnostics_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<camera_info_manager::CameraInfoManager> info_manager_;  // only with ~camera_info_url
  ros::WallTimer url_timer_;

  mutable std::mutex state_mutex_;  // protects everything below
  std::condition_variable calibration_cv_;
  InterfaceParams params_;
  std::string base_frame_, calibration_file_, user_calibration_file_, camera_info_url_;
  bool use_tf_ = true;
  double max_state_age_s_ = 0.5;
  convoy_msgs::SnakeStateConstPtr latest_;
  std::unique_ptr<BreadcrumbSchedule> schedule_;
  bool was_lost_ = false;
  bool have_info_ = false;                    // a CameraInfo was accepted and is in use
  bool info_refused_ = false;                 // the latest CameraInfo was refused: no valid breadcrumbs
  std::string info_error_;                    // why (checkIntrinsics), with its source
  std::string info_source_;                   // "camera/camera_info" or "camera_info_url <url>"
  Intrinsics info_intrinsics_, last_info_k_;  // accepted / latest received
  unsigned last_info_w_ = 0, last_info_h_ = 0;
  bool have_last_info_ = false;
  double camera_info_wait_s_ = 1.0;      // no CameraInfo yet: wait this long (image time) before guessing
  mutable ros::Time first_state_stamp_;  // of the first snake state asking for intrinsics
  unsigned long state_count_ = 0;
  unsigned long crumbs_ = 0, valid_crumbs_ = 0;
  double last_depth_m_ = 0.0;
};

}  // namespace convoy_tracking
