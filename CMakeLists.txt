cmake_minimum_required(VERSION 3.18)
project(mrtsltp VERSION 0.1.0 LANGUAGES CXX)

# One build for the whole project. The planner library (planner/) depends on Eigen only and is the
# installed package (find_package(mrtsltp) gives mrtsltp::planner); robot/ and io/ need Eigen only
# too; the simulation and the report need MuJoCo 2.2, OSMesa, libpng and yaml-cpp, the
# command-line tool CLI11 and nlohmann-json. With MRTSLTP_BUILD_SIM=OFF none of the simulation's
# dependencies is looked for, and the light command-line tool (plan, fk, ik, path) is built when
# CLI11 and nlohmann-json are there.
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
option(MRTSLTP_WERROR "Treat compiler warnings as errors (CI turns it on)" OFF)
option(MRTSLTP_FUZZ "Build the libFuzzer targets (tests/fuzz) with clang, ASan and UBSan" OFF)

if(MRTSLTP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# The fuzz build (docs/fuzzing.md, scripts/fuzz.sh): every object instrumented for libFuzzer's
# coverage and checked by AddressSanitizer (leaks included) and UndefinedBehaviorSanitizer, which
# aborts on its first report so that the fuzzer counts it as a crash. Clang only.
if(MRTSLTP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MRTSLTP_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
if(MRTSLTP_WERROR)
  add_compile_options(-Werror)
endif()

# mrtsltp_library(NAME SOURCE...): the static library mrtsltp_NAME with its alias mrtsltp::NAME and
# its public headers in the calling folder's include/ (the planner, which is also installed,
# declares its own in planner/).
function(mrtsltp_library name)
  add_library(mrtsltp_${name} STATIC ${ARGN})
  add_library(mrtsltp::${name} ALIAS mrtsltp_${name})
  target_include_directories(mrtsltp_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_features(mrtsltp_${name} PUBLIC cxx_std_17)
endfunction()

add_subdirectory(planner)
add_subdirectory(robot)
add_subdirectory(io)
if(MRTSLTP_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(report)
endif()
if(MRTSLTP_BUILD_SIM)
  add_subdirectory(app)
else()
  find_package(CLI11 QUIET)
  find_package(nlohmann_json 3.9 QUIET)
  if(CLI11_FOUND AND nlohmann_json_FOUND)
    add_subdirectory(app)
  else()
    message(STATUS "mrtsltp: CLI11 or nlohmann-json not found: the command-line tool is not built")
  endif()
endif()

if(MRTSLTP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MRTSLTP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MRTSLTP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The package: the planner's public headers and static library, its CMake config with exported
# targets, and a pkg-config file. Only the planner is installed.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(mrtsltp_planner PROPERTIES EXPORT_NAME planner)
install(TARGETS mrtsltp_planner EXPORT mrtsltpTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY planner/include/mrtsltp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(MRTSLTP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mrtsltp)
install(EXPORT mrtsltpTargets NAMESPACE mrtsltp:: DESTINATION ${MRTSLTP_CMAKE_DIR})
configure_package_config_file(cmake/mrtsltpConfig.cmake.in ${CMAKE_BINARY_DIR}/mrtsltpConfig.cmake
                              INSTALL_DESTINATION ${MRTSLTP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/mrtsltpConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/mrtsltpConfig.cmake ${CMAKE_BINARY_DIR}/mrtsltpConfigVersion.cmake
        DESTINATION ${MRTSLTP_CMAKE_DIR})
# The .pc file finds its prefix from where it is, so `cmake --install --prefix P` works anywhere.
file(RELATIVE_PATH MRTSLTP_PC_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(cmake/mrtsltp-planner.pc.in ${CMAKE_BINARY_DIR}/mrtsltp-planner.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/mrtsltp-planner.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
