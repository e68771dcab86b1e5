// mrtsltp-sim: the commands that need the simulation or the report, `run`, `check` (it loads the
// robot model with MuJoCo) and `report`. `mrtsltp run|check|report ...` hands its command line
// over to this executable (app/sim_handoff.hpp), so that plan, path, fk and ik start without
// loading MuJoCo, OSMesa and LLVM. Run directly, it behaves as `mrtsltp run|check|report`.
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_status.hpp"

int main(int argc, char** argv) {
  CLI::App root{
      "mrtsltp run|check|report: the simulation harness of the MSLTP/MRTSLTP planner (see mrtsltp "
      "--help)."};
  root.name("mrtsltp");
  root.require_subcommand(1);
  mrtsltp::app::add_run_command(root);
  mrtsltp::app::add_check_command(root);
  mrtsltp::app::add_report_command(root);
  mrtsltp::app::add_merge_command(root);
  return mrtsltp::app::run_command_line(root, argc, argv);
}
