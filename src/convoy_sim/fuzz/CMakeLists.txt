# libFuzzer harness of convoy_sim's scenario parser (only with -DCONVOY_FUZZ=ON: ./convoy fuzz).
# Seeds: the example scenarios and the test fixtures (read only; new inputs go to the work corpus).
include(${CMAKE_CURRENT_SOURCE_DIR}/../../../tools/fuzz/convoy_fuzz.cmake)
get_filename_component(_scenarios ${CMAKE_CURRENT_SOURCE_DIR}/../../../scenarios ABSOLUTE)
convoy_add_fuzzer(fuzz_scenario SOURCES fuzz_scenario.cpp LIBRARIES convoy_sim_scenario MAX_LEN 4096
  SEEDS ${_scenarios} ${CMAKE_CURRENT_SOURCE_DIR}/../test DICT ${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict)
