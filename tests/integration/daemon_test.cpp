// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The real behaved against the real behave-sim on a real pty, read off the wire.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>

#include <signal.h>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "behave/oi/packets.hpp"
#include "support/api_client.hpp"
#include "support/daemon_rig.hpp"
#include "support/scratch_file.hpp"

namespace behave {
namespace {

using test::DaemonRig;
using test::Rx;
using test::scripted_behaviour;
using test::shipped_world;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Not;
using namespace std::chrono_literals;

constexpr int op_start = 128, op_safe = 131, op_full = 132, op_stream = 148, op_query_list = 149,
              op_drive_direct = 145, op_stop = 173;

bool drives(const Rx& rx, std::vector<int> data) {
  return rx.op == op_drive_direct && rx.data == data;
}
bool is_zero_drive(const Rx& rx) {
  return drives(rx, {0, 0, 0, 0});
}

// Start, the drive mode, a Query List and the stream request go out together, so the robot
// is in Safe by the query's reply, which it answers at once: the first drive follows the
// reply. The stream is stalled here, so no frame ever comes and only the reply can be
// driven on, however loaded the machine (timing the drive against the first frame's slot
// failed once in CI, with the daemon 19 ms late on a busy machine).
TEST(Daemon, StartsTheRobotWithStartSafeAQueryAndTheStreamAndDrivesOnTheReply) {
  DaemonRig rig(shipped_world("seed-arena"), {"--stall-at", "0", "--stall-for", "600"});
  ASSERT_TRUE(rig.ready());
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 120), "behaved.toml",
                                    "stale_after_ms = 2000\n", "", "stream_timeout_ms = 10000\n"));
  const auto next_command = [&rig] {
    return rig.wait_for([](const Rx& rx) { return rx.op >= 0; });
  };
  const auto first = next_command();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->op, op_start);
  const auto second = next_command();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->op, op_safe);
  // The default list twice, each packet by its own id: N, then the ids.
  std::vector<int> expected{static_cast<int>(2 * oi::default_stream_packets.size())};
  for (int copy = 0; copy < 2; ++copy)
    expected.insert(expected.end(), oi::default_stream_packets.begin(),
                    oi::default_stream_packets.end());
  const auto query = next_command();
  ASSERT_TRUE(query);
  EXPECT_EQ(query->op, op_query_list);
  EXPECT_EQ(query->data, expected);
  const auto stream = next_command();
  ASSERT_TRUE(stream);
  EXPECT_EQ(stream->op, op_stream);
  EXPECT_EQ(stream->data, expected);
  // Zero drives may come first (a stop is repeated while not driving); the first moving
  // one comes with the robot in Safe, and no Start after it knocked it back to Passive.
  const auto next = rig.wait_for([](const Rx& rx) {
    return rx.op == op_start || (rx.op == op_drive_direct && !is_zero_drive(rx));
  });
  ASSERT_TRUE(next);
  EXPECT_EQ(next->op, op_drive_direct);
  EXPECT_EQ(next->mode, "safe");
}

// In idle nothing asks for a drive mode: Start, the query and the stream only.
TEST(Daemon, InIdleItSendsStartAndTheStreamButNoDriveMode) {
  DaemonRig rig(shipped_world("seed-arena"));
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 120), "behaved.toml",
                                    "start_mode = \"idle\"\n"));
  ASSERT_TRUE(rig.wait_for_op(op_start));
  const auto next = rig.wait_for([](const Rx& rx) { return rx.op >= 0; });
  ASSERT_TRUE(next);
  EXPECT_EQ(next->op, op_query_list);
  const auto after = rig.wait_for([](const Rx& rx) { return rx.op >= 0; });
  ASSERT_TRUE(after);
  EXPECT_EQ(after->op, op_stream);
}

TEST(Daemon, DrivesWhatTheWinningBehaviourProposesRightWheelFirst) {
  DaemonRig rig(shipped_world("seed-arena"));
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 120)));
  const auto drive = rig.wait_for([](const Rx& rx) { return drives(rx, {0, 120, 0, 100}); });
  ASSERT_TRUE(drive);
  EXPECT_EQ(drive->mode, "safe");
}

// Each frame wakes the control thread, which writes the drive itself; the robot gets every
// command whole: nothing the I/O thread writes (Start, the stream) cuts into one.
TEST(Daemon, TheControlThreadWakesOnEachFrameAndWritesItsDrivesWhole) {
  DaemonRig rig(shipped_world("seed-arena"));
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 120)));
  int drives_seen = 0;
  std::vector<int> strange;
  const auto hundredth = rig.wait_for([&](const Rx& rx) {
    if (!rx.event.empty()) return false;  // the simulator's own events, not commands
    if (rx.op == op_drive_direct) ++drives_seen;
    const bool known = rx.op == op_start || rx.op == op_safe || rx.op == op_full ||
                       rx.op == op_query_list || rx.op == op_stream || rx.op == op_drive_direct;
    if (!known || (rx.op == op_drive_direct && rx.data.size() != 4)) strange.push_back(rx.op);
    return drives_seen == 100;
  });
  ASSERT_TRUE(hundredth);
  EXPECT_THAT(strange, IsEmpty());
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  const auto stats = c.request({{"class", "stats"}});
  ASSERT_TRUE(stats);
  const auto& loop = (*stats)["loop"];
  EXPECT_GT(loop["frame_wakes"].get<int>(), 50) << loop.dump();
  EXPECT_GT(loop["commands"]["written_by_control"].get<int>(), 50) << loop.dump();
}

