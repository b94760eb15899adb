// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Record and replay: behavectl records a live run against the simulator; behave-sim replay
// serves its robot bytes on a pty to a raw OI client (as libcreate opens the robot) and to a
// second behaved, which runs on them as it ran live.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/inotify.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>

#include "behave/oi/frame_digest.hpp"
#include "behave/oi/recording.hpp"
#include "behave/oi/sensor_stream.hpp"
#include "support/daemon_rig.hpp"
#include "support/recording_file.hpp"

namespace behave {
namespace {

using test::DaemonRig;
using test::Process;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

// A recording that must read to its end.
std::vector<oi::Record> read_recording(const std::string& path) {
  std::string ended;
  auto records = test::read_recording(path, ended);
  EXPECT_EQ(ended, "") << path;
  return records;
}

using test::of_kind;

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
  const auto recorded = test::robot_bytes(from_robot);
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

// --speed 8: the same bytes, served eight times faster than recorded, and never sooner.
TEST(SimReplay, AtSpeedEightTheSameBytesComeAtAnEighthOfTheRecordedPace) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto file = record_a_live_run(rig);
  const auto from_robot = of_kind(read_recording(file), oi::RecordKind::from_robot);
  ASSERT_GT(from_robot.size(), 100U);
  const auto recorded = test::robot_bytes(from_robot);
  const auto span = from_robot.back().at - from_robot.front().at;
  const auto link = rig.dir() + "/replayed";
  Process player({BEHAVE_SIM_BIN, "replay", file, "--link", link, "--speed", "8"});
  ASSERT_TRUE(player.read_line(10s));
  RawOiClient client(link);
  ASSERT_TRUE(client.opened());
  const auto served = client.read_to_end(30s);
  EXPECT_EQ(player.wait_exit(10s), 0) << player.stderr_text();
  EXPECT_TRUE(served == recorded);
  EXPECT_GE(client.last_byte_at - client.first_byte_at, span / 8 - 20ms);
  // At speed 1 a 2 s recording takes 2 s; eight times faster it must end well before that
  // (a loaded machine may stretch it, never past the pace of speed 1).
  EXPECT_LT(client.last_byte_at - client.first_byte_at, span);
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
  const auto sent = test::robot_bytes(live_frames);
  const auto got = test::robot_bytes(replayed);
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

// The shipped config and plugins, as a robot runs them, with `seed` and the start in auto.
std::string shipped_config(const std::string& dir, int seed) {
  std::ifstream in(std::string(BEHAVE_SOURCE_DIR) + "/config/behaved.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string config = text.str();
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"^seed = 0", "seed = " + std::to_string(seed)},
           {"^start_mode = \"idle\"", "start_mode = \"auto\""},
           {"^realtime_priority = 50", "realtime_priority = 0"},
           {"^lock_memory = true", "lock_memory = false"},
           {"^state_dir = \"\"", "state_dir = \"" + dir + "/state\""}})
    config = std::regex_replace(config, std::regex(from, std::regex::multiline), to);
  const auto path = dir + "/behaved.toml";
  std::ofstream(path) << config;
  return path;
}

std::vector<std::string> sim_run(const std::vector<std::string>& args, int& code) {
  std::vector<std::string> argv{BEHAVE_SIM_BIN, "run"};
  argv.insert(argv.end(), args.begin(), args.end());
  Process run(argv);
  std::vector<std::string> lines;
  while (auto line = run.read_line(120s))
    lines.push_back(*line);
  code = run.wait_exit(30s).value_or(-1);
  return lines;
}

TEST(SimReplay, ARecordedTrialReplaysInLockstepWithEveryDecisionTheSame) {
  const auto dir = test::scratch_dir();
  const auto config = shipped_config(dir, 4);
  int code = -1;
  sim_run({"--world", std::string(BEHAVE_SOURCE_DIR) + "/config/worlds/room.toml", "--config",
           config, "--plugin-dir", BEHAVE_SHIPPED_PLUGIN_DIR, "--trials", "1", "--seed", "4",
           "--time-limit", "30", "--hold", "2", "--record", dir},
          code);
  ASSERT_EQ(code, 0);
  const auto replayed = sim_run({"--replay", dir + "/trial-4.bhr", "--config", config,
                                 "--plugin-dir", BEHAVE_SHIPPED_PLUGIN_DIR, "--json"},
                                code);
  EXPECT_EQ(code, 0);
  ASSERT_EQ(replayed.size(), 1U);
  const auto report = nlohmann::json::parse(replayed[0]);
  EXPECT_GT(report["decisions"].get<int>(), 1000);  // 30 s at 66.7 Hz, or to the dock
  EXPECT_EQ(report["same"], report["decisions"]);
  std::filesystem::remove_all(dir);
}

