# libFuzzer harnesses of the ROS-free cores (docs/robustness.md). Included by a package's
# fuzz/CMakeLists.txt, which a package adds only with -DCONVOY_FUZZ=ON: the normal build never
# sees any of this. `./convoy fuzz` configures such a build (clang++, its own build dir
# .build-fuzz) and builds only the target convoy_fuzzers: the harnesses and the core libraries
# they link, never the ROS wrappers.
#
# The whole fuzz build is compiled with coverage and the sanitizers (CMAKE_CXX_FLAGS, set by
# ./convoy fuzz): -fsanitize=fuzzer-no-link,address,undefined; each harness links -fsanitize=fuzzer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CONVOY_FUZZ=ON needs clang++ (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}. Use ./convoy fuzz.")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(FATAL_ERROR "CONVOY_FUZZ=ON: CMAKE_CXX_FLAGS must instrument the cores (-fsanitize=fuzzer-no-link,address,undefined). Use ./convoy fuzz.")
endif()

set(CONVOY_FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})
# every harness and a description file <name>.fuzz (seed corpus, dictionary) land here
if(NOT CONVOY_FUZZ_BIN_DIR)
  set(CONVOY_FUZZ_BIN_DIR ${CMAKE_BINARY_DIR}/fuzz)
endif()
if(NOT TARGET convoy_fuzzers)
  add_custom_target(convoy_fuzzers)
endif()

# convoy_add_fuzzer(NAME SOURCES a.cpp ... LIBRARIES lib ... [SEEDS dir ...] [DICT file] [MAX_LEN n])
function(convoy_add_fuzzer name)
  cmake_parse_arguments(F "" "DICT;MAX_LEN" "SOURCES;LIBRARIES;SEEDS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${CONVOY_FUZZ_DIR})
  target_link_libraries(${name} ${F_LIBRARIES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CONVOY_FUZZ_BIN_DIR})
  add_dependencies(convoy_fuzzers ${name})
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 4096)
  endif()
  string(REPLACE ";" " " _seeds "${F_SEEDS}")
  file(WRITE ${CONVOY_FUZZ_BIN_DIR}/${name}.fuzz
       "# written by tools/fuzz/convoy_fuzz.cmake: read by tools/fuzz/run_fuzzers.py\n"
       "seeds=${_seeds}\ndict=${F_DICT}\nmax_len=${F_MAX_LEN}\n")
endfunction()
