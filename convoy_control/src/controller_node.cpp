// controller_node: loads convoy_control/ControllerNodelet in-process, so node and nodelet run one code.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "controller");
  nodelet::Loader loader;
  nodelet::M_string remappings(ros::names::getRemappings());
  nodelet::V_string my_argv(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), "convoy_control/ControllerNodelet", remappings, my_argv))
    return 1;
  ros::spin();
  return 0;
}