// The order, not the latency (a loaded machine stretches that; it is not a test's to time):
// once the stream stalls, the next drive command stops the robot, nothing moves it until
// frames come again, and then it drives again.
TEST(Daemon, AStalledStreamStopsTheRobotUntilFramesResume) {
  DaemonRig rig(shipped_world("seed-arena"), {"--stall-at", "3", "--stall-for", "2"});
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100), "behaved.toml",
                                    "stale_after_ms = 30\n"));
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
  // The first drive command taken after the stall began (frames then stop at t = 3.0).
  const auto first =
      rig.wait_for([](const Rx& rx) { return rx.t >= 3.0 + 0.015 && rx.op == op_drive_direct; });
  ASSERT_TRUE(first) << rig.sim().last_error() << "\n" << rig.daemon().stderr_text();
  const auto stop = first && is_zero_drive(*first)
                        ? first
                        : rig.wait_for([](const Rx& rx) { return is_zero_drive(rx); });
  ASSERT_TRUE(stop);
  const auto moved = rig.wait_for(
      [](const Rx& rx) { return rx.op == op_drive_direct && !is_zero_drive(rx); }, 15s);
  ASSERT_TRUE(moved) << "it never drove again";
  EXPECT_GE(moved->t, 5.0) << "moved at t=" << moved->t << " with no fresh frame";
}

TEST(Daemon, UnplugAndReplugReconnectsAndReinitialises) {
  DaemonRig rig(shipped_world("seed-arena"), {"--unplug-at", "2", "--unplug-for", "1"});
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100)));
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
  const auto start =
      rig.wait_for([](const Rx& rx) { return rx.t >= 3.0 && rx.op == op_start; }, 20s);
  ASSERT_TRUE(start);
  ASSERT_TRUE(rig.wait_for_op(op_safe));  // sent with Start, before the stream request
  ASSERT_TRUE(rig.wait_for_op(op_stream));
  EXPECT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
  EXPECT_THAT(rig.daemon().stderr_text(), HasSubstr("link down"));
}

// Away for 5 s, longer than the backoff's ceiling: the daemon still opens the device as
// soon as it is back, because it waits for it with inotify instead of polling.
TEST(Daemon, AfterALongUnplugItReconnectsWithinASecondOfTheReplug) {
  DaemonRig rig(shipped_world("seed-arena"), {"--unplug-at", "2", "--unplug-for", "5"});
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100)));
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
  const auto start =
      rig.wait_for([](const Rx& rx) { return rx.t >= 7.0 && rx.op == op_start; }, 30s);
  ASSERT_TRUE(start) << rig.daemon().stderr_text();
  EXPECT_LE(start->t - 7.0, 1.0);
  EXPECT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
}

TEST(Daemon, SigtermWritesZeroDriveStartStopAndExitsZero) {
  DaemonRig rig(shipped_world("seed-arena"));
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100)));
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 0);
  ASSERT_TRUE(rig.wait_for_op(op_stop, 5s));
  const auto& seen = rig.seen();
  ASSERT_GE(seen.size(), 3U);
  const auto n = seen.size();
  EXPECT_TRUE(is_zero_drive(seen[n - 3]));
  EXPECT_EQ(seen[n - 2].op, op_start);
  EXPECT_EQ(seen[n - 1].op, op_stop);
  EXPECT_EQ(seen[n - 1].mode, "off");
}

// A 3 m box world in a scratch file: its name, then its dock, start and anything else, in
// the world format.
std::string box_world(const std::string& name, const std::string& rest) {
  return test::scratch_file(name, "name = \"" + name +
                                      "\"\n[[wall]]\npoints = [[0, 0], [3000, 0], [3000, 3000], "
                                      "[0, 3000], [0, 0]]\n" +
                                      rest);
}

// The dock on the south wall and the robot 250 mm out, facing it squarely.
std::string dock_ahead_world() {
  return box_world("dock-ahead",
                   "[dock]\nx_mm = 1500\ny_mm = 0\nheading_deg = 90\n"
                   "[[start]]\nx_mm = 1500\ny_mm = 520\nheading_deg = -90\n");
}

TEST(Daemon, OnPoweredDockContactsItStopsAndNeverSendsSafeOrFullWhileCharging) {
  const auto world = dock_ahead_world();
  DaemonRig rig(world);
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 80, 80)));
  ASSERT_TRUE(rig.wait_for_event("dock_contact", 20s));
  ASSERT_TRUE(rig.wait_for_event("charging", 10s));
  // For the next few seconds on the charger: no Safe, no Full, no motion.
  const auto offending = rig.wait_for(
      [](const Rx& rx) {
        return rx.op == op_safe || rx.op == op_full ||
               (rx.op == op_drive_direct && !is_zero_drive(rx));
      },
      4s);
  EXPECT_FALSE(offending) << "op " << offending->op << " at t=" << offending->t;
  EXPECT_THAT(rig.daemon().stderr_text(), HasSubstr("docked"));
}

// The daemon's mode, polled until it is `wanted` (it needs three frames to agree) or 5 s
// pass; the last one seen ("" if no status came).
std::string mode_once(test::ApiClient& c, const std::string& wanted) {
  std::string mode;
  for (int i = 0; i < 100 && mode != wanted; ++i) {
    const auto status = c.request({{"class", "status"}});
    if (!status) return "";
    mode = (*status)["mode"];
    if (mode != wanted) c.receive(50ms);  // a bounded wait on the socket between polls
  }
  return mode;
}

