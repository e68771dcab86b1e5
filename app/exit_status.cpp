#include "exit_status.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "mrtsltp/io/atomic_file.hpp"
#include "mrtsltp/io/message_text.hpp"
#include "options.hpp"

namespace mrtsltp::app {

namespace {

// Where to read more: the help of the subcommand that was being parsed, if any.
std::string help_hint(const CLI::App& root) {
  for (const CLI::App* sub : root.get_subcommands())
    return "; see mrtsltp " + sub->get_name() + " --help";
  return "; see mrtsltp --help";
}

bool is_command(const CLI::App& root, const std::string& name) {
  const auto all = [](const CLI::App*) { return true; };
  for (const CLI::App* sub : root.get_subcommands(all))
    if (sub->check_name(name)) return true;
  return false;
}

}  // namespace

void print_error(std::string_view message) {
  std::cerr << "mrtsltp: error: " << io::one_line(message) << "\n";
}

int run_command_line(CLI::App& root, int argc, char** argv) {
  // CLI11 would say "A subcommand is required" for a misspelt one.
  if (argc > 1 && argv[1][0] != '-' && !is_command(root, argv[1])) {
    print_error(std::string(argv[1]) + ": unknown command" + help_hint(root));
    return 2;
  }
  refuse_options_as_values(root);
  refuse_values_of_flags(root);
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own (unknown option, missing argument): one line in our format, not its two.
    print_error(e.what() + help_hint(root));
    return 2;
  } catch (const UsageError& e) {
    print_error(e.what());
    return 2;
  } catch (const io::FileError& e) {
    print_error(e.what());  // an input that cannot be read, an output that cannot be written
    return 2;
  } catch (const CheckFailed& e) {
    std::cerr << "mrtsltp: check failed: " << io::one_line(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    // Anything else is a defect of ours, not of the input; still never a crash.
    std::cerr << "mrtsltp: internal error: " << io::one_line(e.what()) << "\n";
    return 3;
  }
  return 0;
}

}  // namespace mrtsltp::app
