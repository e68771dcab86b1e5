# Google Benchmark targets; speed is measured here, never in unit tests.
find_package(benchmark REQUIRED)
file(GLOB MRTSLTP_PLANNER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planner_*.cpp)
if(MRTSLTP_PLANNER_BENCH_SOURCES)
  add_executable(planner_bench ${MRTSLTP_PLANNER_BENCH_SOURCES})
  target_link_libraries(planner_bench PRIVATE mrtsltp::planner benchmark::benchmark benchmark::benchmark_main)
  # The look-ahead alone is measured too, through the library's private headers.
  target_include_directories(planner_bench PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
endif()
# The time-optimality corpus, against the tests' own phase-plane reference.
if(TARGET mrtsltp_planner_test_support)
  add_executable(optimality_bench optimality_bench.cpp)
  target_link_libraries(optimality_bench PRIVATE mrtsltp::robot mrtsltp_planner_test_support
                        benchmark::benchmark benchmark::benchmark_main)
endif()
if(MRTSLTP_BUILD_SIM)
  file(GLOB MRTSLTP_SIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim_*.cpp)
  if(MRTSLTP_SIM_BENCH_SOURCES)
    add_executable(sim_bench ${MRTSLTP_SIM_BENCH_SOURCES})
    target_link_libraries(sim_bench PRIVATE mrtsltp::report benchmark::benchmark benchmark::benchmark_main)
  endif()
endif()
