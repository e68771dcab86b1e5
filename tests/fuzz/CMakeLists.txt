# The libFuzzer targets (docs/fuzzing.md), built only with -DMRTSLTP_FUZZ=ON by clang, every object
# with the sanitizers of the top-level CMakeLists.txt; scripts/fuzz.sh builds and runs them.
# Each links libFuzzer's main (-fsanitize=fuzzer) and only the libraries it exercises.
function(mrtsltp_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# (a) the position CSV reader
mrtsltp_fuzzer(position_csv_fuzzer position_csv_fuzzer.cpp)
target_link_libraries(position_csv_fuzzer PRIVATE mrtsltp::io mrtsltp::planner)

# (c) `mrtsltp plan`: its option definitions, checks and exit statuses (app/plan_command.cpp and
# app/exit_status.cpp, compiled in), then planning the small polyline the bytes give
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
mrtsltp_fuzzer(plan_fuzzer plan_fuzzer.cpp ${PROJECT_SOURCE_DIR}/app/plan_command.cpp)
target_include_directories(plan_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(plan_fuzzer PRIVATE mrtsltp_cli mrtsltp::planner mrtsltp::io
                      nlohmann_json::nlohmann_json)

# (b) the scenario loader: YAML text to a scenario and its joint input, or a clean error
if(TARGET mrtsltp_scenario)
  mrtsltp_fuzzer(scenario_fuzzer scenario_fuzzer.cpp)
  # sections.hpp: the loader's own count of a task-space path's positions (piece_profile)
  target_include_directories(scenario_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/sim/src/scenario)
  target_link_libraries(scenario_fuzzer PRIVATE mrtsltp::scenario mrtsltp::io)
endif()
