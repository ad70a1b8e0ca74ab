cmake_minimum_required(VERSION 3.0.2)
project(convoy_eval)
# Evaluation of the stack in the simulated world. It holds what needs both the product and the
# simulator, so that the product packages (convoy_msgs, convoy_common, convoy_tracking,
# convoy_planner, convoy_control, convoy) build and test without convoy_sim:
#   tracking_eval      the snake tracker on rendered images (./convoy bench tracking*, depth-study, sensing)
#   test_rendered      gtest of the tracker on rendered images
#   test/*.test        closed-loop rostests (thesis Ch. 6), convoy, lock-step, replay, fleet
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)
# like convoy_tracking: the Eigen-heavy snake is ~50x slower unoptimised (benchmarks run here)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS convoy_tracking convoy_sim)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(VISP REQUIRED)
catkin_package(CATKIN_DEPENDS convoy_tracking convoy_sim)

include_directories(tools)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${VISP_INCLUDE_DIRS})

add_library(convoy_eval_common tools/eval_common.cpp)
target_link_libraries(convoy_eval_common ${catkin_LIBRARIES} ${VISP_LIBRARIES})
add_executable(tracking_eval tools/tracking_eval.cpp tools/sensing_eval.cpp)
target_link_libraries(tracking_eval convoy_eval_common ${OpenCV_LIBRARIES} ${VISP_LIBRARIES})

install(TARGETS convoy_eval_common tracking_eval
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  catkin_add_gtest(test_rendered test/test_rendered.cpp)
  target_link_libraries(test_rendered convoy_eval_common)

  roslaunch_add_file_check(launch/replay_metrics.launch USE_TEST_DEPENDENCIES bag:=run.bag scenario:=scenario.yaml out_dir:=out)
  # the 0.8 m half circle at 1 m follow distance with the pan unit (no loss, deviation)
  add_rostest(test/half_circle_pan.test)
  # closed-loop scenarios of thesis Ch. 6, one .test per scenario over test/closed_loop.launch, each
  # with the clean camera and with the thesis_hardware one (issue 12: thresholds per camera in the .test)
  foreach(_realism clean thesis_hardware)
    add_rostest(test/fixed_target.test ARGS realism:=${_realism})
    add_rostest(test/circle_slow.test ARGS realism:=${_realism})
    add_rostest(test/circle_fast.test ARGS realism:=${_realism})
  endforeach()
  add_rostest(test/lost_lane_change.test)
  add_rostest(test/lost_turn_0p6.test)
  # bag record (with images) and replay of the pipeline on it
  add_rostest(test/replay.test)
  # a convoy of three: the second follower tracks the first (both cameras)
  add_rostest(test/convoy.test ARGS realism:=clean)
  add_rostest(test/convoy.test ARGS realism:=thesis_hardware)
  # convoys of five (issue 10): the urban corner (identity with other plates in view, leader path,
  # contacts) and stop-and-go (contacts, string stability), every follower checked
  add_rostest(test/convoy_5.test)
  add_rostest(test/convoy_5_stop_go.test)
  add_rostest(test/convoy_5_stop_go_headway.test)
  # faults injected into a running closed loop (issue 14): camera silent, absurd desired states, old
  # odometry, invalid reconfigures; each stops or brakes within its timeout and the follower resumes
  add_rostest(test/faults.test)
  # lock-step: the same run twice is the same run (also beside busy loops); a silent stage is named
  add_rostest(test/lockstep.test)
  # convoy fleet: a simulated fleet of three on machines addressed as localhost
  add_rostest(test/fleet.test)
endif()
