// Nodelet convoy_sim/BaseSimNodelet: the simulated base in the manager's namespace.
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "convoy_sim/base_sim_ros.h"

namespace convoy_sim
{
class BaseSimNodelet : public nodelet::Nodelet
{
  void onInit() override { base_ = std::make_unique<BaseSimRos>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<BaseSimRos> base_;
};
}  // namespace convoy_sim

PLUGINLIB_EXPORT_CLASS(convoy_sim::BaseSimNodelet, nodelet::Nodelet)
