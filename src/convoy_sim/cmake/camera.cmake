# Camera part of convoy_sim, included by the package CMakeLists.txt.
#   convoy_sim_render          ROS-free renderer core (Eigen): pinhole camera, scene, renderer (and the reference
#                              renderer it is checked against), camera geometry
#   convoy_sim_camera          scenario -> camera setup, vehicle_sim params and ROS wrapper (odometry + camera)
#   convoy_sim_vehicle_nodelet nodelet convoy_sim/VehicleSimNodelet;  vehicle_sim node (loads the nodelet)
#   render_frame               CLI: one frame of a scenario to PNG, and the render benchmark (--bench N)

add_library(convoy_sim_render
  src/render_camera.cpp
  src/render_scene.cpp
  src/frame_arguments.cpp
  src/plate_ground_truth.cpp
  src/pixel_coverage.cpp
  src/counter_noise.cpp
  src/room_rasterizer.cpp
  src/box_rasterizer.cpp
  src/plate_rasterizer.cpp
  src/sensor_output.cpp
  src/image_filters.cpp
  src/jpeg_round_trip.cpp
  src/renderer.cpp
  src/reference_renderer.cpp
  src/plate_shot.cpp
  src/camera_model.cpp
  src/pan_joint.cpp)
target_compile_options(convoy_sim_render PRIVATE -O3)
find_package(JPEG REQUIRED)  # the optional compression artefacts (docs/sensing.md)
target_include_directories(convoy_sim_render SYSTEM PRIVATE ${JPEG_INCLUDE_DIRS})
target_link_libraries(convoy_sim_render ${JPEG_LIBRARIES})

# ROS-free: the scenario's camera and the camera device with its imperfections (docs/sensing.md)
add_library(convoy_sim_camera_core
  src/camera_scenario.cpp
  src/sim_camera.cpp)
target_link_libraries(convoy_sim_camera_core convoy_sim_render convoy_sim_scenario)
target_compile_options(convoy_sim_camera_core PRIVATE -O3)

add_library(convoy_sim_camera
  src/vehicle_sim_params.cpp
  src/vehicle_sim_ros.cpp)
target_link_libraries(convoy_sim_camera convoy_sim_camera_core convoy_sim_render convoy_sim_scenario ${catkin_LIBRARIES})
add_dependencies(convoy_sim_camera ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_generate_messages_cpp)

add_library(convoy_sim_vehicle_nodelet src/vehicle_sim_nodelet.cpp)
target_link_libraries(convoy_sim_vehicle_nodelet convoy_sim_camera ${catkin_LIBRARIES})

add_executable(vehicle_sim src/vehicle_sim_node.cpp)
target_link_libraries(vehicle_sim ${catkin_LIBRARIES})

add_executable(render_frame src/render_frame.cpp src/render_bench.cpp src/sensing_bench.cpp)
target_link_libraries(render_frame convoy_sim_camera_core convoy_sim_render convoy_sim_scenario ${OpenCV_LIBRARIES})

install(TARGETS convoy_sim_camera_core convoy_sim_camera convoy_sim_vehicle_nodelet vehicle_sim render_frame
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS convoy_sim_render
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_render_projection test/test_render_projection.cpp)
  target_link_libraries(test_render_projection convoy_sim_render)
  catkin_add_gtest(test_render_image test/test_render_image.cpp)
  target_link_libraries(test_render_image convoy_sim_render)
  catkin_add_gtest(test_render_reference test/test_render_reference.cpp)
  target_link_libraries(test_render_reference convoy_sim_render)
  catkin_add_gtest(test_camera_model test/test_camera_model.cpp)
  target_link_libraries(test_camera_model convoy_sim_render)
  catkin_add_gtest(test_pan_joint test/test_pan_joint.cpp)
  target_link_libraries(test_pan_joint convoy_sim_render)
  catkin_add_gtest(test_image_filters test/test_image_filters.cpp)
  target_link_libraries(test_image_filters convoy_sim_render)
  catkin_add_gtest(test_camera_scenario test/test_camera_scenario.cpp)
  target_link_libraries(test_camera_scenario convoy_sim_camera convoy_sim_camera_core convoy_sim_render convoy_sim_scenario)
  catkin_add_gtest(test_sim_camera test/test_sim_camera.cpp)
  target_link_libraries(test_sim_camera convoy_sim_camera_core convoy_sim_render convoy_sim_metrics convoy_sim_scenario)
  add_rostest_gtest(test_camera_sim_rostest test/test_camera_sim.test test/test_camera_sim_rostest.cpp)
  target_link_libraries(test_camera_sim_rostest ${catkin_LIBRARIES})
  add_dependencies(test_camera_sim_rostest ${PROJECT_NAME}_generate_messages_cpp convoy_sim_vehicle_nodelet vehicle_sim)
  add_rostest(test/test_camera_sim_node.test DEPENDENCIES test_camera_sim_rostest)
  add_rostest(test/test_camera_world.test DEPENDENCIES test_camera_sim_rostest)
endif()
