# GoogleTest suites, one executable per layer so that the planner's can run alone (and under the
# sanitizers) without MuJoCo. A suite is every *_test.cpp of its folder; the helpers beside them
# are libraries that the suites of the layers above may use too.
find_package(GTest REQUIRED)
include(GoogleTest)

# mrtsltp_add_test_suite(NAME DIRS dir... LIBS lib...)
function(mrtsltp_add_test_suite name)
  cmake_parse_arguments(SUITE "" "" "DIRS;LIBS" ${ARGN})
  set(sources)
  foreach(dir ${SUITE_DIRS})
    file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
    list(APPEND sources ${found})
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${SUITE_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE MRTSLTP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET mrtsltp)
    target_compile_definitions(${name} PRIVATE MRTSLTP_CLI_PATH="$<TARGET_FILE:mrtsltp>")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# The independent trajectory checker, the run helper and the time-optimal reference.
add_library(mrtsltp_planner_test_support STATIC
  planner/planner_run.cpp planner/trajectory_check.cpp planner/time_optimal.cpp
  planner/command_case.cpp)
target_include_directories(mrtsltp_planner_test_support PUBLIC planner)
target_link_libraries(mrtsltp_planner_test_support PUBLIC mrtsltp::planner GTest::gtest)
# Runs the command-line tool and collects its exit status and output, or starts it as a child
# process to signal and wait for.
if(TARGET mrtsltp)
  add_library(mrtsltp_cli_test_support STATIC cli/cli_run.cpp cli/child_process.cpp)
  target_include_directories(mrtsltp_cli_test_support PUBLIC cli)
  target_compile_definitions(mrtsltp_cli_test_support PRIVATE MRTSLTP_CLI_PATH="$<TARGET_FILE:mrtsltp>")
endif()

mrtsltp_add_test_suite(planner_tests DIRS planner LIBS mrtsltp_planner_test_support)
# The planner's unit tests also test its internals (segment, transition, straight profile,
# look-ahead), whose headers are private to the library.
target_include_directories(planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
# The soak (scripts/soak.sh): not registered with ctest, its length is the caller's.
add_executable(planner_soak soak/planner_soak.cpp)
target_link_libraries(planner_soak PRIVATE mrtsltp_planner_test_support GTest::gtest GTest::gtest_main)
mrtsltp_add_test_suite(robot_tests DIRS robot LIBS mrtsltp::robot mrtsltp_planner_test_support)
mrtsltp_add_test_suite(io_tests DIRS io LIBS mrtsltp::io)
# The real-time claim: nothing on the per-period path allocates after construction (the planner;
# with the simulation, the drives and the master). A binary of its own, because it replaces the
# global operator new to count its calls (alloc/counting_new.cpp).
add_library(mrtsltp_alloc_counter OBJECT alloc/counting_new.cpp)
target_link_libraries(mrtsltp_alloc_counter PUBLIC GTest::gtest)
set(MRTSLTP_ALLOC_DIRS alloc)
set(MRTSLTP_ALLOC_LIBS mrtsltp_alloc_counter mrtsltp::planner)
if(MRTSLTP_BUILD_SIM)
  list(APPEND MRTSLTP_ALLOC_DIRS alloc/sim)
  list(APPEND MRTSLTP_ALLOC_LIBS mrtsltp::ethercat)
endif()
mrtsltp_add_test_suite(alloc_tests DIRS ${MRTSLTP_ALLOC_DIRS} LIBS ${MRTSLTP_ALLOC_LIBS})
target_include_directories(alloc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/alloc
                           ${CMAKE_CURRENT_SOURCE_DIR}/sim/ethercat)  # the fake axis
if(TARGET mrtsltp)
  mrtsltp_add_test_suite(cli_tests DIRS cli LIBS mrtsltp_cli_test_support mrtsltp::planner)
  if(MRTSLTP_BUILD_SIM)
    # `mrtsltp check` exists only with the scenario loader (app/CMakeLists.txt).
    target_compile_definitions(cli_tests PRIVATE MRTSLTP_WITH_SIM=1)
  endif()
endif()
if(MRTSLTP_BUILD_SIM)
  # The drives and the scenario loader without MuJoCo, then the MuJoCo robot and the simulation.
  mrtsltp_add_test_suite(ethercat_tests DIRS sim/ethercat LIBS mrtsltp::ethercat)
  mrtsltp_add_test_suite(scenario_tests DIRS sim/scenario LIBS mrtsltp::scenario)
  mrtsltp_add_test_suite(sim_tests DIRS sim/plant sim/control sim/metrics LIBS mrtsltp::sim)
  # The Recorder's own rules (whole cycles), through its private header.
  target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim/src/control)
  mrtsltp_add_test_suite(report_tests DIRS report/render report/page report/files
                         LIBS mrtsltp::report)
  # `mrtsltp run` and the suite commands, run as a user runs them.
  find_package(nlohmann_json 3.9 REQUIRED)
  mrtsltp_add_test_suite(cli_run_tests DIRS cli/run
                         LIBS mrtsltp_cli_test_support nlohmann_json::nlohmann_json)
  target_include_directories(report_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/report  # its helpers
                             ${PROJECT_SOURCE_DIR}/report/src)  # and the renderer's internals
endif()
# Every bundled scenario must pass its thresholds (the fault cases: end in their expected fault).
if(MRTSLTP_BUILD_SIM)
  add_test(NAME BundledScenariosPassTheirThresholds
           COMMAND mrtsltp run ${PROJECT_SOURCE_DIR}/scenarios -o ${CMAKE_BINARY_DIR}/scenario-runs --no-render)
  set_tests_properties(BundledScenariosPassTheirThresholds PROPERTIES TIMEOUT 600)
endif()

# `mrtsltp` starts light: it loads no MuJoCo, OSMesa, GL, LLVM or libpng (docs/architecture.md);
# the same check on mrtsltp-sim, which does, must fail.
if(TARGET mrtsltp)
  add_test(NAME LightCommandLineLoadsNoSimulation
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/light-start-check.sh $<TARGET_FILE:mrtsltp>)
endif()
if(TARGET mrtsltp-sim)
  add_test(NAME LightStartCheckCatchesTheSimulation
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/light-start-check.sh $<TARGET_FILE:mrtsltp-sim>)
  set_tests_properties(LightStartCheckCatchesTheSimulation PROPERTIES WILL_FAIL TRUE)
endif()

# Suites that run the command-line tool need it built first.
foreach(suite cli_tests cli_run_tests scenario_tests sim_tests report_tests)
  if(TARGET ${suite} AND TARGET mrtsltp)
    add_dependencies(${suite} mrtsltp)
  endif()
endforeach()
