#include "cli_run.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mrtsltp::app::testing {

std::string temporary_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mrtsltp-cli-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write_file(const std::string& path, const std::string& content) {
  std::ofstream(path, std::ios::binary) << content;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool file_exists(const std::string& path) { return std::filesystem::exists(path); }

std::string cli_path() { return MRTSLTP_CLI_PATH; }

namespace {

// `prefix` goes before the executable in the shell command: variables, or a `cd DIR &&`.
CliResult run_with_prefix(const std::string& prefix, const std::string& arguments,
                          const std::string& input_file) {
  static int counter = 0;
  const std::string dir = temporary_directory("run" + std::to_string(counter++));
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  const std::string command = prefix + " " + std::string(MRTSLTP_CLI_PATH) + " " + arguments +
                              " >" + out + " 2>" + err + " <" + input_file;
  const int raw = std::system(command.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace

CliResult run_cli(const std::string& arguments, const std::string& input_file) {
  return run_with_prefix("", arguments, input_file);
}

CliResult run_cli_with_environment(const std::string& environment, const std::string& arguments,
                                   const std::string& input_file) {
  return run_with_prefix(environment, arguments, input_file);
}

CliResult run_cli_in(const std::string& directory, const std::string& arguments) {
  return run_with_prefix("cd '" + directory + "' &&", arguments, "/dev/null");
}

}  // namespace mrtsltp::app::testing
