#include "behave/io/fatal_signals.hpp"

#include <signal.h>
#include <unistd.h>

#include "behave/io/device_claim.hpp"

#include <atomic>
#include <cstdlib>

namespace behave::io {
namespace {

std::atomic<int> serial_fd{-1};
// Drive Direct 0 0, then Start (Passive: the motors stay off), precomputed.
constexpr unsigned char stop_bytes[] = {145, 0, 0, 0, 0, 128};

std::atomic<bool> exit_requested{false};

// exit() or quick_exit() called by anyone but main (a plugin): stop the robot, and make the
// status say it was not asked for, so that systemd's Restart=on-failure restarts.
void on_unasked_exit() {
  if (exit_requested.load()) return;
  write_fatal_stop();
  static constexpr char why[] =
      "<2>behaved: exit() called by a plugin: robot stopped, exiting 70\n";
  [[maybe_unused]] const auto m = ::write(2, why, sizeof why - 1);
  ::_exit(unasked_exit_status);
}

void on_fatal(int signo) {
  write_fatal_stop();
  ::signal(signo, SIG_DFL);
  ::raise(signo);
}

}  // namespace

void arm_fatal_stop(int fd) {
  serial_fd.store(fd);
}

int armed_serial_fd() {
  return serial_fd.load();
}

void install_fatal_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_fatal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  // SIGXCPU: LimitRTTIME ends a real-time thread that spins.
  for (int signo : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGXCPU})
    ::sigaction(signo, &action, nullptr);
}

void install_exit_guard() {
  std::atexit(on_unasked_exit);
  std::at_quick_exit(on_unasked_exit);
}

void write_fatal_stop() {
  const int fd = serial_fd.load();
  if (fd >= 0) {
    [[maybe_unused]] const auto n = ::write(fd, stop_bytes, sizeof stop_bytes);
    release_device(fd);  // the process is going: let the next daemon open it
  }
}

void request_exit() {
  exit_requested.store(true);
}

}  // namespace behave::io