// Started in auto while already on the contacts: Safe goes out with Start before any frame
// is seen; the OI drops it back to Passive on the powered charger, and the daemon, seeing
// the contacts, goes docked without a single moving drive.
TEST(Daemon, StartedInAutoOnTheDockItGoesDockedWithoutMoving) {
  DaemonRig rig(box_world("on-dock",
                          "[dock]\nx_mm = 1500\ny_mm = 0\nheading_deg = 90\n"
                          "[[start]]\nx_mm = 1500\ny_mm = 270\nheading_deg = -90\n"));
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 80, 80)));
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  EXPECT_EQ(mode_once(c, "docked"), "docked");
  const auto moved =
      rig.wait_for([](const Rx& rx) { return rx.op == op_drive_direct && !is_zero_drive(rx); }, 3s);
  EXPECT_FALSE(moved) << "moving drive at t=" << moved->t;
}

// A behaviour that drives on at a stair edge: the safety filter after arbitration forbids
// moving towards the cliff, and says so in STATUS (`vetoed_by`) and in STATS.
TEST(Daemon, ACliffAheadIsVetoedAndTheVetoShowsInStatusAndStats) {
  DaemonRig rig(box_world("cliff-ahead",
                          "[[cliff]]\npoints = [[0, 1800], [3000, 1800], [3000, 3000], [0, 3000]]\n"
                          "[dock]\nx_mm = 2900\ny_mm = 200\nheading_deg = 180\n"
                          "[[start]]\nx_mm = 1500\ny_mm = 1200\nheading_deg = 90\n"));
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100)));
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  ASSERT_TRUE(c.send({{"class", "watch"}, {"rate_hz", 66}}));
  std::optional<nlohmann::json> vetoed;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!vetoed && std::chrono::steady_clock::now() < deadline) {
    auto m = c.receive_class("STATUS", 1s);
    if (m && (*m)["vetoed_by"] == "cliff") vetoed = m;
  }
  ASSERT_TRUE(vetoed) << rig.daemon().stderr_text();
  EXPECT_LE((*vetoed)["drive"]["left_mm_s"].get<double>(), 0.0);  // nothing towards the edge
  test::ApiClient s(rig.socket_path());
  ASSERT_TRUE(s.receive_class("VERSION"));
  const auto stats = s.request({{"class", "stats"}});
  ASSERT_TRUE(stats);
  EXPECT_GT((*stats)["loop"]["vetoes"]["cliff"].get<int>(), 0);
  EXPECT_FALSE(rig.wait_for_event("fell", 2s));
}

// Seconds between STATUS's "time" (ISO 8601 UTC, to the ms) and the system clock now.
double seconds_from_now(const std::string& utc) {
  std::tm tm{};
  int ms = 0;
  if (std::sscanf(utc.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d.%3dZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &ms) != 7)
    return 1e9;
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  const auto then =
      std::chrono::system_clock::from_time_t(::timegm(&tm)) + std::chrono::milliseconds(ms);
  return std::chrono::duration<double>(std::chrono::system_clock::now() - then).count();
}

// STATUS's time, newest-frame age and encoder pose, against the simulator: driving straight
// at the dock moves the pose ahead on heading 0, and on the dock the dock becomes the origin.
TEST(Daemon, StatusCarriesItsTimeTheFrameAgeAndAPoseWhoseOriginBecomesTheDock) {
  DaemonRig rig(dock_ahead_world());
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 80, 80)));
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  ASSERT_TRUE(c.send({{"class", "watch"}, {"rate_hz", 20}}));
  double furthest_mm = 0.0, widest_mm = 0.0;
  std::optional<nlohmann::json> fresh, docked;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!docked && std::chrono::steady_clock::now() < deadline) {
    auto m = c.receive_class("STATUS", 1s);
    if (!m) continue;
    const auto& pose = (*m)["pose"];
    if ((*m)["mode"] == "docked" && pose["origin"] == "dock") docked = m;
    if (pose["origin"] != "start") continue;
    if ((*m)["fresh"] == true && !fresh) fresh = m;
    furthest_mm = std::max(furthest_mm, pose["x_mm"].get<double>());
    widest_mm = std::max(widest_mm, std::abs(pose["y_mm"].get<double>()));
  }
  ASSERT_TRUE(fresh && docked) << rig.daemon().stderr_text();
  EXPECT_LT(std::abs(seconds_from_now((*fresh)["time"].get<std::string>())), 5.0)
      << (*fresh)["time"];
  const double age_ms = (*fresh)["frame_age_ms"].get<double>();
  EXPECT_GE(age_ms, 0.0);
  EXPECT_LT(age_ms, 1000.0);
  // From y = 520 mm to the contacts: the dock's body (90 mm) and the robot's radius (174 mm)
  // short of the dock's centre, some 256 mm, less what the contacts' reach and the simulated
  // wheels' slip take off.
  EXPECT_GT(furthest_mm, 180.0);
  EXPECT_LT(furthest_mm, 320.0);
  EXPECT_LT(widest_mm, 40.0);
  EXPECT_EQ((*docked)["pose"]["x_mm"], 0.0);
  EXPECT_EQ((*docked)["pose"]["y_mm"], 0.0);
}

