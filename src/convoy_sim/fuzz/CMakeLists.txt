# libFuzzer harness of convoy_sim's scenario parser (only with -DCONVOY_FUZZ=ON: ./convoy fuzz).
# Seeds: the example scenarios and the test fixtures (read only; new inputs go to the work corpus).
if(NOT CONVOY_FUZZ_CMAKE)
  message(FATAL_ERROR "CONVOY_FUZZ=ON needs the repository's top-level CMakeLists.txt: use ./convoy fuzz")
endif()
include(${CONVOY_FUZZ_CMAKE})
get_filename_component(_scenarios ${CMAKE_CURRENT_SOURCE_DIR}/../scenarios ABSOLUTE)
convoy_add_fuzzer(fuzz_scenario SOURCES fuzz_scenario.cpp LIBRARIES convoy_sim_scenario MAX_LEN 4096
  SEEDS ${_scenarios} ${CMAKE_CURRENT_SOURCE_DIR}/../test DICT ${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict)
