cmake_minimum_required(VERSION 3.0.2)
project(convoy_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib std_msgs geometry_msgs nav_msgs visualization_msgs convoy_msgs convoy_common
  tf2 tf2_ros tf2_geometry_msgs dynamic_reconfigure diagnostic_updater)
find_package(Eigen3 REQUIRED)

generate_dynamic_reconfigure_options(cfg/Planner.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES convoy_planner_core convoy_planner_ros
  CATKIN_DEPENDS roscpp nodelet std_msgs geometry_msgs nav_msgs visualization_msgs convoy_msgs
                 tf2 tf2_ros dynamic_reconfigure diagnostic_updater
  DEPENDS EIGEN3)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# ROS-free core: Eigen + std only
add_library(convoy_planner_core
  src/planner_params.cpp src/cubic_path.cpp src/breadcrumb_buffer.cpp src/path_planner.cpp src/leader_track.cpp src/spacing_policy.cpp
  src/crumb_intake.cpp)

# message <-> core conversions (message headers, tf2's yaw; no node handle)
add_library(convoy_planner_conversions src/planner_conversions.cpp)
add_dependencies(convoy_planner_conversions ${catkin_EXPORTED_TARGETS})
target_link_libraries(convoy_planner_conversions ${catkin_LIBRARIES})

# ROS wrapper (one code for the nodelet and the node)
add_library(convoy_planner_ros src/planner_ros.cpp)
target_link_libraries(convoy_planner_ros convoy_planner_conversions convoy_planner_core ${catkin_LIBRARIES})
add_dependencies(convoy_planner_ros ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

add_library(convoy_planner_nodelet src/planner_nodelet.cpp)
target_link_libraries(convoy_planner_nodelet convoy_planner_ros ${catkin_LIBRARIES})

add_executable(convoy_planner_node src/planner_node.cpp)
target_link_libraries(convoy_planner_node ${catkin_LIBRARIES})

# benchmark (core only): ./convoy bench planner
add_executable(planner_bench tools/planner_bench.cpp)
target_link_libraries(planner_bench convoy_planner_core)

install(TARGETS convoy_planner_core convoy_planner_conversions convoy_planner_ros convoy_planner_nodelet convoy_planner_node planner_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(cubic_path_test test/cubic_path_test.cpp)
  target_link_libraries(cubic_path_test convoy_planner_core)
  catkin_add_gtest(breadcrumb_buffer_test test/breadcrumb_buffer_test.cpp)
  target_link_libraries(breadcrumb_buffer_test convoy_planner_core)
  catkin_add_gtest(path_planner_test test/path_planner_test.cpp)
  target_link_libraries(path_planner_test convoy_planner_core)
  catkin_add_gtest(spacing_policy_test test/spacing_policy_test.cpp)
  target_link_libraries(spacing_policy_test convoy_planner_core)
  catkin_add_gtest(leader_track_test test/leader_track_test.cpp)
  target_link_libraries(leader_track_test convoy_planner_core)
  # one default per parameter: the struct vs config/default.yaml and cfg/Planner.cfg (docs/parameters.md)
  find_package(yaml-cpp REQUIRED)
  catkin_add_gtest(planner_params_test test/params_consistency_test.cpp)
  #catkin_lint: ignore_once missing_directory external_directory (convoy_common's test-only headers, in this workspace)
  target_include_directories(planner_params_test PRIVATE ${convoy_common_SOURCE_DIR}/test)
  target_compile_definitions(planner_params_test PRIVATE CONVOY_PACKAGE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(planner_params_test convoy_planner_core ${catkin_LIBRARIES} yaml-cpp)
  add_dependencies(planner_params_test ${PROJECT_NAME}_gencfg)
  catkin_add_gtest(planner_conversions_test test/planner_conversions_test.cpp)
  target_link_libraries(planner_conversions_test convoy_planner_conversions convoy_planner_core)

  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/planner.launch manager:=manager)
  roslaunch_add_file_check(test/planner_ros.test)
  add_rostest_gtest(planner_ros_test test/planner_ros.test test/planner_ros_test.cpp)
  target_link_libraries(planner_ros_test ${catkin_LIBRARIES})
  #catkin_lint: ignore_once missing_directory external_directory (convoy_common's test-only headers, in this workspace)
  target_include_directories(planner_ros_test PRIVATE ${convoy_common_SOURCE_DIR}/test)
  add_dependencies(planner_ros_test ${catkin_EXPORTED_TARGETS})
endif()

# libFuzzer harnesses of the core (fuzz/): only with -DCONVOY_FUZZ=ON and clang++ (./convoy fuzz)
option(CONVOY_FUZZ "build the libFuzzer harnesses of the ROS-free core (clang++, ./convoy fuzz)" OFF)
if(CONVOY_FUZZ)
  add_subdirectory(fuzz)
endif()
