cmake_minimum_required(VERSION 3.0.2)
project(convoy_common)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)
# ROS-free, header-only helpers shared by the convoy packages: std, Eigen and the header-only
# `angles` library (no ROS library is linked).
find_package(catkin REQUIRED COMPONENTS angles)
find_package(Eigen3 REQUIRED)
catkin_package(INCLUDE_DIRS include CATKIN_DEPENDS angles DEPENDS EIGEN3)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  include_directories(include)
  include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})
  catkin_add_gtest(convoy_common_test test/convoy_common_test.cpp)
  catkin_add_gtest(validation_test test/validation_test.cpp)
endif()
