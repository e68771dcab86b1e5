// mrtsltp: plan, simulate and check multi-axis look-ahead trajectories (see README.md). This
// executable loads neither MuJoCo nor OSMesa: `run`, `report` and `merge` are handed over to
// mrtsltp-sim (app/sim_handoff.hpp), and so is `check` when a scenario's model is not the bundled
// robot, which only MuJoCo can check.
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_status.hpp"
#ifdef MRTSLTP_WITH_SIM
#include "mrtsltp/sim/scenario/bundled_model.hpp"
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
  // The bundled robot's model is checked here from its text (its bytes are what the tests load);
  // any other needs MuJoCo.
  bool check_needs_simulation = false;
  mrtsltp::app::add_check_command(
      root,
      [](const mrtsltp::sim::Scenario& scenario) {
        if (!mrtsltp::sim::is_bundled_model(scenario.model_file)) return false;
        mrtsltp::sim::check_offscreen_buffer(scenario, mrtsltp::sim::bundled_model_offscreen());
        return true;
      },
      check_needs_simulation);
  mrtsltp::app::add_sim_command_summaries(root);
  const int status = mrtsltp::app::run_command_line(root, argc, argv);
  if (check_needs_simulation) return mrtsltp::app::hand_over_to_sim(argv);
  return status;
#else
  return mrtsltp::app::run_command_line(root, argc, argv);
#endif
}
