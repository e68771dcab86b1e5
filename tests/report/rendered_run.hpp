// One synthetic run directory rendered once per test binary (the report takes a second or two),
// shared by the run-report checks and the browser test.
#pragma once

#include "mrtsltp/report/page/run_report.hpp"
#include "report_test_support.hpp"
#include "synthetic_run.hpp"

namespace mrtsltp::report::test {

inline const ScratchDir& rendered_run() {
  static ScratchDir dir;  // removed at exit
  static const bool rendered = [] {
    write_synthetic_run(dir.path().string());
    render_run_report(dir.path().string());
    return true;
  }();
  static_cast<void>(rendered);
  return dir;
}

}  // namespace mrtsltp::report::test
