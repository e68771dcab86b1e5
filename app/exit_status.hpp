// The exit-status contract of docs/cli.md ("Exit status and errors") in one place: parses the
// command line, runs the chosen subcommand, and maps what it throws to the status and the one
// line on stderr.
#pragma once

#include <string_view>

namespace CLI {
class App;
}

namespace mrtsltp::app {

// "mrtsltp: error: MESSAGE" on stderr, as one line (io::one_line: escaped, cut).
void print_error(std::string_view message);

// Parses argv into `root` and runs it: 0 success (or help), 1 CheckFailed, 2 bad input or usage
// (UsageError, io::FileError, CLI11's own errors), 3 anything else (a defect of ours).
int run_command_line(CLI::App& root, int argc, char** argv);

}  // namespace mrtsltp::app
