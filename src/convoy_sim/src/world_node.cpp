// Node world: sim clock, leader driver, static frames and markers of a scenario.
#include <ros/ros.h>

#include "convoy_sim/world_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "world");
  ros::NodeHandle nh, pnh("~");
  try
  {
    convoy_sim::WorldRos world(nh, pnh);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    const int rc = world.run();
    ros::shutdown();
    return rc;
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("world: " << e.what());
    return 1;
  }
  return 0;
}
