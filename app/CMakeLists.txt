# The command-line tool: parses arguments and files, calls the libraries, maps errors to exit codes.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)  # ordered_json: the --json keys in a stable order
# The subcommands that need the simulation and the report; the others need the planner only.
set(MRTSLTP_APP_SIM_SOURCES run_command.cpp check_command.cpp report_command.cpp scenario_files.cpp
    run_scenario.cpp output_folder.cpp workers.cpp shard.cpp)
file(GLOB MRTSLTP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${MRTSLTP_APP_SIM_SOURCES})
  list(REMOVE_ITEM MRTSLTP_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
endforeach()
add_executable(mrtsltp ${MRTSLTP_APP_SOURCES})
target_link_libraries(mrtsltp PRIVATE mrtsltp::planner mrtsltp::robot mrtsltp::io CLI11::CLI11 nlohmann_json::nlohmann_json)
if(MRTSLTP_BUILD_SIM)
  target_sources(mrtsltp PRIVATE ${MRTSLTP_APP_SIM_SOURCES})
  target_link_libraries(mrtsltp PRIVATE mrtsltp::report)
  target_compile_definitions(mrtsltp PRIVATE MRTSLTP_WITH_SIM=1)
endif()