// On the dock the robot sits in Passive, where it falls asleep unless BRC is pulsed: the
// daemon pulses it through RTS every keep_awake_s while docked, and never before. A pty has
// no modem lines, so the attempt shows as the warning that the pulse could not be made.
TEST(Daemon, DockedItPulsesBrcToKeepTheRobotAwakeAndNotBefore) {
  const auto world = dock_ahead_world();
  DaemonRig rig(world);
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 80, 80), "behaved.toml", "", "",
                                    "keep_awake_s = 0.5\n"));
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 80, 0, 80}); }));
  EXPECT_THAT(rig.daemon().stderr_text(), Not(HasSubstr("cannot pulse BRC")));
  ASSERT_TRUE(rig.wait_for_event("charging", 20s));
  EXPECT_TRUE(rig.daemon().wait_for_stderr("cannot pulse BRC through RTS", 10s))
      << rig.daemon().stderr_text();
}

// Undock, on the wire: Full (Safe is impossible on a powered dock: the OI drops it back to
// Passive), backing off at undock_speed_mm_s, Safe once off the contacts, then the
// after_undock mode (idle: Start, so Passive), in that order and only after the request.
TEST(Daemon, UndockSendsSafeBacksOffAndThenTakesTheAfterUndockMode) {
  const auto world = dock_ahead_world();
  DaemonRig rig(world);
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 80, 80), "behaved.toml",
                                    "undock_speed_mm_s = 100\nundock_time_s = 1.0\n"));
  ASSERT_TRUE(rig.wait_for_event("charging", 20s));
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  ASSERT_EQ(mode_once(c, "docked"), "docked");
  const auto asked = DaemonRig::mark();
  const auto reply = c.request({{"class", "mode"}, {"mode", "undock"}});
  ASSERT_TRUE(reply);
  ASSERT_EQ((*reply)["class"], "OK") << reply->dump();
  const auto full = rig.wait_for_after(asked, [](const Rx& rx) { return rx.op == op_full; });
  ASSERT_TRUE(full) << rig.daemon().stderr_text();
  // -100 mm/s on both wheels, high byte first: 0xFF 0x9C.
  const auto back = rig.wait_for([](const Rx& rx) { return drives(rx, {255, 156, 255, 156}); });
  ASSERT_TRUE(back);
  ASSERT_TRUE(rig.wait_for_event("dock_left", 5s));
  ASSERT_TRUE(rig.wait_for_op(op_safe, 5s));
  const auto passive = rig.wait_for([](const Rx& rx) { return rx.op == op_start; }, 10s);
  ASSERT_TRUE(passive) << rig.daemon().stderr_text();
  EXPECT_GE(passive->t - back->t, 0.9) << "it backed off for undock_time_s";
  // Start can reach the wire a tick before the status snapshot that says idle is published.
  EXPECT_EQ(mode_once(c, "idle"), "idle");
}

// A stalled stream: every stream_timeout_ms the daemon asks for it again, stream_retries
// times, and then reopens the port (Start, then the stream).
TEST(Daemon, AStalledStreamIsAskedForStreamRetriesTimesThenThePortIsReopened) {
  DaemonRig rig(shipped_world("seed-arena"), {"--stall-at", "3", "--stall-for", "3"});
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100), "behaved.toml", "", "",
                                    "stream_timeout_ms = 100\nstream_retries = 2\n"));
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
  // The simulator echoes behaved releasing and claiming the device: the reopen, on the wire.
  int requests = 0;
  const auto closed = rig.wait_for(
      [&](const Rx& rx) {
        if (rx.t < 3.0) return false;
        requests += rx.op == op_stream;
        return rx.event == "host_released";
      },
      10s);
  ASSERT_TRUE(closed) << rig.daemon().stderr_text();
  EXPECT_EQ(requests, 2);
  ASSERT_TRUE(rig.wait_for_event("host_claimed", 5s));
  EXPECT_TRUE(rig.wait_for_op(op_start));
  EXPECT_TRUE(rig.wait_for_op(op_stream));
  EXPECT_THAT(rig.daemon().stderr_text(), HasSubstr("did not resume after 2 requests"));
}

// A device that is there but cannot be opened (here a directory: EISDIR) is retried with a
// backoff that doubles up to reconnect_max_s. Two daemons side by side, one capped at 0.2 s
// and one at the default 5 s: by the time the first has made 10 attempts (about 2 s), the
// second, doubling towards 5 s, has made at most 6. Counts, not times.
TEST(Daemon, APresentButFailingDeviceIsRetriedWithABackoffCappedAtReconnectMax) {
  DaemonRig rig(shipped_world("seed-arena"));
  const auto device = rig.dir() + "/not-a-tty";
  std::filesystem::create_directory(device);
  const auto fast = rig.write_config(scripted_behaviour("drive", 100, 100), "fast.toml", "", "",
                                     "reconnect_max_s = 0.2\n");
  const auto slow = rig.write_config(scripted_behaviour("drive", 100, 100), "slow.toml");
  test::Process fast_daemon({BEHAVE_DAEMON_BIN, "--config", fast, "--device", device, "--socket",
                             rig.dir() + "/fast.sock"});
  test::Process slow_daemon({BEHAVE_DAEMON_BIN, "--config", slow, "--device", device, "--socket",
                             rig.dir() + "/slow.sock"});
  ASSERT_TRUE(test::wait_for_path(rig.dir() + "/fast.sock", true, 10s))
      << fast_daemon.stderr_text();
  ASSERT_TRUE(test::wait_for_path(rig.dir() + "/slow.sock", true, 10s))
      << slow_daemon.stderr_text();
  test::ApiClient fast_client(rig.dir() + "/fast.sock"), slow_client(rig.dir() + "/slow.sock");
  ASSERT_TRUE(fast_client.receive_class("VERSION") && slow_client.receive_class("VERSION"));
  const auto reconnects = [](test::ApiClient& c) {
    const auto stats = c.request({{"class", "stats"}});
    return stats ? (*stats)["link"]["reconnects"].get<int>() : -1;
  };
  int fast_count = 0;
  for (int i = 0; i < 400 && fast_count < 10; ++i) {
    fast_count = reconnects(fast_client);
    fast_client.receive(25ms);  // a bounded wait on the socket between polls
  }
  const int slow_count = reconnects(slow_client);
  EXPECT_GE(fast_count, 10) << fast_daemon.stderr_text();
  EXPECT_GE(slow_count, 1);
  EXPECT_LE(slow_count, 6) << "the 5 s cap did not slow the retries";
  EXPECT_THAT(fast_daemon.stderr_text(), HasSubstr("not-a-tty"));
}

