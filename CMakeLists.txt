cmake_minimum_required(VERSION 3.18)
project(mrtsltp VERSION 0.1.0 LANGUAGES CXX)

# One build for the whole project. The planner library (planner/) depends on Eigen only and can be
# used alone; the simulation, report and command-line layers need MuJoCo, OSMesa and CLI11.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(MRTSLTP_BUILD_SIM "Build the MuJoCo simulation, report and full command-line tool" ON)
option(MRTSLTP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MRTSLTP_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(MRTSLTP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(MRTSLTP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(planner)
add_subdirectory(robot)
if(MRTSLTP_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(report)
endif()
add_subdirectory(app)

if(MRTSLTP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MRTSLTP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