// Waits (inotify on the file, bounded) until `path` holds a byte: a recorder has its first
// records.
bool wait_for_bytes(const std::string& path, std::chrono::milliseconds timeout) {
  if (!test::wait_for_path(path, true, timeout)) return false;
  const int watch = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  ::inotify_add_watch(watch, path.c_str(), IN_MODIFY);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool written = false;
  while (!(written = std::filesystem::file_size(path) > 0)) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd p{watch, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) break;
    char events[4096];
    while (::read(watch, events, sizeof events) > 0) {
    }
  }
  ::close(watch);
  return written;
}

// A recording begun before the robot was plugged in holds the start-up Query List and its
// reply: the lockstep replay awaits the reply as the daemon did, so its first drive, on the
// reply, is replayed too, and every decision is the same.
TEST(SimReplay, ARecordingFromStartUpReplaysTheQueryReplyAsTheDaemonTookIt) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto config = rig.write_config(test::scripted_behaviour("drive", 100, 100));
  const auto later = rig.dir() + "/plugged-in-later";
  rig.start_daemon(config, {"--device", later});
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  const auto file = rig.dir() + "/from-start.bhr";
  Process recorder(
      {BEHAVE_CTL_BIN, "--socket", rig.socket_path(), "record", file, "--duration", "3"});
  ASSERT_TRUE(wait_for_bytes(file, 10s)) << recorder.stderr_text();  // recording, no robot yet
  std::filesystem::create_symlink(rig.dir() + "/create2", later);
  ASSERT_EQ(recorder.wait_exit(30s), 0) << recorder.stderr_text();
  const auto recorded = read_recording(file);
  const auto commands = of_kind(recorded, oi::RecordKind::to_robot);
  ASSERT_TRUE(std::any_of(commands.begin(), commands.end(), [](const oi::Record& r) {
    return !r.payload.empty() && r.payload[0] == 149;
  })) << "the recording began after the start-up query";
  int code = -1;
  const auto replayed = sim_run(
      {"--replay", file, "--config", config, "--plugin-dir", BEHAVE_TEST_PLUGIN_DIR, "--json"},
      code);
  ASSERT_EQ(replayed.size(), 1U);
  const auto report = nlohmann::json::parse(replayed[0]);
  EXPECT_GT(report["decisions"].get<int>(), 100);
  // The first drive, decided on the reply, is decided again. A later tick of a live
  // recording may differ: a frame that lands while a deadline tick runs is recorded before
  // that tick's decision, and the replay steps on it a tick early (1 in 203, once in CI).
  const auto decisions = of_kind(recorded, oi::RecordKind::decision);
  const auto first_drive = std::find_if(decisions.begin(), decisions.end(), [](const auto& d) {
    return std::string(d.text()).starts_with("auto drive scripted");
  });
  ASSERT_NE(first_drive, decisions.end());
  const int first_drive_tick = static_cast<int>(first_drive - decisions.begin()) + 1;
  for (const auto& difference : report["differences"])
    EXPECT_NE(difference["tick"].get<int>(), first_drive_tick) << replayed[0];
  EXPECT_GE(report["same"].get<int>() + 3, report["decisions"].get<int>()) << replayed[0];
}

TEST(SimReplay, ABehaviourChangedSinceTheRecordingShowsWhereItsDecisionsDiffer) {
  const auto dir = test::scratch_dir();
  const auto config = shipped_config(dir, 4);
  int code = -1;
  sim_run({"--world", std::string(BEHAVE_SOURCE_DIR) + "/config/worlds/room.toml", "--config",
           config, "--plugin-dir", BEHAVE_SHIPPED_PLUGIN_DIR, "--trials", "1", "--seed", "4",
           "--time-limit", "20", "--hold", "2", "--record", dir},
          code);
  ASSERT_EQ(code, 0);
  // Today's wall follower drives slower than the recorded one.
  std::ifstream in(config);
  std::stringstream text;
  text << in.rdbuf();
  const auto slower = dir + "/slower.toml";
  std::ofstream(slower) << std::regex_replace(
      text.str(), std::regex("^speed_mm_s = 300", std::regex::multiline), "speed_mm_s = 150");
  const auto lines = sim_run({"--replay", dir + "/trial-4.bhr", "--config", slower, "--plugin-dir",
                              BEHAVE_SHIPPED_PLUGIN_DIR},
                             code);
  EXPECT_EQ(code, 1);
  ASSERT_GE(lines.size(), 2U);
  EXPECT_THAT(lines[0],
              ::testing::MatchesRegex("replayed [0-9]+ decisions of .* the same \\([0-9.]+%\\)"));
  EXPECT_THAT(lines[1],
              ::testing::ContainsRegex(
                  "tick [0-9]+ at [0-9.]+ s: recorded 'auto wall_following .*', now 'auto "
                  "wall_following .*'"));
  std::filesystem::remove_all(dir);
}

