cmake_minimum_required(VERSION 3.0.2)
project(convoy_tracking)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)
# A workspace built with plain `catkin_make` has no CMAKE_BUILD_TYPE, i.e. no optimisation: the
# Eigen-heavy snake then costs ~50x more (0.22 -> 11 ms per 640x480 frame through the nodelet,
# docs/tracking.md). This package is optimised unless the workspace chose a build type (the
# variable is directory-scoped: other packages are not changed).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
  message(STATUS "convoy_tracking: no CMAKE_BUILD_TYPE given: building this package as Release")
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib sensor_msgs geometry_msgs std_msgs convoy_msgs convoy_common image_geometry
  dynamic_reconfigure diagnostic_updater tf2_ros camera_info_manager roslib)
find_package(Eigen3 REQUIRED)
find_package(VISP REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
if(CONVOY_FUZZ)
  # ViSP's config appends -fopenmp; clang has no omp.h without libomp, and the core uses no OpenMP
  string(REPLACE "-fopenmp" "" CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS}")
endif()

generate_dynamic_reconfigure_options(cfg/SnakeTracker.cfg cfg/Interface.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES convoy_tracking_core convoy_tracking_ros
  CATKIN_DEPENDS roscpp nodelet sensor_msgs geometry_msgs std_msgs convoy_msgs image_geometry dynamic_reconfigure diagnostic_updater tf2_ros camera_info_manager roslib
  DEPENDS EIGEN3 VISP)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${VISP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# --- ROS-free core: snake, colour model, moments, image view, interface maths ---
add_library(convoy_tracking_core
  src/colour_model.cpp src/moments.cpp src/image_view.cpp src/image_encode.cpp src/snake_params.cpp src/snake.cpp
  src/relative_position.cpp src/breadcrumb_schedule.cpp src/pan_controller.cpp)
target_link_libraries(convoy_tracking_core ${VISP_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/ros.cmake)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_moments test/test_moments.cpp)
  target_link_libraries(test_moments convoy_tracking_core ${VISP_LIBRARIES})
  catkin_add_gtest(test_snake test/test_snake.cpp test/synthetic.cpp)
  target_link_libraries(test_snake convoy_tracking_core)
  catkin_add_gtest(test_colour_image test/test_colour_image.cpp test/synthetic.cpp)
  target_link_libraries(test_colour_image convoy_tracking_core)
  catkin_add_gtest(test_image_view test/test_image_view.cpp test/synthetic.cpp)
  target_link_libraries(test_image_view convoy_tracking_core ${OpenCV_LIBRARIES})
  catkin_add_gtest(test_relative_position test/test_relative_position.cpp)
  target_link_libraries(test_relative_position convoy_tracking_core)
  catkin_add_gtest(test_breadcrumb_schedule test/test_breadcrumb_schedule.cpp)
  target_link_libraries(test_breadcrumb_schedule convoy_tracking_core)
  catkin_add_gtest(test_pan_controller test/test_pan_controller.cpp)
  target_link_libraries(test_pan_controller convoy_tracking_core)
  # one default per parameter: the struct vs config/default.yaml and the .cfg files (docs/parameters.md)
  find_package(yaml-cpp REQUIRED)
  catkin_add_gtest(test_params_consistency test/test_params_consistency.cpp)
  #catkin_lint: ignore_once missing_directory external_directory (convoy_common's test-only headers, in this workspace)
  target_include_directories(test_params_consistency PRIVATE ${convoy_common_SOURCE_DIR}/test)
  target_compile_definitions(test_params_consistency PRIVATE CONVOY_PACKAGE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_params_consistency convoy_tracking_core ${catkin_LIBRARIES} yaml-cpp)
  add_dependencies(test_params_consistency ${PROJECT_NAME}_gencfg)
endif()

# libFuzzer harnesses of the core (fuzz/): only with -DCONVOY_FUZZ=ON and clang++ (./convoy fuzz)
option(CONVOY_FUZZ "build the libFuzzer harnesses of the ROS-free core (clang++, ./convoy fuzz)" OFF)
if(CONVOY_FUZZ)
  add_subdirectory(fuzz)
endif()
