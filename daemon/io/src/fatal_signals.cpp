// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/fatal_signals.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include "behave/io/device_claim.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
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

// The descriptor is non-blocking (Asio's): with the output buffer full, wait for room, up
// to 200 ms in all, rather than lose the stop. poll() and write() are async-signal-safe.
void write_whole(int fd, const unsigned char* bytes, std::size_t size) {
  std::size_t done = 0;
  for (int waits = 0; done < size && waits < 20;) {
    const auto n = ::write(fd, bytes + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd room{fd, POLLOUT, 0};
      ::poll(&room, 1, 10);
      ++waits;
    } else {
      return;
    }
  }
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
  const int fd = serial_fd.exchange(-1);
  if (fd < 0) return;
  // The other threads run on until the process is gone, and one may still write a drive it
  // had queued. Point the descriptor they write through at /dev/null first (dup2 swaps it
  // at once for every thread), then write the stop through a copy: nothing follows it onto
  // the wire. All three calls are async-signal-safe.
  const int wire = ::dup(fd);
  const int sink = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (wire >= 0 && sink >= 0) ::dup2(sink, fd);
  const int out = wire >= 0 ? wire : fd;
  write_whole(out, stop_bytes, sizeof stop_bytes);
  release_device(out);  // the process is going: let the next daemon open it
}

void request_exit() {
  exit_requested.store(true);
}

}  // namespace behave::io