// The digest of the frame each decision was taken on, and the decision without its frame
// time, in order: one per frame (a tick without a new frame is passed over).
std::vector<std::pair<std::uint64_t, std::string>> decisions_by_frame(
    const std::vector<oi::Record>& records) {
  const auto meta = nlohmann::json::parse(records.front().text());
  oi::SensorStream stream(oi::stream_request(
      meta["stream_packets"].get<std::vector<std::uint8_t>>(), meta["stream_copies"].get<int>()));
  std::map<std::int64_t, std::uint64_t> digest_at;
  std::vector<std::pair<std::uint64_t, std::string>> out;
  std::int64_t last_frame = -1;
  for (const auto& r : records) {
    if (r.kind == oi::RecordKind::from_robot)
      stream.feed(r.payload, TimePoint(r.at), [&](const SensorFrame& f) {
        digest_at[f.stamp.time_since_epoch().count()] = oi::frame_digest(stream.handed_on());
      });
    if (r.kind != oi::RecordKind::decision) continue;
    const std::string text(r.text());
    const auto frame_ns = std::stoll(text.substr(text.rfind(' ') + 1));
    const auto digest = digest_at.find(frame_ns);
    if (frame_ns == last_frame || digest == digest_at.end()) continue;
    last_frame = frame_ns;
    out.emplace_back(digest->second, text.substr(0, text.rfind(' ')));
  }
  return out;
}

// A decision's choice (mode, behaviour, action, veto, whether the drive was sent) and its
// wheel speeds.
struct Choice {
  std::string what;
  double left_mm_s = 0, right_mm_s = 0;
};
Choice choice_of(const std::string& decision) {
  std::istringstream in(decision);
  std::string mode, behaviour, action, veto;
  int sent = 0;
  Choice c;
  in >> mode >> behaviour >> action >> veto >> c.left_mm_s >> c.right_mm_s >> sent;
  c.what = mode + ' ' + behaviour + ' ' + action + ' ' + veto + ' ' + std::to_string(sent);
  return c;
}

