# libFuzzer harness of convoy_control's ROS-free core (only with -DCONVOY_FUZZ=ON: ./convoy fuzz).
if(NOT CONVOY_FUZZ_CMAKE)
  message(FATAL_ERROR "CONVOY_FUZZ=ON needs the repository's top-level CMakeLists.txt: use ./convoy fuzz")
endif()
include(${CONVOY_FUZZ_CMAKE})
convoy_add_fuzzer(fuzz_controller SOURCES fuzz_controller.cpp LIBRARIES convoy_control_core MAX_LEN 4096)
convoy_add_fuzzer(fuzz_controller_conversions SOURCES fuzz_controller_conversions.cpp LIBRARIES convoy_control_conversions convoy_control_core MAX_LEN 512)
