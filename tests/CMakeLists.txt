# GoogleTest suites, one executable per layer so that the planner's can run alone (and under the
# sanitizers) without MuJoCo.
find_package(GTest REQUIRED)
include(GoogleTest)

function(mrtsltp_add_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    MRTSLTP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MRTSLTP_CLI_PATH="$<TARGET_FILE:mrtsltp>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

mrtsltp_add_test_suite(planner_tests planner mrtsltp::planner)
mrtsltp_add_test_suite(cli_tests cli mrtsltp::planner)
if(MRTSLTP_BUILD_SIM)
  mrtsltp_add_test_suite(sim_tests sim mrtsltp::sim)
  mrtsltp_add_test_suite(report_tests report mrtsltp::report)
endif()
# Every bundled scenario must pass its thresholds (the fault cases: end in their expected fault).
if(MRTSLTP_BUILD_SIM)
  add_test(NAME BundledScenariosPassTheirThresholds
           COMMAND mrtsltp run ${PROJECT_SOURCE_DIR}/scenarios -o ${CMAKE_BINARY_DIR}/scenario-runs --no-render)
  set_tests_properties(BundledScenariosPassTheirThresholds PROPERTIES TIMEOUT 600)
endif()

# Suites that run the command-line tool need it built first.
foreach(suite cli_tests sim_tests report_tests)
  if(TARGET ${suite})
    add_dependencies(${suite} mrtsltp)
  endif()
endforeach()
