// `mrtsltp run`, `report` and `merge` are carried out by the sibling executable `mrtsltp-sim`
// (app/sim_main.cpp), so that `mrtsltp`'s other commands start without loading MuJoCo, OSMesa and
// LLVM (docs/architecture.md, "Two executables"). `check` runs in `mrtsltp` and is handed over
// only for a scenario whose model is not the bundled robot (app/main.cpp). `mrtsltp` lists them
// in its help and hands their whole command line over, unchanged.
#pragma once

namespace CLI {
class App;
}

namespace mrtsltp::app {

// True for the commands mrtsltp-sim carries out.
bool is_sim_command(const char* name);

// Registers `run`, `report` and `merge` on the light `mrtsltp` for its --help; they are never
// parsed there.
void add_sim_command_summaries(CLI::App& root);

// Replaces this process by mrtsltp-sim from the same directory as this executable (found through
// /proc/self/exe), with the same arguments. Returns only when that fails, with exit status 3 and
// the reason on stderr (an incomplete installation).
int hand_over_to_sim(char** argv);

}  // namespace mrtsltp::app
