cmake_minimum_required(VERSION 3.25)
project(swarm_inspect VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SI_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SI_BUILD_TESTS "Build the test suite" ON)
option(SI_BUILD_MISSION_TESTS "Build the long mission-tier tests (ctest -L mission, -L slurm)" ON)
option(SI_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(SI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SI_ROS "Build swarm-inspect ros, CARIC's ROS 1 interface (needs scripts/install-ros-deps.sh)" OFF)
option(SI_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; libraries get ASan+UBSan+fuzzer coverage)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The CLI lands at build/bin/swarm-inspect: a stable path that scripts rely on.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(cmake/warnings.cmake)

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)
include(cmake/precompiled_headers.cmake)

add_subdirectory(src)
add_subdirectory(apps)

if(SI_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()

if(SI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(SI_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
