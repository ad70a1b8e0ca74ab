# libFuzzer harnesses of convoy_tracking's ROS-free core (only with -DCONVOY_FUZZ=ON: ./convoy fuzz).
include(${CMAKE_CURRENT_SOURCE_DIR}/../../tools/fuzz/convoy_fuzz.cmake)
convoy_add_fuzzer(fuzz_snake SOURCES fuzz_snake.cpp LIBRARIES convoy_tracking_core MAX_LEN 8192)
convoy_add_fuzzer(fuzz_colour_model SOURCES fuzz_colour_model.cpp LIBRARIES convoy_tracking_core MAX_LEN 4096)
convoy_add_fuzzer(fuzz_moments SOURCES fuzz_moments.cpp LIBRARIES convoy_tracking_core MAX_LEN 4096)
convoy_add_fuzzer(fuzz_relative_position SOURCES fuzz_relative_position.cpp LIBRARIES convoy_tracking_core MAX_LEN 1024)
convoy_add_fuzzer(fuzz_image_view SOURCES fuzz_image_view.cpp LIBRARIES convoy_tracking_core MAX_LEN 8192)
