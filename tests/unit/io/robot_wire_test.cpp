// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The wire both hot threads write: the control thread's tick goes out whole in one write,
// and never while the I/O thread writes or before what it handed over has gone out.
#include "behave/io/robot_wire.hpp"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <vector>

namespace behave::io {
namespace {

using ::testing::ElementsAreArray;

// A raw pty: the control thread writes the side a daemon would have open, the test reads
// what the robot would get from the other.
struct Pty {
  int robot = -1;
  int daemon = -1;
  Pty() {
    robot = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (robot < 0 || ::grantpt(robot) != 0 || ::unlockpt(robot) != 0) return;
    daemon = ::open(::ptsname(robot), O_RDWR | O_NOCTTY | O_NONBLOCK);
    termios t{};
    ::tcgetattr(daemon, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(daemon, TCSANOW, &t);
  }
  ~Pty() {
    ::close(daemon);
    ::close(robot);
  }
  // What reached the robot within a second (waited for, not slept for).
  std::vector<std::uint8_t> received(std::size_t expected) {
    std::vector<std::uint8_t> got;
    while (got.size() < expected) {
      pollfd p{robot, POLLIN, 0};
      if (::poll(&p, 1, 1000) <= 0) break;
      std::uint8_t buffer[64];
      const auto n = ::read(robot, buffer, sizeof buffer);
      if (n <= 0) break;
      got.insert(got.end(), buffer, buffer + n);
    }
    return got;
  }
  bool nothing_waiting() {
    pollfd p{robot, POLLIN, 0};
    return ::poll(&p, 1, 0) == 0;
  }
};

oi::CommandList a_tick() {
  oi::CommandList commands;
  commands.push(oi::safe_command());
  commands.push(oi::drive_direct_command(DriveCommand{100, -100}));
  return commands;
}

std::vector<std::uint8_t> bytes_of(const oi::CommandList& commands) {
  std::vector<std::uint8_t> bytes;
  for (const auto& c : commands)
    bytes.insert(bytes.end(), c.view().begin(), c.view().end());
  return bytes;
}

TEST(RobotWire, AFreeWireTakesTheTicksCommandsWholeInOrder) {
  Pty pty;
  ASSERT_GE(pty.daemon, 0);
  RobotWire wire;
  wire.set_fd(pty.daemon);
  const auto tick = a_tick();
  EXPECT_TRUE(wire.try_write(tick));
  EXPECT_THAT(pty.received(bytes_of(tick).size()), ElementsAreArray(bytes_of(tick)));
  EXPECT_EQ(wire.partial_writes(), 0U);
}

TEST(RobotWire, WhileTheIoThreadWritesTheCommandsAreHandedOver) {
  Pty pty;
  RobotWire wire;
  wire.set_fd(pty.daemon);
  wire.lock();
  EXPECT_FALSE(wire.try_write(a_tick()));
  wire.unlock();
  EXPECT_TRUE(pty.nothing_waiting());
  EXPECT_TRUE(wire.try_write(a_tick()));
}

// A tick handed over and not yet written: the next may not overtake it.
TEST(RobotWire, NothingOvertakesWhatWasHandedOver) {
  Pty pty;
  RobotWire wire;
  wire.set_fd(pty.daemon);
  wire.handed_over();
  EXPECT_FALSE(wire.try_write(a_tick()));
  EXPECT_TRUE(pty.nothing_waiting());
  wire.flushed(wire.handed());
  EXPECT_TRUE(wire.try_write(a_tick()));
}

TEST(RobotWire, AClosedPortIsNeverWritten) {
  RobotWire wire;
  EXPECT_FALSE(wire.try_write(a_tick()));
}

}  // namespace
}  // namespace behave::io