// The configured baud reaches the line: the simulator echoes the speed behaved set when it
// claimed the device (115200 by default; the Create 2 can be switched to 19200).
TEST(Daemon, TheConfiguredBaudIsTheLinesSpeed) {
  for (const int baud : {19200, 115200}) {
    DaemonRig rig(shipped_world("seed-arena"));
    rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100), "behaved.toml", "", "",
                                      "baud = " + std::to_string(baud) + "\n"));
    const auto claimed = rig.wait_for_event("host_claimed", 10s);
    ASSERT_TRUE(claimed) << rig.daemon().stderr_text();
    EXPECT_EQ(claimed->baud, baud);
  }
}

// A noisy cable (1% of bytes lost, 5 bursts of garbage a second): an idle daemon never
// commands motion or a drive mode, whatever frames the noise forges.
TEST(Daemon, IdleOnANoisyLinkNeverMovesTheRobotOrChangesMode) {
  DaemonRig rig(shipped_world("seed-arena"),
                {"--drop-byte-probability", "0.01", "--garbage-bursts-per-s", "5"});
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100), "behaved.toml",
                                    "start_mode = \"idle\"\n"));
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  const auto moved = rig.wait_for(
      [](const Rx& rx) {
        return rx.op == op_safe || rx.op == op_full ||
               (rx.op == op_drive_direct && !is_zero_drive(rx));
      },
      10s);
  EXPECT_FALSE(moved) << "op " << moved->op << " at t=" << moved->t;
  // The faults did reach the daemon: it saw bad frames, and is still idle.
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  const auto stats = c.request({{"class", "stats"}});
  ASSERT_TRUE(stats);
  EXPECT_GT(
      (*stats)["link"]["checksum_errors"].get<int>() + (*stats)["link"]["bytes_skipped"].get<int>(),
      0);
  const auto status = c.request({{"class", "status"}});
  ASSERT_TRUE(status);
  EXPECT_EQ((*status)["mode"], "idle");
  EXPECT_THAT(rig.daemon().stderr_text(), Not(HasSubstr("mode: ")));
}

std::set<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::set<std::string> out;
  for (std::string line; std::getline(in, line);)
    out.insert(line);
  return out;
}

// Both sides write a digest of each frame: the sim of every frame it sent (before the fault),
// behaved of every frame it took and handed on. Every frame taken must be one that was sent.
TEST(Daemon, OnACableThatCorruptsBytesItTakesOnlyFramesTheRobotSent) {
  const auto traces = test::scratch_dir();
  const auto sent_path = traces + "/sent", taken_path = traces + "/taken";
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // 3 300 frames: a sanitized simulator and daemon sharing one core with a guard test took
  // over 120 s for 10 000.
  const std::string simulated_s = "50";
#else
  const std::string simulated_s = "150";  // 10 000 frames, 7.5 s at 20 times the pace
#endif
  DaemonRig rig(shipped_world("seed-arena"),
                {"--substitute-byte-probability", "0.01", "--speed", "20", "--duration",
                 simulated_s, "--trace-frames", sent_path});
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100)),
                   {"--trace-frames", taken_path});
  ASSERT_TRUE(rig.sim().wait_exit(200s));
  rig.daemon().signal(SIGTERM);
  ASSERT_TRUE(rig.daemon().wait_exit(20s));
  const auto sent = lines_of(sent_path), taken = lines_of(taken_path);
  EXPECT_GT(taken.size(), 100U);  // distinct frames: the robot drove, so they vary
  std::vector<std::string> never_sent;
  std::set_difference(taken.begin(), taken.end(), sent.begin(), sent.end(),
                      std::back_inserter(never_sent));
  EXPECT_THAT(never_sent, IsEmpty());
  EXPECT_THAT(rig.daemon().stderr_text(), Not(HasSubstr(" 0 checksum errors")));
  std::filesystem::remove_all(traces);
}

// Firmware that samples a packet again for its second copy (behave-sim --resample-copies):
// while the robot moves its frames are rejected, so it stops; the daemon finds the cause
// and streams one copy, and the robot drives again.
TEST(Daemon, ARobotWhoseOwnCopiesDifferIsStreamedOneCopyAndDrives) {
  DaemonRig rig(shipped_world("seed-arena"), {"--resample-copies"});
  rig.start_daemon(rig.write_config(scripted_behaviour("drive", 100, 100)));
  ASSERT_TRUE(rig.daemon().wait_for_stderr("streaming one copy", 30s));
  const auto one_copy = rig.wait_for([](const Rx& rx) {
    return rx.op == op_stream && !rx.data.empty() &&
           rx.data[0] == static_cast<int>(oi::default_stream_packets.size());
  });
  ASSERT_TRUE(one_copy);
  EXPECT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  const auto stats = c.request({{"class", "stats"}});
  ASSERT_TRUE(stats);
  EXPECT_EQ((*stats)["link"]["stream_copies"], 1);
  EXPECT_GT((*stats)["link"]["rejections"]["copy_mismatch"].get<int>(), 0);
}

