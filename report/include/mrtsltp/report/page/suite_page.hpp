// The page of a suite (`mrtsltp run DIR`, `mrtsltp merge`): OUT/index.html with the suite's
// verdict and counts at the top, then a table of every scenario (status, joint and tool errors,
// duration, real-time factor, how it ended, what failed, the baseline comparison, a link to its
// report), worst first, sortable by any column. Self-contained: inline CSS and a small inline
// script for the sorting, no external resources; the links are relative (docs/scale.md).
#pragma once

#include <string>
#include <vector>

#include "mrtsltp/report/files/suite.hpp"

namespace mrtsltp::report {

// The order of the table: runs that stopped with an error, then failed ones, then those worse
// than their baseline, then the rest; within each, the closest to a threshold (largest
// value / limit) first, then by name. Returns indices into `results`.
std::vector<std::size_t> worst_first(const std::vector<ScenarioResult>& results);

// Writes the page atomically to `path`; each scenario links to DIRECTORY/index.html when its
// report is there, else to DIRECTORY/summary.json (directories relative to the page's folder).
void write_suite_page(const std::string& path, const std::string& title,
                      const std::vector<ScenarioResult>& results);

}  // namespace mrtsltp::report
