cmake_minimum_required(VERSION 3.0.2)
project(convoy_control)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib geometry_msgs nav_msgs convoy_msgs dynamic_reconfigure diagnostic_updater)
find_package(Eigen3 REQUIRED)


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
  src/controller_params.cpp
  src/control_supervisor.cpp
  src/sliding_mode_controller.cpp
  src/closed_loop_sim.cpp)

# the kinematic closed-loop evaluation (./convoy bench control)
add_executable(convoy_control_bench src/bench_control.cpp)
target_link_libraries(convoy_control_bench convoy_control_core)

install(TARGETS convoy_control_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS convoy_control_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(sliding_mode_controller_test test/sliding_mode_controller_test.cpp)
  target_link_libraries(sliding_mode_controller_test convoy_control_core)
endif()