TEST(Daemon, SighupSwapsInTheNewBehavioursAndABadConfigLeavesThemRunning) {
  DaemonRig rig(shipped_world("seed-arena"));
  const auto config = rig.write_config(scripted_behaviour("drive", 100, 100));
  rig.start_daemon(config);
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
  rig.write_config(scripted_behaviour("drive", 50, 60));
  rig.daemon().signal(SIGHUP);
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 60, 0, 50}); }));
  rig.write_config(scripted_behaviour("drive", 70, 70, "nonsense = true\n"));
  rig.daemon().signal(SIGHUP);
  // The refused reload is logged (by the reload worker, which a sanitized build makes slow:
  // wait for it); after it the running set keeps driving 50/60.
  ASSERT_TRUE(rig.daemon().wait_for_stderr("reload refused", 20s)) << rig.daemon().stderr_text();
  EXPECT_THAT(rig.daemon().stderr_text(), HasSubstr("behaviour[0].nonsense: unknown key"));
  for (int i = 0; i < 40; ++i) {
    const auto drive = rig.wait_for_op(op_drive_direct);
    ASSERT_TRUE(drive);
    EXPECT_FALSE(drives(*drive, {0, 70, 0, 70}));
  }
}

TEST(Daemon, ABehaviourThatThrowsIsQuarantinedAndTheNextOneDrives) {
  DaemonRig rig(shipped_world("seed-arena"));
  rig.start_daemon(
      rig.write_config("[[behaviour]]\nname = \"bad\"\nplugin = "
                       "\"test_scripted\"\n[behaviour.params]\nfault = \"throw\"\n\n" +
                       scripted_behaviour("good", 90, 90)));
  EXPECT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 90, 0, 90}); }));
  EXPECT_TRUE(rig.daemon().wait_exit(300ms) == std::nullopt);  // still running
  EXPECT_THAT(rig.daemon().stderr_text(),
              HasSubstr("behaviour 'bad' quarantined: step threw an exception"));
}

TEST(Daemon, CheckConfigAcceptsAGoodConfigAndNamesTheErrorOfABadOne) {
  DaemonRig rig(shipped_world("seed-arena"));
  test::Process good({BEHAVE_DAEMON_BIN, "--check-config", "--config",
                      rig.write_config(scripted_behaviour("drive", 1, 1), "good.toml")});
  EXPECT_EQ(good.wait_exit(10s), 0);
  const auto bad_path = rig.write_config("", "bad.toml", "period_ms = \"fast\"\n");
  // The file as --check-config's own argument, the form the shipped config's comment gives.
  test::Process bad({BEHAVE_DAEMON_BIN, "--check-config", bad_path});
  EXPECT_EQ(bad.wait_exit(10s), 1);
  EXPECT_THAT(bad.stderr_text(),
              HasSubstr(bad_path + ":9:13: control.period_ms: expected a number"));
  const auto missing = rig.write_config("[[behaviour]]\nname = \"ghost\"\n", "missing.toml");
  test::Process ghost({BEHAVE_DAEMON_BIN, "--check-config", "--config", missing});
  EXPECT_EQ(ghost.wait_exit(10s), 1);
  EXPECT_THAT(ghost.stderr_text(), HasSubstr("behaviour 'ghost': plugin 'ghost': no such file"));
}

TEST(Daemon, ABadConfigStopsStartUpBeforeTheRobotIsTouched) {
  DaemonRig rig(shipped_world("seed-arena"));
  rig.start_daemon(rig.write_config("[[behaviour]]\nname = \"x\"\nplugin = \"test_wrong_abi\"\n"));
  EXPECT_EQ(rig.daemon().wait_exit(10s), 1);
  EXPECT_THAT(rig.daemon().stderr_text(), HasSubstr("was built for behave SDK ABI"));
  EXPECT_FALSE(rig.wait_for([](const Rx& rx) { return rx.op >= 0; }, 500ms));
}

TEST(Daemon, SafeStopWritesTheStopSequence) {
  DaemonRig rig(shipped_world("seed-arena"));
  test::Process stop({BEHAVE_DAEMON_BIN, "--safe-stop", rig.dir() + "/create2"});
  EXPECT_EQ(stop.wait_exit(10s), 0);
  const auto z = rig.wait_for_op(op_drive_direct);
  ASSERT_TRUE(z);
  EXPECT_TRUE(is_zero_drive(*z));
  EXPECT_TRUE(rig.wait_for_op(op_start));
  EXPECT_TRUE(rig.wait_for_op(op_stop));
}

