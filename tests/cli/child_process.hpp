// The built `mrtsltp` as a child process of a test, for the tests that act on it while it runs
// (a signal in the middle of a plan or a run) or measure it from outside (its peak memory).
#pragma once

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mrtsltp::app::testing {

class ChildProcess {
 public:
  // How the child ended.
  struct End {
    int status = 0;              // the wait status, for WIFEXITED, WEXITSTATUS, WTERMSIG, ...
    long peak_resident_kib = 0;  // its peak resident set (ru_maxrss of the waited-for child)
  };

  // Starts `mrtsltp arguments...` as a shell starts a command: SIGINT, SIGTERM and SIGHUP at
  // their default and no signal blocked, whatever the test inherited; stdout and stderr go to
  // /dev/null. started() says whether it did.
  explicit ChildProcess(const std::vector<std::string>& arguments);
  // A child not waited for (its test failed before the end) is killed and reaped, so that no
  // process outlives its test.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  // Sends `signal` to the child; whether it was sent.
  bool send(int signal) const;
  // Waits for the child to end; nothing when it was not started, was already waited for, or
  // the wait failed.
  std::optional<End> wait();

 private:
  pid_t pid_ = -1;
};

// Polls `condition` every 5 ms for up to a minute (the machine may be loaded): for a test to
// wait until the child has reached the point where it acts on it. Whether the condition held.
bool wait_until(const std::function<bool()>& condition);

}  // namespace mrtsltp::app::testing
