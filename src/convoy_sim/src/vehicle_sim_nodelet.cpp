// Nodelet convoy_sim/VehicleSimNodelet: one simulated follower's odometry and camera, in its manager.
#include <convoy_sim/vehicle_sim_ros.h>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace convoy_sim
{
class VehicleSimNodelet : public nodelet::Nodelet
{
  // a bad parameter: FATAL naming it, and the load fails (the exception leaves onInit: roslaunch shows it)
  void onInit() override
  {
    try
    {
      vehicle_ = std::make_unique<VehicleSimRos>(getNodeHandle(), getPrivateNodeHandle());
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("vehicle_sim not started: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<VehicleSimRos> vehicle_;
};
}  // namespace convoy_sim

PLUGINLIB_EXPORT_CLASS(convoy_sim::VehicleSimNodelet, nodelet::Nodelet)
