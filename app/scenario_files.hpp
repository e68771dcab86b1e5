// The scenario files named on a command line: files as given, folders expanded to their *.yaml
// files in name order. Throws UsageError for a path that does not exist or a folder without any.
#pragma once

#include <string>
#include <vector>

namespace mrtsltp::app {

std::vector<std::string> scenario_files(const std::vector<std::string>& arguments);

}  // namespace mrtsltp::app
