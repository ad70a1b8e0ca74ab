# libFuzzer harness of convoy_control's ROS-free core (only with -DCONVOY_FUZZ=ON: ./convoy fuzz).
include(${CMAKE_CURRENT_SOURCE_DIR}/../../tools/fuzz/convoy_fuzz.cmake)
convoy_add_fuzzer(fuzz_controller SOURCES fuzz_controller.cpp LIBRARIES convoy_control_core MAX_LEN 4096)
