#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>

#include "cli_run.hpp"

namespace mrtsltp::app::testing {

ChildProcess::ChildProcess(const std::vector<std::string>& arguments) {
  std::vector<std::string> words{cli_path()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, s);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  if (posix_spawn(&pid, words[0].c_str(), &actions, &attributes, argv.data(), environ) == 0)
    pid_ = pid;
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
}

ChildProcess::~ChildProcess() {
  if (!started()) return;
  send(SIGKILL);
  wait();
}

bool ChildProcess::send(int signal) const { return started() && ::kill(pid_, signal) == 0; }

std::optional<ChildProcess::End> ChildProcess::wait() {
  if (!started()) return std::nullopt;
  End end;
  struct rusage usage {};
  pid_t waited = -1;
  do {
    waited = ::wait4(pid_, &end.status, 0, &usage);
  } while (waited == -1 && errno == EINTR);
  pid_ = -1;  // reaped, or not ours to wait for: either way not to be waited for again
  if (waited <= 0) return std::nullopt;
  end.peak_resident_kib = usage.ru_maxrss;
  return end;
}

bool wait_until(const std::function<bool()>& condition) {
  for (int i = 0; i < 12000; ++i) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace mrtsltp::app::testing