// As the unit runs it: the device and the baud from the config (a ttyACM cable at 57600
// needs no change to the unit).
TEST(Daemon, SafeStopTakesTheDeviceAndTheBaudFromTheConfig) {
  DaemonRig rig(shipped_world("seed-arena"));
  const auto config = rig.dir() + "/acm.toml";
  std::ofstream(config) << "[robot]\ndevice = \"" << rig.dir() << "/create2\"\nbaud = 57600\n";
  test::Process stop({BEHAVE_DAEMON_BIN, "--safe-stop", "--config", config});
  EXPECT_EQ(stop.wait_exit(10s), 0) << stop.stderr_text();
  const auto z = rig.wait_for_op(op_drive_direct);
  ASSERT_TRUE(z);
  EXPECT_TRUE(is_zero_drive(*z));
  EXPECT_TRUE(rig.wait_for_op(op_stop));
  const int port = ::open((rig.dir() + "/create2").c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(port, 0);
  termios t{};
  EXPECT_EQ(::tcgetattr(port, &t), 0);
  EXPECT_EQ(::cfgetospeed(&t), B57600);
  ::close(port);
}

TEST(Daemon, UsageErrorsExitTwoAndVersionExitsZero) {
  test::Process usage({BEHAVE_DAEMON_BIN, "--no-such-flag"});
  EXPECT_EQ(usage.wait_exit(10s), 2);
  test::Process version({BEHAVE_DAEMON_BIN, "--version"});
  EXPECT_THAT(version.read_line(10s).value_or(""), HasSubstr("behaved 0.1.0"));
  EXPECT_EQ(version.wait_exit(10s), 0);
}

}  // namespace
}  // namespace behave

#include <sys/socket.h>
#include <sys/un.h>

namespace behave {
namespace {

// A stand-in for systemd's notify socket: a datagram socket the test reads.
class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : path_(path) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof address.sun_path, "%s", path.c_str());
    ::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address);
  }
  ~NotifySocket() { ::close(fd_); }
  // Datagrams until one contains `text`, within the timeout.
  bool wait_for(const std::string& text, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      pollfd fds{fd_, POLLIN, 0};
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (::poll(&fds, 1, static_cast<int>(std::max<long>(0, left.count()))) <= 0) return false;
      char buffer[512];
      const auto n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n > 0) {
        messages.emplace_back(buffer, static_cast<std::size_t>(n));
        if (messages.back().find(text) != std::string::npos) return true;
      }
    }
    return false;
  }
  std::vector<std::string> messages;

 private:
  std::string path_;
  int fd_ = -1;
};

TEST(Daemon, NotifiesReadyOnceStreamingAndFeedsTheWatchdog) {
  test::DaemonRig rig(test::shipped_world("seed-arena"));
  NotifySocket notify(rig.dir() + "/notify");
  rig.start_daemon(rig.write_config(test::scripted_behaviour("drive", 100, 100)), {},
                   {"NOTIFY_SOCKET=" + rig.dir() + "/notify", "WATCHDOG_USEC=400000"});
  EXPECT_TRUE(notify.wait_for("READY=1", 10s));
  EXPECT_TRUE(notify.wait_for("WATCHDOG=1", 10s));
  EXPECT_TRUE(notify.wait_for("WATCHDOG=1", 10s));
  rig.daemon().signal(SIGTERM);
  EXPECT_TRUE(notify.wait_for("STOPPING=1", 10s));
}

// The shipped config file as it is, as whoever runs the test (CI runs it as an ordinary
// user too: RLIMIT_MEMLOCK 8 MiB, no SCHED_FIFO). It starts, streams, and does not move the
// robot until asked: a reboot with the package installed never sets the robot driving.
TEST(Daemon, TheShippedConfigStartsAsAnyUserAndNeverDrivesUntilAsked) {
  DaemonRig rig(shipped_world("seed-arena"));
  rig.start_daemon(std::string(BEHAVE_SOURCE_DIR) + "/config/behaved.toml",
                   {"--device", rig.dir() + "/create2", "--socket", rig.socket_path(),
                    "--plugin-dir", BEHAVE_SHIPPED_PLUGIN_DIR});
  ASSERT_TRUE(rig.wait_for_op(op_stream, 10s)) << rig.daemon().stderr_text();
  const auto moving = [](const Rx& rx) {
    return rx.op == op_drive_direct && rx.data != std::vector<int>{0, 0, 0, 0};
  };
  const auto early = rig.wait_for(moving, 3s);
  EXPECT_FALSE(early) << "moved by itself at t=" << early->t;
  EXPECT_FALSE(rig.daemon().wait_exit(0ms)) << rig.daemon().stderr_text();
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  const auto reply = c.request({{"class", "mode"}, {"mode", "auto"}});
  ASSERT_TRUE(reply);
  EXPECT_EQ((*reply)["class"], "OK") << reply->dump();
  EXPECT_TRUE(rig.wait_for(moving, 10s));
  int drives_seen = 0;  // let them run a while: 100 ticks' commands
  EXPECT_TRUE(rig.wait_for(
      [&](const Rx& rx) { return rx.op == op_drive_direct && ++drives_seen >= 100; }, 20s));
  // The real daemon's allocator hooks: the shipped behaviours' steps keep nothing.
  const auto stats = c.request({{"class", "stats"}});
  ASSERT_TRUE(stats);
  ASSERT_EQ((*stats)["behaviours"].size(), 3U);
  for (const auto& b : (*stats)["behaviours"]) {
    EXPECT_GT(b["steps"].get<int>(), 0) << b.dump();
    EXPECT_EQ(b["held_bytes"], 0) << b.dump();
    EXPECT_EQ(b["quarantined"], false) << b.dump();
  }
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 0) << rig.daemon().stderr_text();
}

