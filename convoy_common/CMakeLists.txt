cmake_minimum_required(VERSION 3.0.2)
project(convoy_common)
# ROS-free, header-only helpers shared by the convoy packages (std only).
find_package(catkin REQUIRED)
catkin_package(INCLUDE_DIRS include)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(validation_test test/validation_test.cpp)
  target_include_directories(validation_test PRIVATE include)
endif()
