// Scenario files and suite outputs for the tests of `mrtsltp run`, `merge` and `--baseline`.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace mrtsltp::app::testing {

// A short scenario: the paper's section 5.2 arc (about 0.7 s simulated), with `extra` YAML.
inline std::string arc_scenario(const std::string& name, const std::string& extra = "") {
  return "name: " + name + "\npath:\n  paper_case: 5.2-arc\n" + extra;
}

inline nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(read_file(path));
}

inline std::vector<std::string> scenario_names(const nlohmann::json& runs) {
  std::vector<std::string> names;
  for (const nlohmann::json& r : runs) names.push_back(r.at("scenario").get<std::string>());
  return names;
}

// A folder `dir/NAME` with one scenario file per (name, extra YAML).
inline std::string scenario_folder(
    const std::string& dir, const std::string& name,
    const std::vector<std::pair<std::string, std::string>>& scenarios) {
  const std::string folder = dir + "/" + name;
  std::filesystem::create_directories(folder);
  for (const auto& [scenario, extra] : scenarios)
    write_file(folder + "/" + scenario + ".yaml", arc_scenario(scenario, extra));
  return folder;
}

}  // namespace mrtsltp::app::testing
