// Runs the built `mrtsltp` executable as a user would, capturing exit status, stdout and stderr.
#pragma once

#include <string>

namespace mrtsltp::app::testing {

struct CliResult {
  int status = -1;
  std::string out, err;
};

// `arguments` is appended to the executable's path as shell words (quote them as needed).
// Standard input is `input_file` (default /dev/null).
CliResult run_cli(const std::string& arguments, const std::string& input_file = "/dev/null");
// The same with `environment` ("NAME=VALUE ...", shell words) set for the command only.
CliResult run_cli_with_environment(const std::string& environment, const std::string& arguments,
                                   const std::string& input_file = "/dev/null");
// The same in the working directory `directory`.
CliResult run_cli_in(const std::string& directory, const std::string& arguments);

// The built executable.
std::string cli_path();

// A fresh empty directory for one test's files.
std::string temporary_directory(const std::string& name);
void write_file(const std::string& path, const std::string& content);
std::string read_file(const std::string& path);
bool file_exists(const std::string& path);

}  // namespace mrtsltp::app::testing
