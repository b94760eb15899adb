// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The stop a dying daemon writes is the last thing on the wire: a thread that goes on
// writing drives (the I/O thread flushing what it had queued) cannot follow it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <thread>
#include <vector>

#include "behave/io/fatal_signals.hpp"

namespace behave::io {
namespace {

constexpr unsigned char moving_drive[] = {145, 0, 100, 0, 100};
constexpr unsigned char stop_bytes[] = {145, 0, 0, 0, 0, 128};

// Takes what the robot has been sent, waiting at most 10 ms for some; one read, so that a
// writer that never pauses cannot keep it here.
void drain(int fd, std::vector<unsigned char>& into) {
  pollfd p{fd, POLLIN, 0};
  if (::poll(&p, 1, 10) <= 0) return;
  unsigned char buffer[4096];
  const auto n = ::read(fd, buffer, sizeof buffer);
  if (n > 0) into.insert(into.end(), buffer, buffer + n);
}

// Everything still waiting (nobody writes any more).
void drain_all(int fd, std::vector<unsigned char>& into) {
  for (auto size = into.size() + 1; size != into.size();) {
    size = into.size();
    drain(fd, into);
  }
}

TEST(FatalStop, NoDriveAnotherThreadWritesFollowsTheStopOntoTheWire) {
  const int robot = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(robot, 0);
  ASSERT_EQ(::grantpt(robot), 0);
  ASSERT_EQ(::unlockpt(robot), 0);
  // Non-blocking, as the daemon's serial port is.
  const int daemon = ::open(::ptsname(robot), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(daemon, 0);
  termios t{};
  ::tcgetattr(daemon, &t);
  ::cfmakeraw(&t);
  ::tcsetattr(daemon, TCSANOW, &t);
  arm_fatal_stop(daemon);

  // A writer that has drives queued and keeps writing them through the descriptor the
  // daemon armed, before the stop and 50 times after it.
  std::atomic<int> written{0};
  std::atomic<bool> stop_written{false};
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int after_stop = 0; after_stop < 50;) {
      if (::write(daemon, moving_drive, sizeof moving_drive) > 0) ++written;
      if (stop_written.load()) ++after_stop;
    }
    done = true;
  });
  std::vector<unsigned char> wire;
  while (written.load() < 20)
    drain(robot, wire);
  write_fatal_stop();
  stop_written = true;
  while (!done.load())
    drain(robot, wire);
  writer.join();
  drain_all(robot, wire);

  ASSERT_GE(wire.size(), sizeof stop_bytes);
  const std::vector<unsigned char> tail(wire.end() - sizeof stop_bytes, wire.end());
  EXPECT_EQ(tail, std::vector<unsigned char>(std::begin(stop_bytes), std::end(stop_bytes)))
      << "the last bytes on the wire are not the stop: a drive followed it";
  EXPECT_EQ(armed_serial_fd(), -1) << "written once, then disarmed";
  ::close(daemon);
  ::close(robot);
}

}  // namespace
}  // namespace behave::io
