cmake_minimum_required(VERSION 3.25)
project(hdmm VERSION 0.1.0 LANGUAGES CXX)

option(HDMM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HDMM_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(HDMM_BUILD_APP "Build the hdmm command-line tool" ON)
option(HDMM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
option(HDMM_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

include(cmake/HdmmWarnings.cmake)

add_subdirectory(src)
if(HDMM_BUILD_APP)
  add_subdirectory(app)
endif()
if(HDMM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HDMM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HDMM_FUZZ)
  add_subdirectory(fuzz)
endif()

include(cmake/HdmmInstall.cmake)
