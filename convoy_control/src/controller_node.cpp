// controller_node: loads convoy_control/ControllerNodelet in-process, so node and nodelet run one code.
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <exception>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "controller");
  nodelet::Loader loader;
  nodelet::M_string remappings(ros::names::getRemappings());
  nodelet::V_string my_argv(argv + 1, argv + argc);
  try
  {
    if (!loader.load(ros::this_node::getName(), "convoy_control/ControllerNodelet", remappings, my_argv))
      return 1;
  }
  catch (const std::exception& e)
  {
    // the nodelet logged FATAL naming the parameter; the node exits non-zero
    ROS_FATAL_STREAM(ros::this_node::getName() << ": not started: " << e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
