#include "interruption.hpp"

#include <unistd.h>

namespace mrtsltp::app {

namespace {

constexpr int kSignals[4] = {SIGINT, SIGTERM, SIGHUP, SIGCHLD};
volatile std::sig_atomic_t received = 0;

extern "C" void record_signal(int signal) {
  if (signal != SIGCHLD && received == 0) received = signal;
}

}  // namespace

Interruption::Interruption() {
  received = 0;
  sigset_t blocked;
  sigemptyset(&blocked);
  for (int s : kSignals) sigaddset(&blocked, s);
  ::sigprocmask(SIG_BLOCK, &blocked, &original_mask_);
  struct sigaction action {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  for (int i = 0; i < 4; ++i) {
    ::sigaction(kSignals[i], nullptr, &previous_[i]);
    if (kSignals[i] != SIGCHLD && previous_[i].sa_handler == SIG_IGN) continue;
    ::sigaction(kSignals[i], &action, nullptr);
  }
}

Interruption::~Interruption() {
  for (int i = 0; i < 4; ++i) ::sigaction(kSignals[i], &previous_[i], nullptr);
  ::sigprocmask(SIG_SETMASK, &original_mask_, nullptr);
}

int Interruption::signal() const { return received; }

void Interruption::wait() const { ::sigsuspend(&original_mask_); }

void Interruption::end_process_if_interrupted() {
  const int signal = received;
  if (signal == 0) return;
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  ::sigaction(signal, &action, nullptr);
  ::sigprocmask(SIG_SETMASK, &original_mask_, nullptr);
  ::raise(signal);  // pending while blocked; delivered by the unblock at the latest
  sigset_t only;
  sigemptyset(&only);
  sigaddset(&only, signal);
  ::sigprocmask(SIG_UNBLOCK, &only, nullptr);  // in case the original mask blocked it
  ::_exit(128 + signal);                       // not reached
}

}  // namespace mrtsltp::app
