cmake_minimum_required(VERSION 3.0.2)
# tools/ is package convoy_tools: the `convoy` command of an install (bin/convoy) and the Python
# tools it runs, installed together into lib/convoy_tools (they import each other from there;
# rosrun convoy_tools TOOL works too); the example fleet files into share/convoy_tools/fleets.
# The repository's ./convoy runs the same tools from this directory (docs/install.md).
project(convoy_tools)
find_package(catkin REQUIRED)
catkin_package()

install(PROGRAMS bin/convoy DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(PROGRAMS run_scenario.py plot_run.py sweep.py same_metrics.py calibrate.py fleet.py fleet_env.sh
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES trace_metrics.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES apt-packages.txt DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY fleets DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # tools/plot_run.py (convoy plot DIR) on synthetic traces
  add_rostest(test/plot_run.test)
  # convoy fleet FLEET.yaml --dry-run: the launch file it writes, and its errors
  add_rostest(test/fleet_dry_run.test)
  # convoy calibrate --noise: known-noise bags and short simulated recordings
  add_rostest(test/calibrate_noise.test)
  # tools/braking_limit.py: the closest approach braking physics allows (./convoy bench stops)
  add_rostest(test/braking_limit.test)
  # one default per parameter: no launch argument restates a config/default.yaml value (docs/parameters.md)
  add_rostest(test/param_defaults.test)
  # one C++ format: every file of the repository as clang-format-14 writes it with .clang-format
  # (./convoy format rewrites them; the failure names each file and its first differing line)
  get_filename_component(_convoy_root ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
  catkin_run_tests_target("format" "check" "format-check.xml"
    COMMAND "/usr/bin/python3 ${_convoy_root}/tools/format.py --check --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/format-check.xml")
endif()
