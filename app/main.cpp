// mrtsltp: plan, simulate and check multi-axis look-ahead trajectories (see README.md). This
// executable loads neither MuJoCo nor OSMesa: `run`, `check` and `report` are handed over to
// mrtsltp-sim (app/sim_handoff.hpp).
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_status.hpp"
#ifdef MRTSLTP_WITH_SIM
#include "sim_handoff.hpp"
#endif

int main(int argc, char** argv) {
#ifdef MRTSLTP_WITH_SIM
  if (argc > 1 && mrtsltp::app::is_sim_command(argv[1]))
    return mrtsltp::app::hand_over_to_sim(argv);
#endif
  CLI::App root{
      "mrtsltp: the MSLTP/MRTSLTP multi-axis real-time synchronous look-ahead trajectory planner\n"
      "and its simulation harness. Exit status: 0 success, 1 a threshold or check failed,\n"
      "2 bad input or usage."};
  root.require_subcommand(1);
  mrtsltp::app::add_plan_command(root);
  mrtsltp::app::add_kinematics_commands(root);
  mrtsltp::app::add_path_command(root);
#ifdef MRTSLTP_WITH_SIM
  mrtsltp::app::add_sim_command_summaries(root);
#endif
  return mrtsltp::app::run_command_line(root, argc, argv);
}
