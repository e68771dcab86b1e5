# The planner library: the paper's algorithm (sections 2, 3, 4.1, 4.2).
# Eigen only, so another project can add_subdirectory() it and plan without MuJoCo.
cmake_minimum_required(VERSION 3.18)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(mrtsltp_planner LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB MRTSLTP_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mrtsltp_planner STATIC ${MRTSLTP_PLANNER_SOURCES})
add_library(mrtsltp::planner ALIAS mrtsltp_planner)
target_include_directories(mrtsltp_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(mrtsltp_planner PUBLIC Eigen3::Eigen)
target_compile_features(mrtsltp_planner PUBLIC cxx_std_17)
set_target_properties(mrtsltp_planner PROPERTIES POSITION_INDEPENDENT_CODE ON)
