// Runs a list of commands of this same executable as child processes, at most N at once (the
// worker processes of `mrtsltp run DIR -j N`). A process per scenario keeps the runs apart: one
// that crashes costs its own record only, and MuJoCo and OSMesa need no thread safety.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "interruption.hpp"

namespace mrtsltp::app {

// How a worker ended: its exit status, or the signal that killed it.
struct WorkerEnd {
  int status = 0;  // exit status when signal == 0
  int signal = 0;
  std::string describe() const;  // "exit status 3", "signal 9 (Killed)"
};

// Runs `this executable ARGS...` for every entry of `jobs`, `parallel` at a time, with stdin from
// /dev/null and stdout discarded (stderr is shared). `on_end(i, end)` is called in this process as
// job i ends and returns whether it counts as failed. When stderr is a terminal, a progress line
// there shows done/total, the failures so far and an estimate of the time left. When
// `interruption` catches a signal, no more jobs are started, the signal is passed on to the
// workers running, and once they have ended (on_end called for each) the signal is returned; 0
// when every job ran.
int run_workers(const std::vector<std::vector<std::string>>& jobs, int parallel,
                const std::function<bool(std::size_t, const WorkerEnd&)>& on_end,
                const Interruption& interruption);

// The default -j: the processors this process may run on.
int processor_count();

}  // namespace mrtsltp::app
