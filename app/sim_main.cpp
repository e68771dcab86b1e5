// mrtsltp-sim: the commands that need the simulation or the report, `run`, `report` and `merge`,
// and `check` with every model loaded by MuJoCo. `mrtsltp run|report|merge ...` hands its command
// line over to this executable (app/sim_handoff.hpp), and so does `mrtsltp check` for a model that
// is not the bundled robot, so that plan, path, fk, ik and check start without loading MuJoCo,
// OSMesa and LLVM. Run directly, it behaves as `mrtsltp run|check|report|merge`.
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_status.hpp"
#include "mrtsltp/sim/control/simulation.hpp"

int main(int argc, char** argv) {
  CLI::App root{
      "mrtsltp run|check|report|merge: the simulation harness of the MSLTP/MRTSLTP planner (see "
      "mrtsltp --help)."};
  root.name("mrtsltp");
  root.require_subcommand(1);
  mrtsltp::app::add_run_command(root);
  bool unused = false;  // every model can be checked here
  mrtsltp::app::add_check_command(
      root,
      [](const mrtsltp::sim::Scenario& scenario) {
        mrtsltp::sim::check_model(scenario);
        return true;
      },
      unused);
  mrtsltp::app::add_report_command(root);
  mrtsltp::app::add_merge_command(root);
  return mrtsltp::app::run_command_line(root, argc, argv);
}
