# The command line, as two executables (docs/architecture.md, "Two executables"):
#   mrtsltp      plan, path, fk, ik and check: the planner, the robot, io and the scenario loader,
#                no MuJoCo, OSMesa or LLVM, so that it starts in a few milliseconds;
#   mrtsltp-sim  run, report, merge, and check with MuJoCo: the simulation and the report.
#                `mrtsltp run|report|merge` hands its command line over to it, and so does
#                `mrtsltp check` for a model that is not the bundled robot (app/sim_handoff.hpp);
#                it is built and installed beside mrtsltp.
# Both parse arguments and files, call the libraries and map errors to exit statuses. The sources
# are listed, not globbed: each file belongs to one side, or to mrtsltp_check, which both link.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)  # ordered_json: the --json keys in a stable order
include(GNUInstallDirs)

# What both share: the exit-status mapping, the numeric options, the scenario files of a command.
add_library(mrtsltp_cli STATIC exit_status.cpp options.cpp scenario_files.cpp)
target_link_libraries(mrtsltp_cli PUBLIC mrtsltp::io CLI11::CLI11)

add_executable(mrtsltp main.cpp plan_command.cpp path_command.cpp kinematics_commands.cpp)
target_link_libraries(mrtsltp PRIVATE mrtsltp_cli mrtsltp::planner mrtsltp::robot mrtsltp::io
                      nlohmann_json::nlohmann_json)
install(TARGETS mrtsltp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(MRTSLTP_BUILD_SIM)
  # `check`: the scenario loader, without MuJoCo; each executable gives it its model check.
  add_library(mrtsltp_check STATIC check_command.cpp)
  target_link_libraries(mrtsltp_check PUBLIC mrtsltp_cli mrtsltp::scenario)

  target_sources(mrtsltp PRIVATE sim_handoff.cpp)
  target_link_libraries(mrtsltp PRIVATE mrtsltp_check)
  target_compile_definitions(mrtsltp PRIVATE MRTSLTP_WITH_SIM=1)

  add_executable(mrtsltp-sim sim_main.cpp run_command.cpp run_scenario.cpp output_folder.cpp
                 workers.cpp shard.cpp report_command.cpp merge_command.cpp baseline.cpp
                 interruption.cpp)
  target_link_libraries(mrtsltp-sim PRIVATE mrtsltp_cli mrtsltp_check mrtsltp::report mrtsltp::sim
                        mrtsltp::scenario nlohmann_json::nlohmann_json)
  add_dependencies(mrtsltp mrtsltp-sim)  # `mrtsltp run` needs its sibling
  install(TARGETS mrtsltp-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
