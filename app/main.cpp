// mrtsltp: plan, simulate and check multi-axis look-ahead trajectories (see README.md).
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "commands.hpp"
#include "mrtsltp/io/atomic_file.hpp"

int main(int argc, char** argv) {
  CLI::App root{
      "mrtsltp: the MSLTP/MRTSLTP multi-axis real-time synchronous look-ahead trajectory planner\n"
      "and its simulation harness. Exit status: 0 success, 1 a threshold or check failed,\n"
      "2 bad input or usage."};
  root.require_subcommand(1);
  mrtsltp::app::add_plan_command(root);
  mrtsltp::app::add_kinematics_commands(root);
  mrtsltp::app::add_path_command(root);
#ifdef MRTSLTP_WITH_SIM
  mrtsltp::app::add_run_command(root);
  mrtsltp::app::add_check_command(root);
  mrtsltp::app::add_report_command(root);
#endif
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    root.exit(e);
    return 2;
  } catch (const mrtsltp::app::UsageError& e) {
    std::cerr << "mrtsltp: error: " << e.what() << "\n";
    return 2;
  } catch (const mrtsltp::io::FileError& e) {
    std::cerr << "mrtsltp: error: " << e.what() << "\n";  // an output that cannot be written
    return 2;
  } catch (const mrtsltp::app::CheckFailed& e) {
    std::cerr << "mrtsltp: check failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    // Anything else is a defect of ours, not of the input; still never a crash.
    std::cerr << "mrtsltp: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
