cmake_minimum_required(VERSION 3.0.2)
project(convoy_sim)
# The package is split into parts kept in cmake/*.cmake so each part's targets live beside each other:
#   cmake/scenario.cmake  scenario parser, metrics, recorder, scenario_check
#   cmake/base.cmake      differential-drive base (kinematics core, nodelet, node), world (clock, leader)
#   cmake/camera.cmake    camera renderer core, camera nodelet / node, render_frame tool
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib std_msgs std_srvs geometry_msgs nav_msgs sensor_msgs rosgraph_msgs
  visualization_msgs tf2 tf2_ros tf2_eigen tf2_msgs tf2_geometry_msgs topic_tools convoy_msgs convoy_common message_generation)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# the world's state: every vehicle at one instant, in one message (docs/simulation.md)
add_message_files(DIRECTORY msg FILES VehicleState.msg WorldState.msg CameraPose.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES convoy_sim_scenario convoy_sim_metrics convoy_sim_kinematics convoy_sim_render convoy_sim_camera_core
  CATKIN_DEPENDS roscpp nodelet std_msgs std_srvs geometry_msgs nav_msgs sensor_msgs rosgraph_msgs visualization_msgs
                 tf2 tf2_ros topic_tools convoy_msgs convoy_common message_runtime
  DEPENDS EIGEN3 OpenCV)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
endif()
foreach(_part scenario base camera)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/${_part}.cmake)
endforeach()

# scenarios/: the example scenario files ($(find convoy_sim)/scenarios/NAME.yaml; the repository's
# top-level scenarios is a link to it, so ./convoy scenario scenarios/NAME.yaml works in the source tree)
install(DIRECTORY launch config scenarios DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins_base.xml nodelet_plugins_vehicle.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# libFuzzer harnesses of the core (fuzz/): only with -DCONVOY_FUZZ=ON and clang++ (./convoy fuzz)
option(CONVOY_FUZZ "build the libFuzzer harnesses of the ROS-free core (clang++, ./convoy fuzz)" OFF)
if(CONVOY_FUZZ)
  add_subdirectory(fuzz)
endif()
