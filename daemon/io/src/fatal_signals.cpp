#include "behave/io/fatal_signals.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>

namespace behave::io {
namespace {

std::atomic<int> serial_fd{-1};
// Drive Direct 0 0, then Start (Passive: the motors stay off), precomputed.
constexpr unsigned char stop_bytes[] = {145, 0, 0, 0, 0, 128};

void on_fatal(int signo) {
  const int fd = serial_fd.load();
  if (fd >= 0) {
    [[maybe_unused]] const auto n = ::write(fd, stop_bytes, sizeof stop_bytes);
  }
  ::signal(signo, SIG_DFL);
  ::raise(signo);
}

}  // namespace

void arm_fatal_stop(int fd) {
  serial_fd.store(fd);
}

void install_fatal_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_fatal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  for (int signo : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT})
    ::sigaction(signo, &action, nullptr);
}

}  // namespace behave::io
