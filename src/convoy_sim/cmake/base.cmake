# Part "base" of convoy_sim: differential-drive base (kinematics core, nodelet, node), the world
# (clock, leader driver, static tf, markers). Included by ../CMakeLists.txt.

# ROS-free core: Eigen/std only
add_library(convoy_sim_kinematics
  src/diff_drive_params.cpp
  src/diff_drive.cpp
  src/leader_driver.cpp
  src/vehicle_plant.cpp)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_base_diff_drive test/test_base_diff_drive.cpp)
  target_link_libraries(test_base_diff_drive convoy_sim_kinematics)
  catkin_add_gtest(test_base_leader_driver test/test_base_leader_driver.cpp)
  target_link_libraries(test_base_leader_driver convoy_sim_kinematics)
  catkin_add_gtest(test_vehicle_plant test/test_vehicle_plant.cpp)
  target_link_libraries(test_vehicle_plant convoy_sim_kinematics)
endif()

# ROS wrapper of the base: nodelet library + node (the node loads the nodelet)
add_library(convoy_sim_base src/base_sim_ros.cpp src/base_sim_nodelet.cpp)
target_link_libraries(convoy_sim_base convoy_sim_kinematics convoy_sim_scenario ${catkin_LIBRARIES})
add_dependencies(convoy_sim_base ${catkin_EXPORTED_TARGETS})
add_executable(base_sim src/base_sim_node.cpp)
target_link_libraries(base_sim ${catkin_LIBRARIES})

# the world: /clock, every vehicle's base, leader driver, /world/state, lock-step, static tf, markers
add_executable(world src/world_ros.cpp src/world_node.cpp)
target_link_libraries(world convoy_sim_base convoy_sim_kinematics convoy_sim_metrics convoy_sim_scenario ${catkin_LIBRARIES})
add_dependencies(world ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_generate_messages_cpp)

install(TARGETS convoy_sim_kinematics convoy_sim_base base_sim world
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  add_rostest_gtest(test_world_contract test/test_world_contract.test test/test_world_contract.cpp)
  target_link_libraries(test_world_contract convoy_sim_kinematics convoy_sim_scenario ${catkin_LIBRARIES})
  add_dependencies(test_world_contract world base_sim convoy_sim_base)
  add_rostest(test/test_world_rate1.test DEPENDENCIES test_world_contract)
  add_rostest_gtest(test_base_p2os test/test_base_p2os.test test/test_base_p2os.cpp)
  target_link_libraries(test_base_p2os ${catkin_LIBRARIES})
  add_dependencies(test_base_p2os base_sim convoy_sim_base)
  roslaunch_add_file_check(launch/world.launch USE_TEST_DEPENDENCIES)
  roslaunch_add_file_check(launch/sim_follower.launch USE_TEST_DEPENDENCIES)
endif()
