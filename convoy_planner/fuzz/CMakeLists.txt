# libFuzzer harness of convoy_planner's ROS-free core (only with -DCONVOY_FUZZ=ON: ./convoy fuzz).
if(NOT CONVOY_FUZZ_CMAKE)
  message(FATAL_ERROR "CONVOY_FUZZ=ON needs the repository's top-level CMakeLists.txt: use ./convoy fuzz")
endif()
include(${CONVOY_FUZZ_CMAKE})
convoy_add_fuzzer(fuzz_planner SOURCES fuzz_planner.cpp LIBRARIES convoy_planner_core MAX_LEN 4096)
convoy_add_fuzzer(fuzz_planner_conversions SOURCES fuzz_planner_conversions.cpp LIBRARIES convoy_planner_conversions convoy_planner_core MAX_LEN 512)
