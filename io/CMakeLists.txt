# The planner's input and output outside the cycle: the position CSV, rows of t,q1..qN, files
# written completely or not at all, and timed commands with their measured response. Eigen only.
file(GLOB MRTSLTP_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
mrtsltp_library(io ${MRTSLTP_IO_SOURCES})
target_link_libraries(mrtsltp_io PUBLIC mrtsltp::planner)