// The round trip: a simulator run's recording served to the real daemon on a pty, recorded
// again there; on every frame they both took, behaved decided what the lockstep run did.
TEST(SimReplay, ASimulatorRunReplayedIntoBehavedGetsTheSameDecisions) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto config = shipped_config(rig.dir(), 6);
  int code = -1;
  sim_run({"--world", std::string(BEHAVE_SOURCE_DIR) + "/config/worlds/room.toml", "--config",
           config, "--plugin-dir", BEHAVE_SHIPPED_PLUGIN_DIR, "--trials", "1", "--seed", "6",
           "--time-limit", "8", "--hold", "1", "--record", rig.dir()},
          code);
  ASSERT_EQ(code, 0);
  const auto link = rig.dir() + "/replayed";
  Process player({BEHAVE_SIM_BIN, "replay", rig.dir() + "/trial-6.bhr", "--link", link});
  ASSERT_TRUE(player.read_line(10s));
  rig.start_daemon(config, {"--device", link, "--socket", rig.socket_path(), "--plugin-dir",
                            BEHAVE_SHIPPED_PLUGIN_DIR});
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  record(rig.socket_path(), rig.dir() + "/behaved.bhr", "10");
  EXPECT_EQ(player.wait_exit(10s), 0) << player.stderr_text();
  const auto lockstep = decisions_by_frame(read_recording(rig.dir() + "/trial-6.bhr"));
  const auto live = decisions_by_frame(read_recording(rig.dir() + "/behaved.bhr"));
  ASSERT_GT(live.size(), 300U);  // 8 s, less the moment before its socket was up
  // behaved's recording began a few frames in: line the two up on the first of its frames
  // that the lockstep run saw once only (a robot standing still sends the same frame again).
  std::map<std::uint64_t, int> seen;
  for (const auto& d : lockstep)
    ++seen[d.first];
  auto first =
      std::find_if(live.begin(), live.end(), [&](const auto& d) { return seen[d.first] == 1; });
  ASSERT_NE(first, live.end());
  auto at = std::find_if(lockstep.begin(), lockstep.end(),
                         [&](const auto& d) { return d.first == first->first; });
  ASSERT_GE(at - lockstep.begin(), first - live.begin());
  at -= first - live.begin();
  // Every choice is the same, and so are the wheel speeds, within 5 mm/s: the wall
  // follower's rates take the robot's frame interval, not the tick's measured period with
  // the host's wake jitter in it. That holds up to the first frame behaved passed over (its
  // control thread was late for it; it is in the lockstep run only). After it the two
  // histories differ by a frame: a filter missed a sample, and at a sensitive moment (the
  // turn onto a wall) that changed the wheels 80 frames later, or a choice. Those frames
  // are counted and shown, not required to match; the frames before must be 2.25 s at least.
  std::size_t compared = 0, same = 0, apart = 0, differ_after = 0;
  std::string first_difference;
  std::size_t passed_over = 0;
  std::optional<std::size_t> first_passed_over;
  // Frames behaved passed over are looked for up to 0.6 s ahead: a control thread starved for
  // longer than 3 frames (45 ms) on a loaded CI machine once put every later frame out of line.
  constexpr std::ptrdiff_t look_ahead = 40;
  const auto note = [&](std::size_t i, const std::string& expected) {
    if (std::count(first_difference.begin(), first_difference.end(), '\n') < 12)
      first_difference += "frame " + std::to_string(i) + ": lockstep " + expected + ", behaved '" +
                          live[i].second + "'\n";
  };
  for (std::size_t i = 0; i < live.size() && at != lockstep.end(); ++i) {
    const auto window_end = lockstep.end() - at > look_ahead ? at + look_ahead : lockstep.end();
    const auto found =
        std::find_if(at, window_end, [&](const auto& d) { return d.first == live[i].first; });
    if (found == window_end) {
      ++compared;
      note(i, "has no such frame");
      continue;
    }
    if (found != at) {
      passed_over += static_cast<std::size_t>(found - at);
      if (!first_passed_over) first_passed_over = i;
      at = found;
    }
    const auto& expected = *at++;
    const auto want = choice_of(expected.second), got = choice_of(live[i].second);
    const bool close = std::abs(want.left_mm_s - got.left_mm_s) <= 5.0 &&
                       std::abs(want.right_mm_s - got.right_mm_s) <= 5.0;
    const bool matches = want.what == got.what && close;
    if (first_passed_over) {
      differ_after += !matches;
      continue;
    }
    ++compared;
    if (matches) {
      ++same;
    } else {
      note(i, "'" + expected.second + "'");
    }
    apart += !close;
  }
  EXPECT_LE(passed_over, live.size() / 50) << "frames behaved passed over";
  std::printf(
      "%zu frames compared before behaved first passed over one (%s); %zu passed over, "
      "%zu frames after that differed\n",
      compared, first_passed_over ? std::to_string(*first_passed_over).c_str() : "none",
      passed_over, differ_after);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // Sanitized, behaved's steps take many times longer and its measured tick periods drift
  // from the lockstep's exact ones. That is enough to move a timed choice (seek or follow)
  // by a tick, and once the wall follower's state differs, the rest differs too: 17 of 523
  // frames differed in one CI run, and 436 of 487 beside the sanitized map test. Here the
  // run is for memory errors over the whole replay. The decisions must match exactly in
  // the release build (scripts/test runs it so).
  std::printf("sanitized: %zu of %zu decisions the same, %zu wheel pairs over 5 mm/s apart%s\n",
              same, compared, apart, first_difference.empty() ? "" : "; the first differences:");
  std::printf("%s", first_difference.c_str());
#else
  EXPECT_GE(compared, 150U) << "frames before behaved first passed over one";
  EXPECT_EQ(same, compared) << apart << " wheel pairs over 5 mm/s apart; the first differences:\n"
                            << first_difference;
#endif
}

}  // namespace
}  // namespace behave
