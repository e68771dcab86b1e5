# A program that embeds the installed planner: find_package(mrtsltp) gives mrtsltp::planner,
# which needs Eigen only. Build against an install prefix:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=/where/mrtsltp/is/installed
#   cmake --build build-embed && build-embed/embed
cmake_minimum_required(VERSION 3.18)
project(mrtsltp_embed LANGUAGES CXX)

find_package(mrtsltp 0.1 REQUIRED)

add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE mrtsltp::planner)
