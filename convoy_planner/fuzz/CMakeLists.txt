# libFuzzer harness of convoy_planner's ROS-free core (only with -DCONVOY_FUZZ=ON: ./convoy fuzz).
include(${CMAKE_CURRENT_SOURCE_DIR}/../../tools/fuzz/convoy_fuzz.cmake)
convoy_add_fuzzer(fuzz_planner SOURCES fuzz_planner.cpp LIBRARIES convoy_planner_core MAX_LEN 4096)
