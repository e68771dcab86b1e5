// The whole report of a 2 s run (issue 7: at most 5 s on the 2-core reference machine):
// render_run_report on the synthetic run directory the report tests use (2001 control cycles,
// 141 input points, 5 frame times), i.e. reading the three files, one rendering context,
// 11 plots (49 figure panels), 5 frames with shadows, the contact sheet and index.html.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "../tests/report/synthetic_run.hpp"
#include "mrtsltp/report/page/run_report.hpp"

namespace {

void BM_RunReport2s(benchmark::State& state) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("mrtsltp_report_bench_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  mrtsltp::report::test::write_synthetic_run(dir.string());
  for (auto _ : state) {
    mrtsltp::report::render_run_report(dir.string());
  }
  fs::remove_all(dir);
}

// Wall time: llvmpipe rasterises on worker threads, so the calling thread's CPU time would
// understate the cost.
BENCHMARK(BM_RunReport2s)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

}  // namespace
