// Nodelet convoy_sim/CameraSimNodelet: the simulated camera of one follower, in the manager's namespace.
#include <convoy_sim/camera_sim_ros.h>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace convoy_sim
{
class CameraSimNodelet : public nodelet::Nodelet
{
  void onInit() override { camera_ = std::make_unique<CameraSimRos>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<CameraSimRos> camera_;
};
}  // namespace convoy_sim

PLUGINLIB_EXPORT_CLASS(convoy_sim::CameraSimNodelet, nodelet::Nodelet)
