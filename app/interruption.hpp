// SIGINT, SIGTERM and SIGHUP in the parent of a suite (`mrtsltp run DIR`): taken as a request to
// stop rather than ending the process at once, so that the parent can pass the signal on to its
// workers, wait for them, write the suite's files for what ran, and only then end by the signal
// (docs/scale.md, "Interrupted suites"). A signal the process was started with ignored (nohup, a
// background job) stays ignored.
#pragma once

#include <csignal>

namespace mrtsltp::app {

class Interruption {
 public:
  // Installs the handler, which only records the first signal, and blocks the three signals and
  // SIGCHLD: they are taken while waiting (wait()), so none is missed between a check and the wait.
  Interruption();
  // Restores the handlers and the signal mask as they were.
  ~Interruption();
  Interruption(const Interruption&) = delete;
  Interruption& operator=(const Interruption&) = delete;

  // The first of the three signals received, 0 when none.
  int signal() const;
  // Waits until a signal (one of the three, or SIGCHLD: a child ended) arrives.
  void wait() const;
  // The signal mask the process had: what a child must be started with.
  const sigset_t& original_mask() const { return original_mask_; }
  // When a signal was received: restores everything and ends the process by that signal, as it
  // would have ended without the handler (the parent, a shell or CI, sees the signal).
  void end_process_if_interrupted();

 private:
  sigset_t original_mask_;
  struct sigaction previous_[4];
};

}  // namespace mrtsltp::app
