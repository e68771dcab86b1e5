// index.html of a run: the verdict, the thresholds, the key figures, the events with their
// response and the faults from summary.json, then the images.
#pragma once

#include <string>
#include <vector>

#include "files/run_data.hpp"
#include "mrtsltp/report/page/html_report.hpp"

namespace mrtsltp::report::detail {

HtmlReport run_page(const RunSummary& summary, std::vector<ReportSection> sections);

}  // namespace mrtsltp::report::detail
