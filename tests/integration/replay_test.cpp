// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Record and replay: behavectl records a live run against the simulator; behave-sim replay
// serves its robot bytes on a pty to a raw OI client (as libcreate opens the robot) and to a
// second behaved, which runs on them as it ran live.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "behave/oi/recording.hpp"
#include "support/daemon_rig.hpp"

namespace behave {
namespace {

using test::DaemonRig;
using test::Process;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

std::vector<oi::Record> read_recording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  oi::RecordingDecoder decoder;
  auto records = decoder.feed(bytes);
  EXPECT_EQ(decoder.finish(), "") << path;
  return records;
}

std::vector<oi::Record> of_kind(const std::vector<oi::Record>& records, oi::RecordKind kind) {
  std::vector<oi::Record> out;
  for (const auto& r : records)
    if (r.kind == kind) out.push_back(r);
  return out;
}

// behavectl record for `seconds` against the daemon on `socket`.
void record(const std::string& socket, const std::string& file, const std::string& seconds) {
  Process ctl({BEHAVE_CTL_BIN, "--socket", socket, "record", file, "--duration", seconds});
  ASSERT_EQ(ctl.wait_exit(30s), 0) << ctl.stderr_text();
}

// A live run of the scripted drive behaviour on the simulator, recorded for 2 s.
std::string record_a_live_run(DaemonRig& rig) {
  rig.start_daemon(rig.write_config(test::scripted_behaviour("drive", 100, 100)));
  EXPECT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  EXPECT_TRUE(rig.wait_for([](const test::Rx& rx) { return rx.op == 145 && rx.data[1] == 100; }));
  const auto file = rig.dir() + "/live.bhr";
  record(rig.socket_path(), file, "2");
  return file;
}

// A raw OI client, as libcreate opens the robot: 115200 8N1 raw, Start, Safe, then reads.
class RawOiClient {
 public:
  explicit RawOiClient(const std::string& device) {
    fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY);
    if (fd_ < 0) return;
    termios tio{};
    ::tcgetattr(fd_, &tio);
    ::cfmakeraw(&tio);
    ::cfsetspeed(&tio, B115200);
    ::tcsetattr(fd_, TCSANOW, &tio);
    const std::uint8_t start_safe[] = {128, 131};
    [[maybe_unused]] auto n = ::write(fd_, start_safe, sizeof start_safe);
  }
  ~RawOiClient() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool opened() const { return fd_ >= 0; }
  // Everything until the player closes the pty (EOF or EIO), within `limit`.
  std::vector<std::uint8_t> read_to_end(std::chrono::seconds limit) {
    std::vector<std::uint8_t> out;
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 200) <= 0) continue;
      std::uint8_t buffer[1024];
      const auto n = ::read(fd_, buffer, sizeof buffer);
      if (n <= 0) break;
      if (out.empty()) first_byte_at = std::chrono::steady_clock::now();
      out.insert(out.end(), buffer, buffer + n);
      last_byte_at = std::chrono::steady_clock::now();
    }
    return out;
  }
  std::chrono::steady_clock::time_point first_byte_at{}, last_byte_at{};

 private:
  int fd_ = -1;
};

TEST(SimReplay, ARawOiClientGetsTheRecordedBytesExactlyAndNoSoonerThanRecorded) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto file = record_a_live_run(rig);
  const auto from_robot = of_kind(read_recording(file), oi::RecordKind::from_robot);
  ASSERT_GT(from_robot.size(), 100U);
  std::vector<std::uint8_t> recorded;
  for (const auto& r : from_robot)
    recorded.insert(recorded.end(), r.payload.begin(), r.payload.end());
  const auto span = from_robot.back().at - from_robot.front().at;

  const auto link = rig.dir() + "/replayed";
  Process player({BEHAVE_SIM_BIN, "replay", file, "--link", link});
  ASSERT_TRUE(player.read_line(10s));  // "behave-sim replay: ... on LINK"
  RawOiClient client(link);
  ASSERT_TRUE(client.opened());
  const auto served = client.read_to_end(30s);
  EXPECT_EQ(player.wait_exit(10s), 0) << player.stderr_text();
  EXPECT_EQ(served.size(), recorded.size());
  const auto differ = std::mismatch(served.begin(), served.end(), recorded.begin(), recorded.end());
  EXPECT_TRUE(served == recorded) << "first difference at byte " << (differ.first - served.begin());
  EXPECT_TRUE(differ.second == recorded.end());
  // The pace is the recording's: never sooner (it may be later on a loaded machine).
  EXPECT_GE(client.last_byte_at - client.first_byte_at, span - 20ms);
  const auto summary = player.read_line(5s);
  ASSERT_TRUE(summary);
  EXPECT_THAT(*summary, HasSubstr("(" + std::to_string(recorded.size()) + " bytes)"));
  EXPECT_THAT(*summary, HasSubstr("the host sent 2 bytes"));  // Start and Safe, counted
}

TEST(SimReplay, BehavedRunsOnAReplayAndDecidesAsItDidLive) {
  DaemonRig live(test::shipped_world("seed-arena"));
  const auto file = record_a_live_run(live);
  const auto recorded = read_recording(file);
  const auto live_decisions = of_kind(recorded, oi::RecordKind::decision);
  const auto live_frames = of_kind(recorded, oi::RecordKind::from_robot);

  DaemonRig again(test::shipped_world("seed-arena"));
  const auto link = again.dir() + "/replayed";
  Process player({BEHAVE_SIM_BIN, "replay", file, "--link", link});
  ASSERT_TRUE(player.read_line(10s));
  again.start_daemon(again.write_config(test::scripted_behaviour("drive", 100, 100)),
                     {"--device", link});
  ASSERT_TRUE(test::wait_for_path(again.socket_path(), true, 10s));
  const auto replayed_file = again.dir() + "/replayed.bhr";
  record(again.socket_path(), replayed_file, "4");
  EXPECT_EQ(player.wait_exit(10s), 0) << player.stderr_text();
  const auto replayed = read_recording(replayed_file);
  // The recorded robot's bytes reached the second daemon in full, in order.
  std::vector<std::uint8_t> sent, got;
  for (const auto& r : live_frames)
    sent.insert(sent.end(), r.payload.begin(), r.payload.end());
  for (const auto& r : of_kind(replayed, oi::RecordKind::from_robot))
    got.insert(got.end(), r.payload.begin(), r.payload.end());
  // (It began recording once its socket was up, after the replay had begun.)
  ASSERT_GT(got.size(), sent.size() / 2);
  const std::string all(sent.begin(), sent.end()), middle(got.begin() + 200, got.end() - 200);
  EXPECT_NE(all.find(middle), std::string::npos) << "the replayed daemon read bytes never recorded";
  // And on those frames it decided as the live daemon did, tick for tick once it had the
  // evidence the mode needs.
  std::size_t same = 0;
  for (const auto& d : of_kind(replayed, oi::RecordKind::decision))
    same += std::string(d.text()).starts_with("auto drive scripted - 100.0 100.0 1 ");
  EXPECT_GE(same + 10, live_decisions.size());
}

}  // namespace
}  // namespace behave
