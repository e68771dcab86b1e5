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
