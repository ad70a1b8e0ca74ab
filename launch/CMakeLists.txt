cmake_minimum_required(VERSION 3.0.2)
# The package that holds the stack's shared launch files (see docs/architecture.md for why the
# top-level launch/ directory is a package: `roslaunch convoy <file>` then works from any shell).
# Its tests need no simulator; the closed-loop rostests that do are in convoy_eval (src/convoy_eval).
project(convoy)
find_package(catkin REQUIRED COMPONENTS roslaunch)
catkin_package()

file(GLOB _launch_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.launch)
install(FILES ${_launch_files} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/enable_motors.py scripts/ptz_bridge.py scripts/rviz_follower.py scripts/leader_path.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/leader_path_core.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  foreach(_f ${_launch_files})
    roslaunch_add_file_check(${_f} USE_TEST_DEPENDENCIES)
  endforeach()
  # follower.launch's arguments: every base and camera source resolves, unknown ones fail clearly
  add_rostest(test/follower_launch.test)
  # the leader's open-loop path driver: its schedule (ROS-free) and the node's commands integrated
  add_rostest(test/leader_path.test)
  # fuzz smoke run: every libFuzzer harness of the ROS-free cores, 20000 inputs each from the committed
  # seeds with a fixed seed (the same inputs every run; 60 s each at most), fails on any finding
  # (./convoy fuzz builds the harnesses in .build-fuzz with clang; docs/robustness.md)
  option(CONVOY_FUZZ_SMOKE "run the fuzz smoke test in run_tests" ON)
  if(CONVOY_FUZZ_SMOKE)
    get_filename_component(_convoy_root ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
    catkin_run_tests_target("fuzz" "smoke" "fuzz-smoke.xml"
      COMMAND "${_convoy_root}/convoy fuzz --smoke --runs 20000 --seconds 60 --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/fuzz-smoke.xml")
  endif()
endif()
