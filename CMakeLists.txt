# Toplevel CMakeLists.txt of the convoy catkin source space.
# The repository root *is* a catkin source space (`./convoy setup` builds it into .build/),
# and every package also builds when the repository is cloned into an existing workspace's
# src/ (catkin then uses that workspace's own toplevel file and ignores this one).
# This file only locates catkin's toplevel.cmake, wherever the distribution installed it
# (Debian: /usr/share/catkin, ROS binary packages: /opt/ros/<distro>/share/catkin).
cmake_minimum_required(VERSION 3.0.2)
set(_convoy_catkin_toplevel "")
set(_convoy_prefixes $ENV{CMAKE_PREFIX_PATH})
string(REPLACE ":" ";" _convoy_prefixes "${_convoy_prefixes}")
file(GLOB _convoy_opt_ros /opt/ros/*)
foreach(_prefix ${_convoy_prefixes} /usr ${_convoy_opt_ros})
  if(EXISTS "${_prefix}/share/catkin/cmake/toplevel.cmake")
    set(_convoy_catkin_toplevel "${_prefix}/share/catkin/cmake/toplevel.cmake")
    break()
  endif()
endforeach()
if(NOT _convoy_catkin_toplevel)
  message(FATAL_ERROR "catkin's toplevel.cmake not found: install Debian's 'catkin' package (./convoy setup does).")
endif()
# CONVOY_FUZZ=ON (./convoy fuzz): the harness helper every package's fuzz/ includes (tools/ is no part
# of those packages, so they take its path from here rather than through ../..)
set(CONVOY_FUZZ_CMAKE "${CMAKE_CURRENT_LIST_DIR}/tools/fuzz/convoy_fuzz.cmake")
include("${_convoy_catkin_toplevel}")
