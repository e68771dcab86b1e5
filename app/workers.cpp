#include "workers.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

namespace mrtsltp::app {

namespace {

std::string own_executable() {
  char path[4096];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) throw std::runtime_error("cannot find the path of this executable in /proc/self/exe");
  return std::string(path, static_cast<std::size_t>(n));
}

pid_t start(const std::string& executable, const std::vector<std::string>& arguments,
            const sigset_t& child_mask) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(executable.c_str()));
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::sigprocmask(SIG_SETMASK, &child_mask, nullptr);  // the parent's blocking is not the child's
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, STDIN_FILENO);
      ::dup2(null, STDOUT_FILENO);
    }
    ::execv(executable.c_str(), argv.data());
    std::fprintf(stderr, "mrtsltp: internal error: exec %s: %s\n", executable.c_str(),
                 std::strerror(errno));
    ::_exit(3);
  }
  return pid;
}

class Progress {
 public:
  explicit Progress(std::size_t total)
      : total_(total), shown_(::isatty(STDERR_FILENO)), start_(Clock::now()) {}
  void update(std::size_t done, std::size_t failed) {
    if (!shown_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    char line[160];
    int n = std::snprintf(line, sizeof line, "\r[%zu/%zu] %zu failed", done, total_, failed);
    if (done > 0 && done < total_) {
      const double left = elapsed / static_cast<double>(done) * static_cast<double>(total_ - done);
      n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), ", about %.0f s left",
                         left);
    }
    std::fprintf(stderr, "%s\033[K", line);
    std::fflush(stderr);
  }
  void clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  bool shown_;
  Clock::time_point start_;
};

}  // namespace

std::string WorkerEnd::describe() const {
  if (signal != 0) return "signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
  return "exit status " + std::to_string(status);
}

int processor_count() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int run_workers(const std::vector<std::vector<std::string>>& jobs, int parallel,
                const std::function<bool(std::size_t, const WorkerEnd&)>& on_end,
                const Interruption& interruption) {
  const std::string executable = own_executable();
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0, failed = 0;
  bool passed_on = false;  // the interruption, to the workers running
  Progress progress(jobs.size());
  progress.update(0, 0);
  for (;;) {
    const int signal = interruption.signal();
    while (signal == 0 && next < jobs.size() &&
           running.size() < static_cast<std::size_t>(parallel)) {
      running[start(executable, jobs[next], interruption.original_mask())] = next;
      ++next;
    }
    if (signal != 0 && !passed_on) {
      for (const auto& [pid, job] : running) ::kill(pid, signal);
      passed_on = true;
    }
    if (running.empty()) break;
    int raw = 0;
    const pid_t pid = ::waitpid(-1, &raw, WNOHANG);
    if (pid < 0 && errno != EINTR)
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (pid <= 0) {  // none has ended yet: wait for a child's end or a signal
      interruption.wait();
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t job = it->second;
    running.erase(it);
    WorkerEnd end;
    if (WIFSIGNALED(raw)) {
      end.signal = WTERMSIG(raw);
    } else {
      end.status = WEXITSTATUS(raw);
    }
    ++done;
    progress.clear();
    if (on_end(job, end)) ++failed;
    progress.update(done, failed);
  }
  progress.clear();
  return interruption.signal();
}

}  // namespace mrtsltp::app
