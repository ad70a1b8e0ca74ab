cmake_minimum_required(VERSION 3.0.2)
# The package that holds the stack's shared launch files (see docs/architecture.md for why the
# top-level launch/ directory is a package: `roslaunch convoy <file>` then works from any shell).
project(convoy)
find_package(catkin REQUIRED COMPONENTS roslaunch)
catkin_package()

file(GLOB _launch_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.launch)
install(FILES ${_launch_files} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/enable_motors.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  foreach(_f ${_launch_files})
    roslaunch_add_file_check(${_f} USE_TEST_DEPENDENCIES)
  endforeach()
  # closed-loop scenarios of thesis Ch. 6, one .test per scenario over test/closed_loop.launch
  add_rostest(test/fixed_target.test)
  add_rostest(test/circle_slow.test)
  add_rostest(test/circle_fast.test)
  # bag record (with images) and replay of the pipeline on it
  add_rostest(test/replay.test)
  # a convoy of three: the second follower tracks the first
  add_rostest(test/convoy.test)
  # fuzz smoke run: every libFuzzer harness of the ROS-free cores, 60 s in all, fixed seed, fails on
  # any finding (./convoy fuzz builds the harnesses in .build-fuzz with clang; docs/robustness.md)
  option(CONVOY_FUZZ_SMOKE "run the 60 s fuzz smoke test in run_tests" ON)
  if(CONVOY_FUZZ_SMOKE)
    get_filename_component(_convoy_root ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
    catkin_run_tests_target("fuzz" "smoke" "fuzz-smoke.xml"
      COMMAND "${_convoy_root}/convoy fuzz --smoke --total-seconds 60 --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/fuzz-smoke.xml")
  endif()
  # lock-step: the same run twice is the same run (also beside busy loops); a silent stage is named
  add_rostest(test/lockstep.test)
endif()
