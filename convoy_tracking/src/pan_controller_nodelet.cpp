// convoy_tracking/PanControllerNodelet: builds the wrapper (all logic in pan_controller_ros.cpp).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "convoy_tracking/pan_controller_ros.h"

namespace convoy_tracking
{
class PanControllerNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    try
    {
      pan_.reset(new PanControllerRos(getNodeHandle(), getPrivateNodeHandle()));
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("pan controller not started: %s", e.what());
    }
  }
  std::unique_ptr<PanControllerRos> pan_;
};
}  // namespace convoy_tracking
PLUGINLIB_EXPORT_CLASS(convoy_tracking::PanControllerNodelet, nodelet::Nodelet)
