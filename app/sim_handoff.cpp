#include "sim_handoff.hpp"

#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>

#include "mrtsltp/io/message_text.hpp"

namespace mrtsltp::app {

bool is_sim_command(const char* name) {
  const std::string_view command(name);
  return command == "run" || command == "report" || command == "merge";
}

void add_sim_command_summaries(CLI::App& root) {
  root.add_subcommand("run",
                      "Run scenarios end to end (planner, controller, EtherCAT drives, MuJoCo) and "
                      "write their results and reports (mrtsltp run --help)");
  root.add_subcommand("report",
                      "Re-render the report of a run from its files (mrtsltp report --help)");
  root.add_subcommand("merge",
                      "Merge suite outputs (shards) into one runs.json, junit.xml and page "
                      "(mrtsltp merge --help)");
}

int hand_over_to_sim(char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::string sim = (self.parent_path() / "mrtsltp-sim").string();
  if (!error) ::execv(sim.c_str(), argv);
  const std::string reason = error ? error.message() : std::strerror(errno);
  std::cerr << "mrtsltp: internal error: cannot start " << io::one_line(sim) << " for `"
            << io::one_line(argv[1]) << "`: " << reason << " (it is installed beside mrtsltp)\n";
  return 3;
}

}  // namespace mrtsltp::app
