# Part "base" of convoy_sim: differential-drive base (kinematics core, nodelet, node), the world
# (clock, leader driver, static tf, markers). Included by ../CMakeLists.txt.

# ROS-free core: Eigen/std only
add_library(convoy_sim_kinematics
  src/diff_drive_params.cpp
  src/diff_drive.cpp
  src/leader_driver.cpp)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_base_diff_drive test/test_base_diff_drive.cpp)
  target_link_libraries(test_base_diff_drive convoy_sim_kinematics)
  catkin_add_gtest(test_base_leader_driver test/test_base_leader_driver.cpp)
  target_link_libraries(test_base_leader_driver convoy_sim_kinematics)
endif()
