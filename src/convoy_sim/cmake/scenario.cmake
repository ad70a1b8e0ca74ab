# Part of convoy_sim (included by ../CMakeLists.txt): scenario parser, metrics, recorder, scenario_check.
# Owner: sim_scenario. docs/scenarios.md and docs/metrics.md describe what these do.

# --- ROS-free cores ---------------------------------------------------------------------------
add_library(convoy_sim_scenario src/scenario.cpp)
target_link_libraries(convoy_sim_scenario ${YAML_CPP_LIBRARIES})

add_library(convoy_sim_metrics src/metrics.cpp)
target_link_libraries(convoy_sim_metrics convoy_sim_scenario)

add_executable(scenario_check src/scenario_check.cpp)
target_link_libraries(scenario_check convoy_sim_scenario)

# --- recorder (roscpp wrapper around the metrics core) ----------------------------------------
add_library(convoy_sim_recorder src/recorder.cpp)
target_link_libraries(convoy_sim_recorder convoy_sim_metrics convoy_sim_scenario ${catkin_LIBRARIES})
add_dependencies(convoy_sim_recorder ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_generate_messages_cpp)

add_executable(recorder src/recorder_node.cpp)
target_link_libraries(recorder convoy_sim_recorder ${catkin_LIBRARIES})

install(TARGETS convoy_sim_scenario convoy_sim_metrics convoy_sim_recorder
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS scenario_check recorder RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# --- tests ------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # the example scenarios and the bad-file fixtures are read from the source tree
  set(_convoy_scenario_defs
    CONVOY_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
    CONVOY_SCENARIO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")

  catkin_add_gtest(test_scenario_parse test/test_scenario_parse.cpp)
  target_link_libraries(test_scenario_parse convoy_sim_scenario)
  target_compile_definitions(test_scenario_parse PRIVATE ${_convoy_scenario_defs})

  catkin_add_gtest(test_metrics_core test/test_metrics_core.cpp)
  target_link_libraries(test_metrics_core convoy_sim_metrics)

  # scenario_check's exit codes and one-line errors
  catkin_add_gtest(test_scenario_check test/test_scenario_check.cpp)
  target_compile_definitions(test_scenario_check PRIVATE ${_convoy_scenario_defs}
    SCENARIO_CHECK_EXE="$<TARGET_FILE:scenario_check>")
  add_dependencies(test_scenario_check scenario_check)

  # the recorder against fake publishers (its own master)
  add_rostest(test/test_scenario_recorder.test DEPENDENCIES recorder)

  # ./convoy scenario end to end with the simulated world and bases
  add_rostest(test/test_scenario_runner.test DEPENDENCIES recorder scenario_check)
endif()
