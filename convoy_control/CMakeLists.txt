cmake_minimum_required(VERSION 3.0.2)
project(convoy_control)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib geometry_msgs nav_msgs convoy_msgs convoy_common dynamic_reconfigure diagnostic_updater)
find_package(Eigen3 REQUIRED)

generate_dynamic_reconfigure_options(cfg/Controller.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES convoy_control_core
  CATKIN_DEPENDS roscpp nodelet geometry_msgs nav_msgs convoy_msgs dynamic_reconfigure diagnostic_updater
  DEPENDS EIGEN3)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free core: Eigen + std only
add_library(convoy_control_core
  src/diff_drive_kinematics.cpp
  src/tustin_low_pass.cpp
  src/command_limiter.cpp
  src/braking_governor.cpp
  src/controller_params.cpp
  src/control_supervisor.cpp
  src/input_plausibility.cpp
  src/sliding_mode_controller.cpp)

# evaluation, not product: the kinematic closed loop (ROS-free) and its scenarios, for
# ./convoy bench control and the closed-loop gtests
add_library(convoy_control_closed_loop src/closed_loop_sim.cpp)
target_link_libraries(convoy_control_closed_loop convoy_control_core)
add_executable(convoy_control_bench src/bench_control.cpp)
target_link_libraries(convoy_control_bench convoy_control_closed_loop convoy_control_core)

# message <-> core conversions (message headers, no node handle)
add_library(convoy_control_conversions src/controller_conversions.cpp)
add_dependencies(convoy_control_conversions ${catkin_EXPORTED_TARGETS})
target_link_libraries(convoy_control_conversions convoy_control_core ${catkin_LIBRARIES})

# ROS wrapper, nodelet, node
add_library(convoy_control_nodelet src/controller_ros.cpp src/controller_nodelet.cpp)
add_dependencies(convoy_control_nodelet ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})
target_link_libraries(convoy_control_nodelet convoy_control_conversions convoy_control_core ${catkin_LIBRARIES})

add_executable(controller_node src/controller_node.cpp)
target_link_libraries(controller_node ${catkin_LIBRARIES})

install(TARGETS convoy_control_core convoy_control_conversions convoy_control_closed_loop convoy_control_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS controller_node convoy_control_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  catkin_add_gtest(sliding_mode_controller_test test/sliding_mode_controller_test.cpp)
  target_link_libraries(sliding_mode_controller_test convoy_control_closed_loop convoy_control_core)
  catkin_add_gtest(braking_governor_test test/braking_governor_test.cpp)
  target_link_libraries(braking_governor_test convoy_control_core)
  catkin_add_gtest(input_plausibility_test test/input_plausibility_test.cpp)
  target_link_libraries(input_plausibility_test convoy_control_core)
  # one default per parameter: the struct vs config/default.yaml and cfg/Controller.cfg (docs/parameters.md)
  find_package(yaml-cpp REQUIRED)
  catkin_add_gtest(controller_params_test test/params_consistency_test.cpp)
  #catkin_lint: ignore_once missing_directory external_directory (convoy_common's test-only headers, in this workspace)
  target_include_directories(controller_params_test PRIVATE ${convoy_common_SOURCE_DIR}/test)
  target_compile_definitions(controller_params_test PRIVATE CONVOY_PACKAGE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(controller_params_test convoy_control_core ${catkin_LIBRARIES} yaml-cpp)
  add_dependencies(controller_params_test ${PROJECT_NAME}_gencfg)
  catkin_add_gtest(controller_conversions_test test/controller_conversions_test.cpp)
  target_link_libraries(controller_conversions_test convoy_control_conversions)
  roslaunch_add_file_check(launch/control.launch USE_TEST_DEPENDENCIES)
  add_rostest_gtest(controller_ros_test test/controller_ros.test test/controller_ros_test.cpp)
  target_link_libraries(controller_ros_test ${catkin_LIBRARIES})
  #catkin_lint: ignore_once missing_directory external_directory (convoy_common's test-only headers, in this workspace)
  target_include_directories(controller_ros_test PRIVATE ${convoy_common_SOURCE_DIR}/test)
  add_dependencies(controller_ros_test convoy_control_nodelet controller_node)
  add_rostest(test/controller_ros_node.test DEPENDENCIES controller_ros_test)
endif()

# libFuzzer harnesses of the core (fuzz/): only with -DCONVOY_FUZZ=ON and clang++ (./convoy fuzz)
option(CONVOY_FUZZ "build the libFuzzer harnesses of the ROS-free core (clang++, ./convoy fuzz)" OFF)
if(CONVOY_FUZZ)
  add_subdirectory(fuzz)
endif()
