# The command-line tool: parses arguments and files, calls the libraries, maps errors to exit codes.
find_package(CLI11 REQUIRED)
file(GLOB MRTSLTP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mrtsltp ${MRTSLTP_APP_SOURCES})
target_link_libraries(mrtsltp PRIVATE mrtsltp::planner CLI11::CLI11)
if(MRTSLTP_BUILD_SIM)
  target_link_libraries(mrtsltp PRIVATE mrtsltp::report)
  target_compile_definitions(mrtsltp PRIVATE MRTSLTP_WITH_SIM=1)
endif()
