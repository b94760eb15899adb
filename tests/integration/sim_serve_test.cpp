// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behave-sim serve on a real pty, driven through its link as a host would.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "behave/oi/commands.hpp"
#include "behave/oi/stream_parser.hpp"
#include "support/process.hpp"

namespace behave {
namespace {

using test::Process;
using test::SerialClient;
using ::testing::HasSubstr;
using namespace std::chrono_literals;
using SteadyClock = std::chrono::steady_clock;

std::string world(const std::string& name) {
  return std::string(BEHAVE_SOURCE_DIR) + "/config/worlds/" + name + ".toml";
}

struct Served {
  explicit Served(std::vector<std::string> extra = {})
      : dir(test::scratch_dir()), link(dir + "/create2") {
    std::vector<std::string> argv{BEHAVE_SIM_BIN,      "serve",  "--world",
                                  world("seed-arena"), "--link", link};
    argv.insert(argv.end(), extra.begin(), extra.end());
    sim = std::make_unique<Process>(argv);
    device_line = sim->read_line(10s);
  }
  ~Served() { std::filesystem::remove_all(dir); }
  std::string dir, link;
  std::unique_ptr<Process> sim;
  std::optional<std::string> device_line;
};

void start_stream(SerialClient& port, const std::vector<std::uint8_t>& ids) {
  for (const auto& bytes : {oi::encode_start(), oi::encode_safe(), oi::encode_stream(ids)})
    port.write(bytes);
}

// Frames completed in `window`, with the time each one's last byte arrived.
std::vector<SteadyClock::time_point> frame_times(SerialClient& port, oi::StreamParser& parser,
                                                 std::chrono::milliseconds window) {
  std::vector<SteadyClock::time_point> times;
  const auto end = SteadyClock::now() + window;
  while (SteadyClock::now() < end) {
    const auto bytes = port.read(20ms);
    const auto now = SteadyClock::now();
    const auto frames = parser.feed(bytes).size();  // feed once: it consumes the bytes
    times.insert(times.end(), frames, now);
  }
  return times;
}

TEST(SimServe, PrintsExactlyOneDeviceLineAndLinksTheSlave) {
  Served served;
  ASSERT_TRUE(served.device_line);
  EXPECT_EQ(*served.device_line, "device: " + served.link);
  EXPECT_TRUE(std::filesystem::is_symlink(served.link));
  EXPECT_THAT(std::filesystem::read_symlink(served.link).string(), HasSubstr("/dev/pts/"));
  EXPECT_FALSE(served.sim->read_line(300ms));  // nothing more on stdout
}

TEST(SimServe, StreamsEveryFifteenMillisecondsOnThePty) {
  Served served;
  SerialClient port(served.link);
  ASSERT_TRUE(port.is_open());
  const std::vector<std::uint8_t> ids{100};
  start_stream(port, ids);
  oi::StreamParser parser(ids);
  const auto times = frame_times(port, parser, 3s);
  ASSERT_GT(times.size(), 150U);
  // The count over 3 s, not each period: a loaded machine delays a frame and then sends two
  // close together, but the stream keeps its rate (66.7 a second, 200 in 3 s).
  const double mean =
      std::chrono::duration<double, std::milli>(times.back() - times.front()).count() /
      static_cast<double>(times.size() - 1);
  EXPECT_NEAR(mean, 15.0, 1.5);
  EXPECT_EQ(parser.stats().checksum_errors, 0U);
}

// With a USB adapter's 16 ms latency timer and the request's own wire time, a one-byte query
// reply cannot reach the host sooner than 16 ms + three bytes' wire time after the request
// (what broke a client that flushed its input right after each request).
TEST(SimServe, AQueryReplyTakesTheWireBothWaysAndTheAdaptersLatency) {
  Served served({"--wire-both-ways", "--adapter-latency-ms", "16"});
  SerialClient port(served.link);
  ASSERT_TRUE(port.is_open());
  port.write(oi::encode_start());
  port.read(100ms);  // nothing is sent back for Start; let it settle
  for (int i = 0; i < 5; ++i) {
    const auto asked = SteadyClock::now();
    port.write(oi::encode_sensors(35));  // the OI mode: one byte back
    const auto reply = port.read(2s, 1);
    const auto answered = SteadyClock::now();
    ASSERT_EQ(reply.size(), 1U) << "query " << i;
    EXPECT_EQ(reply[0], 1);  // Passive
    const double floor_ms = 16.0 + 3 * 1000.0 / 11520.0;
    const double took_ms = std::chrono::duration<double, std::milli>(answered - asked).count();
    EXPECT_GE(took_ms, floor_ms);
  }
}

TEST(SimServe, SigtermStopsItWritesTheSvgAndRemovesTheLink) {
  const auto dir = test::scratch_dir();
  Served served({"--svg", dir + "/path.svg"});
  ASSERT_TRUE(served.device_line);
  served.sim->signal(SIGTERM);
  EXPECT_EQ(served.sim->wait_exit(10s), 0);
  EXPECT_FALSE(std::filesystem::exists(served.link));
  std::ifstream svg(dir + "/path.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("<svg"));
  EXPECT_THAT(text, HasSubstr("</svg>"));
  std::filesystem::remove_all(dir);
}

TEST(SimServe, UnplugRemovesTheDeviceAndReplugRestoresItAtTheSamePath) {
  Served served({"--unplug-at", "1.0", "--unplug-for", "1.0"});
  SerialClient port(served.link);
  ASSERT_TRUE(port.is_open());
  const std::vector<std::uint8_t> ids{7};
  start_stream(port, ids);
  EXPECT_TRUE(port.wait_for_hangup(10s));
  EXPECT_TRUE(test::wait_for_path(served.link, false, 10s)) << "the device is still there";
  EXPECT_TRUE(test::wait_for_path(served.link, true, 10s));
  // The robot kept its power: after the replug it answers a fresh start-up.
  SerialClient again(served.link);
  ASSERT_TRUE(again.is_open());
  start_stream(again, ids);
  oi::StreamParser parser(ids);
  EXPECT_FALSE(frame_times(again, parser, 500ms).empty());
}

TEST(SimServe, FaultOptionsReachTheWire) {
  Served served({"--chatter-lines-per-s", "20", "--corrupt-checksum-probability", "0.2"});
  SerialClient port(served.link);
  const std::vector<std::uint8_t> ids{7, 35};
  start_stream(port, ids);
  oi::StreamParser parser(ids);
  frame_times(port, parser, 2s);
  EXPECT_GT(parser.stats().checksum_errors, 0U);
  EXPECT_GT(parser.stats().bytes_skipped, 0U);
  EXPECT_GT(parser.stats().frames, 50U);
}

TEST(SimServe, NoPacingSendsAsFastAsThePtyTakes) {
  Served served({"--no-pacing", "--speed", "4"});
  SerialClient port(served.link);
  const std::vector<std::uint8_t> ids{100};
  start_stream(port, ids);
  oi::StreamParser parser(ids);
  const auto times = frame_times(port, parser, 3s);
  // Paced at 115200 8N1, the 84-byte frames of packet 100 could come at most 137 a second:
  // 411 in 3 s. Unpaced at four times the speed there are 800; ask for clearly more than
  // the wire allows, not for the exact rate a loaded machine may miss.
  EXPECT_GT(times.size(), 500U);
}

// The echo names the speed a host set when it claimed the device. A host sets the speed
// after it takes the device (TIOCEXCL) and before it writes, so the claim is echoed when it
// first writes: echoed at the claim itself, it raced the host's tcsetattr.
TEST(SimServe, AClaimIsEchoedWithTheSpeedTheHostSetBeforeItsFirstWrite) {
  Served served({"--echo"});
  ASSERT_TRUE(served.device_line);
  const int fd = ::open(served.link.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ioctl(fd, TIOCEXCL), 0);
  EXPECT_FALSE(served.sim->read_line(300ms)) << "claimed before the host set its speed";
  termios tio{};
  ASSERT_EQ(::tcgetattr(fd, &tio), 0);
  ::cfmakeraw(&tio);
  ::cfsetispeed(&tio, B19200);
  ::cfsetospeed(&tio, B19200);
  ASSERT_EQ(::tcsetattr(fd, TCSANOW, &tio), 0);
  const auto start = oi::encode_start();
  ASSERT_EQ(::write(fd, start.data(), start.size()), static_cast<ssize_t>(start.size()));
  std::optional<std::string> line;
  while ((line = served.sim->read_line(10s)) && line->find("host_claimed") == std::string::npos) {
  }
  ASSERT_TRUE(line);
  EXPECT_THAT(*line, HasSubstr("baud=19200"));
  ASSERT_EQ(::ioctl(fd, TIOCNXCL), 0);  // as behaved lets the device go
  while ((line = served.sim->read_line(10s)) && line->find("host_released") == std::string::npos) {
  }
  EXPECT_TRUE(line) << "the release was not echoed";
  ::close(fd);
}

TEST(SimServe, ABadWorldIsRefusedWithItsPosition) {
  const auto dir = test::scratch_dir();
  std::ofstream(dir + "/bad.toml") << "[[start]]\nx_mm = 1\ny_mm = 1\nheading_deg = 0\nbogus = 1\n";
  Process sim({BEHAVE_SIM_BIN, "serve", "--world", dir + "/bad.toml", "--link", dir + "/tty"});
  EXPECT_EQ(sim.wait_exit(10s), 1);
  EXPECT_THAT(sim.stderr_text(), HasSubstr(dir + "/bad.toml:5:1: start[0].bogus: unknown key"));
  std::filesystem::remove_all(dir);
}

TEST(SimServe, UsageErrorsExitWithTwo) {
  Process sim({BEHAVE_SIM_BIN, "serve", "--speed", "fast"});
  EXPECT_EQ(sim.wait_exit(10s), 2);
}

}  // namespace
}  // namespace behave
