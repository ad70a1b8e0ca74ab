# ROS wrappers, nodelets, nodes, the convoy_track CLI (included from CMakeLists.txt).
# message <-> core conversions (message headers and image_geometry, no node handle)
add_library(convoy_tracking_conversions src/interface_conversions.cpp)
target_link_libraries(convoy_tracking_conversions convoy_tracking_core ${catkin_LIBRARIES})
add_dependencies(convoy_tracking_conversions ${catkin_EXPORTED_TARGETS})

add_library(convoy_tracking_ros src/snake_tracker_ros.cpp src/interface_ros.cpp src/contour_rectifier.cpp
  src/pan_controller_ros.cpp)
target_link_libraries(convoy_tracking_ros convoy_tracking_conversions convoy_tracking_core ${catkin_LIBRARIES})
add_dependencies(convoy_tracking_ros ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

add_library(convoy_tracking_nodelets src/snake_tracker_nodelet.cpp src/interface_nodelet.cpp
  src/pan_controller_nodelet.cpp)
target_link_libraries(convoy_tracking_nodelets convoy_tracking_ros ${catkin_LIBRARIES})

add_executable(snake_tracker_node src/snake_tracker_node.cpp)
target_link_libraries(snake_tracker_node ${catkin_LIBRARIES})
add_executable(interface_node src/interface_node.cpp)
target_link_libraries(interface_node ${catkin_LIBRARIES})

install(TARGETS convoy_tracking_core convoy_tracking_conversions convoy_tracking_ros convoy_tracking_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS snake_tracker_node interface_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # test and benchmark helper, not product: its own plugin library (test/test_nodelet_plugins.xml),
  # built with the tests, not installed (so neither is its plugin file: catkin_lint is told)
  #catkin_lint: ignore uninstalled_plugin
  add_library(convoy_tracking_test_nodelets test/test_image_publisher_nodelet.cpp)
  target_link_libraries(convoy_tracking_test_nodelets convoy_tracking_core ${catkin_LIBRARIES})
  add_dependencies(convoy_tracking_test_nodelets ${catkin_EXPORTED_TARGETS})
  roslaunch_add_file_check(launch)
  add_rostest_gtest(test_zero_copy test/zero_copy.test test/test_zero_copy.cpp)
  target_link_libraries(test_zero_copy ${catkin_LIBRARIES})
  add_dependencies(test_zero_copy convoy_tracking_nodelets convoy_tracking_test_nodelets snake_tracker_node interface_node)
  find_package(nav_msgs REQUIRED)
  add_rostest_gtest(test_placeholder_camera_info test/placeholder_camera_info.test test/test_placeholder_camera_info.cpp)
  target_include_directories(test_placeholder_camera_info SYSTEM PRIVATE ${nav_msgs_INCLUDE_DIRS})
  target_link_libraries(test_placeholder_camera_info ${catkin_LIBRARIES})
  add_dependencies(test_placeholder_camera_info convoy_tracking_nodelets)
  add_rostest_gtest(test_bad_input test/bad_input.test test/test_bad_input.cpp)
  target_link_libraries(test_bad_input ${catkin_LIBRARIES})
  #catkin_lint: ignore_once missing_directory external_directory (convoy_common's test-only headers, in this workspace)
  target_include_directories(test_bad_input PRIVATE ${convoy_common_SOURCE_DIR}/test)
  add_dependencies(test_bad_input convoy_tracking_nodelets convoy_tracking_test_nodelets snake_tracker_node interface_node)
  catkin_add_gtest(test_interface_conversions test/test_interface_conversions.cpp)
  target_link_libraries(test_interface_conversions convoy_tracking_conversions)
  catkin_add_gtest(test_contour_rectifier test/test_contour_rectifier.cpp)
  target_link_libraries(test_contour_rectifier convoy_tracking_ros ${catkin_LIBRARIES})
endif()

# the offline tracker (./convoy track): ROS-free, core + OpenCV image reading
add_executable(convoy_track src/convoy_track.cpp)
target_link_libraries(convoy_track convoy_tracking_core ${OpenCV_LIBRARIES})
install(TARGETS convoy_track RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# the evaluation tool tracking_eval and the rendered-image gtest need the simulator's renderer: they
# are in convoy_eval (src/convoy_eval), so this package builds and tests without convoy_sim

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_convoy_track test/test_convoy_track.cpp)
  target_link_libraries(test_convoy_track ${OpenCV_LIBRARIES})
  target_compile_definitions(test_convoy_track PRIVATE CONVOY_TRACK_EXE="$<TARGET_FILE:convoy_track>")
  add_dependencies(test_convoy_track convoy_track)
endif()
