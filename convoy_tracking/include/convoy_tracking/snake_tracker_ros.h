// ROS wrapper of the snake (Image -> convoy_msgs/SnakeState), shared by the nodelet and the node.
//
// Topics (relative to the vehicle namespace): sub `camera/image_raw`, `camera/camera_info` (its lens
// distortion: the moments in snake_state are those of the contour rectified through it, ContourRectifier);
// pub `snake_state`,
// `camera/image_overlay` (the input in its own encoding with the contour drawn in; only while someone
// subscribes, at most ~overlay_rate_hz), `~view_address` (std_msgs/UInt64MultiArray
// [image stamp ns, address of the pixel buffer the snake read]: a zero-copy check; only with ~publish_view_address),
// `~callback_cpu` (std_msgs/UInt64MultiArray [image stamp ns, CPU time of the image callback on its thread, ns]:
// everything the callback does for that frame except publishing this number; only with ~publish_timing).
// Threads: the image callback and the dynamic_reconfigure callback run on the nodelet manager's
// worker threads; `snake_mutex_` guards the snake and its parameters.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <diagnostic_updater/diagnostic_updater.h>
#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "convoy_tracking/SnakeTrackerConfig.h"
#include "convoy_tracking/contour_rectifier.h"
#include "convoy_tracking/image_view.h"
#include "convoy_tracking/snake.h"

namespace convoy_tracking
{
/// Wrapper-only options (the snake's own parameters are SnakeParams).
struct TrackerOptions
{
  std::vector<int> roi;                            ///< [x, y, w, h] px of the first image; empty: auto-acquire
  std::vector<double> target_rgb{ 230, 40, 140 };  ///< colour to auto-acquire, sRGB 0..255 (scenario Target::colour)
  std::vector<double> target_hsv_std{ 3.0, 0.05, 0.05 };  ///< its spread: hue deg, S, V
  bool publish_view_address = false;                      ///< test hook: publish ~view_address
  bool force_copy = false;      ///< test hook (negative control): copy every image before wrapping it
  bool publish_timing = false;  ///< benchmark hook: publish ~callback_cpu
  double overlay_rate_hz =
      10.0;  ///< most overlay images per second of image time (a debug view; each costs a frame copy)
  std::string validate() const;
};

class SnakeTrackerRos
{
public:
  SnakeTrackerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  void imageCallback(const sensor_msgs::ImageConstPtr& msg);
  /// The lens distortion to take out of the moments (runs on the same queue as imageCallback, in order:
  /// a frame's CameraInfo, published just before it, is applied first).
  void cameraInfoCallback(const sensor_msgs::CameraInfoConstPtr& msg);
  void reconfigure(SnakeTrackerConfig& config, uint32_t level);
  void publishOverlay(const sensor_msgs::Image& in, const SnakeResult& r);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber image_sub_, info_sub_;
  ros::Publisher state_pub_, overlay_pub_, address_pub_, timing_pub_;
  std::unique_ptr<dynamic_reconfigure::Server<SnakeTrackerConfig>> reconfigure_server_;
  SnakeTrackerConfig last_config_;  // the last valid configuration: a refused change goes back to it (snake_mutex_)
  boost::recursive_mutex reconfigure_mutex_;  // dynamic_reconfigure's own server lock
  diagnostic_updater::Updater diagnostics_;

  std::mutex snake_mutex_;  // protects everything below
  Snake snake_;
  SnakeParams params_;
  TrackerOptions options_;
  ImageView view_;
  bool roi_pending_ = false;
  SnakeResult last_;
  ContourRectifier rectifier_;  ///< the camera's distortion, from camera/camera_info
  bool last_zero_copy_ = false;
  std::string last_access_ = "no image yet", last_encoding_;  // ImageView::describe() of the current layout
  std::uint32_t last_step_ = 0;
  ros::Time last_overlay_stamp_;
  unsigned long frames_ = 0, lost_frames_ = 0;
  std::string last_error_;
  std::vector<double> callback_cpu_ms_;  // ring of the last kTimingWindow callbacks' thread CPU time, ms
  size_t callback_cpu_next_ = 0;
  static constexpr size_t kTimingWindow = 100;
};

}  // namespace convoy_tracking