// The shipped config and plugins as installed, unmodified (only the robot, the socket and
// the plugin directory are given on the command line), with their real-time priority and
// memory locking: asked to go auto in front of the dock, the real docking plugin docks, the
// daemon says docked, and the robot charges. CI runs this as root and as an ordinary user.
TEST(Daemon, TheShippedConfigAndPluginsDockAndChargeWhenAsked) {
  const auto world = dock_ahead_world();
  DaemonRig rig(world);
  rig.start_daemon(std::string(BEHAVE_SOURCE_DIR) + "/config/behaved.toml",
                   {"--device", rig.dir() + "/create2", "--socket", rig.socket_path(),
                    "--plugin-dir", BEHAVE_SHIPPED_PLUGIN_DIR});
  ASSERT_TRUE(rig.wait_for_op(op_stream, 10s)) << rig.daemon().stderr_text();
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  const auto reply = c.request({{"class", "mode"}, {"mode", "auto"}});
  ASSERT_TRUE(reply);
  ASSERT_EQ((*reply)["class"], "OK") << reply->dump();
  // 11 s on a quiet machine; a loaded one starves the simulator, whose late frames the
  // daemon refuses to drive on, so the wait is generous.
  ASSERT_TRUE(rig.wait_for_event("charging", 120s)) << rig.daemon().stderr_text();
  // A new client: the first one was silent for longer than the shipped idle timeout.
  test::ApiClient after(rig.socket_path());
  ASSERT_TRUE(after.receive_class("VERSION"));
  EXPECT_EQ(mode_once(after, "docked"), "docked");
  const auto stats = after.request({{"class", "stats"}});
  ASSERT_TRUE(stats);
  for (const auto& b : (*stats)["behaviours"])
    EXPECT_EQ(b["quarantined"], false) << b.dump();
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 0) << rig.daemon().stderr_text();
}

// One daemon per robot. A second one on the same socket finds the first one answering; one
// on another socket finds the serial device claimed. Both exit 1 naming the first's pid,
// and the first drives on, still reachable.
TEST(Daemon, ASecondDaemonForTheSameRobotIsRefusedNamingTheFirst) {
  DaemonRig rig(shipped_world("seed-arena"));
  const auto config = rig.write_config(scripted_behaviour("drive", 100, 100));
  rig.start_daemon(config);
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
  const std::string first = "pid " + std::to_string(rig.daemon().pid());

  test::Process same_socket({BEHAVE_DAEMON_BIN, "--config", config});
  EXPECT_EQ(same_socket.wait_exit(10s), 1);
  EXPECT_THAT(same_socket.stderr_text(), HasSubstr("another behaved (" + first + ") is serving"));

  test::Process other_socket(
      {BEHAVE_DAEMON_BIN, "--config", config, "--socket", rig.dir() + "/second.sock"});
  EXPECT_EQ(other_socket.wait_exit(10s), 1);
  EXPECT_THAT(other_socket.stderr_text(), HasSubstr("create2 is in use by " + first));

  EXPECT_TRUE(rig.wait_for_after(DaemonRig::mark(), [](const Rx& rx) {
    return drives(rx, {0, 100, 0, 100});
  }));
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  const auto status = c.request({{"class", "status"}});
  ASSERT_TRUE(status);
  EXPECT_EQ((*status)["class"], "STATUS");
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 0);
}

// SIGXCPU is what LimitRTTIME sends a real-time thread that spins.
TEST(Daemon, AFatalSignalStillStopsTheWheels) {
  for (const int signo : {SIGSEGV, SIGXCPU}) {
    test::DaemonRig rig(test::shipped_world("seed-arena"));
    rig.start_daemon(rig.write_config(test::scripted_behaviour("drive", 100, 100)));
    ASSERT_TRUE(rig.wait_for([](const test::Rx& rx) { return drives(rx, {0, 100, 0, 100}); }));
    const auto signalled_at = test::DaemonRig::mark();
    rig.daemon().signal(signo);
    EXPECT_EQ(rig.daemon().wait_exit(10s), 128 + signo);
    // Every command after the signal, for the failure message.
    std::string after;
    const auto stopped = rig.wait_for_after(
        signalled_at,
        [&](const test::Rx& rx) {
          after += " op=" + std::to_string(rx.op) + "/" + std::to_string(rx.data.size());
          return is_zero_drive(rx);
        },
        5s);
    EXPECT_TRUE(stopped) << signo << ": after the signal:" << after << "\n"
                         << rig.daemon().stderr_text();
    const auto start = rig.wait_for_op(op_start, 5s);
    ASSERT_TRUE(start) << signo;
    EXPECT_EQ(start->mode, "passive");
  }
}

// The robot is told Safe before its first frame: a daemon that dies then, with the stream
// not yet up, must still stop it. The stream never comes here, and the retries keep the
// port open the whole time.
TEST(Daemon, AFatalSignalBeforeTheFirstFrameStillStopsTheRobot) {
  test::DaemonRig rig(test::shipped_world("seed-arena"), {"--stall-at", "0", "--stall-for", "600"});
  rig.start_daemon(rig.write_config(test::scripted_behaviour("drive", 100, 100), "behaved.toml", "",
                                    "", "stream_timeout_ms = 1000\nstream_retries = 100\n"));
  ASSERT_TRUE(rig.wait_for_op(op_safe));
  const auto signalled_at = test::DaemonRig::mark();
  rig.daemon().signal(SIGSEGV);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 128 + SIGSEGV);
  const auto stopped = rig.wait_for_after(signalled_at, is_zero_drive, 5s);
  ASSERT_TRUE(stopped);
  const auto start = rig.wait_for_op(op_start, 5s);
  ASSERT_TRUE(start);
  EXPECT_EQ(start->mode, "passive");
}

}  // namespace
}  // namespace behave
