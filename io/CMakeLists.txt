# The planner's input and output outside the cycle: the position CSV, rows of t,q1..qN, files
# written completely or not at all, and timed commands with their measured response. Eigen only.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB MRTSLTP_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mrtsltp_io STATIC ${MRTSLTP_IO_SOURCES})
add_library(mrtsltp::io ALIAS mrtsltp_io)
target_include_directories(mrtsltp_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrtsltp_io PUBLIC mrtsltp::planner Eigen3::Eigen)
