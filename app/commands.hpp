// The subcommands of `mrtsltp`. Each add_* function registers one subcommand (or a family) on the
// root application; its callback does the work and reports failure by throwing:
//   UsageError  -> exit status 2 (bad input or usage; the message names file, line and field),
//   CheckFailed -> exit status 1 (a threshold or check failed).
// The exit-status contract is in docs/cli.md ("Exit status and errors").
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace CLI {
class App;
}

namespace mrtsltp::sim {
struct Scenario;
}

namespace mrtsltp::app {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CheckFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void add_plan_command(CLI::App& root);
void add_kinematics_commands(CLI::App& root);  // fk, ik (app/kinematics_commands.cpp)
void add_path_command(CLI::App& root);         // the paper's cases as planner input
// With the simulation (MRTSLTP_WITH_SIM):
void add_run_command(CLI::App& root);
// `check` checks a scenario's robot model with `check_model`, which throws sim::ScenarioError for
// a model `run` cannot use, and returns false when it cannot check that model in this executable:
// then `check` prints nothing and sets `needs_simulation` (the light mrtsltp hands the command
// line over to mrtsltp-sim, which loads the model with MuJoCo).
using ModelCheck = std::function<bool(const sim::Scenario&)>;
void add_check_command(CLI::App& root, ModelCheck check_model, bool& needs_simulation);
void add_report_command(CLI::App& root);  // re-render a run's report (app/report_command.cpp)
void add_merge_command(CLI::App& root);   // suite outputs (shards) as one (app/merge_command.cpp)

}  // namespace mrtsltp::app
