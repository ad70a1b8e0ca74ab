// Nodelet convoy_sim/BaseSimNodelet: the simulated base in the manager's namespace.
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "convoy_sim/base_sim_ros.h"

namespace convoy_sim
{
class BaseSimNodelet : public nodelet::Nodelet
{
  // a bad parameter: FATAL naming it, and the load fails (the exception leaves onInit: roslaunch shows it)
  void onInit() override
  {
    try
    {
      base_ = std::make_unique<BaseSimRos>(getNodeHandle(), getPrivateNodeHandle());
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("base_sim not started: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<BaseSimRos> base_;
};
}  // namespace convoy_sim

PLUGINLIB_EXPORT_CLASS(convoy_sim::BaseSimNodelet, nodelet::Nodelet)
