cmake_minimum_required(VERSION 3.22)
# C is required: PCL's config pulls VTK, whose VTK::mpi target needs MPI's C component.
project(regolith VERSION 0.1.0 LANGUAGES C CXX)

option(REGOLITH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(REGOLITH_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on every regolith target (tools/sanitize builds
# it in build-asan/ and runs the parsers' and SLAM libraries' unit tests and a --quick scenario).
option(REGOLITH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets of the input readers (tests/fuzz; clang only): every regolith target gets
# coverage instrumentation, -fsanitize=fuzzer-no-link. tools/fuzz builds it in build-fuzz/.
option(REGOLITH_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(REGOLITH_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "REGOLITH_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/RegolithDefaults.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d video)
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search filters features keypoints registration recognition io)
find_package(Ceres REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
include(cmake/Ros1Bag.cmake)  # target regolith_ros1_bag: Debian's librosbag-dev and ROS message headers

# Dependency order (DESIGN.md §2): terrain -> sim -> scenarios -> tools; slam -> scenarios -> tools.
add_subdirectory(terrain)
add_subdirectory(sim)
add_subdirectory(slam)
add_subdirectory(scenarios)
add_subdirectory(tools)

if(REGOLITH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(REGOLITH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
