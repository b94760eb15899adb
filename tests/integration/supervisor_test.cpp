// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The supervisor: behaved against behave-sim with a real plugin .so whose step never returns.
// Asserted on the pty's bytes: after the fault, a zero drive and no moving command, STATUS
// says the control thread is stalled and in which behaviour, and SIGTERM still writes the
// stop sequence and ends the process.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <algorithm>
#include <vector>

#include <cstdlib>
#include <filesystem>

#include "support/api_client.hpp"
#include "support/daemon_rig.hpp"

namespace behave {
namespace {

using test::DaemonRig;
using test::Rx;
using namespace std::chrono_literals;

bool moving(const Rx& rx) {
  return rx.op == 145 && rx.data != std::vector<int>{0, 0, 0, 0};
}
bool zero_drive(const Rx& rx) {
  return rx.op == 145 && rx.data == std::vector<int>{0, 0, 0, 0};
}
// Both wheels at `mm_s` (Drive Direct: right, then left, big-endian).
bool drive_at(const Rx& rx, int mm_s) {
  return rx.op == 145 &&
         rx.data == std::vector<int>{mm_s >> 8, mm_s & 0xff, mm_s >> 8, mm_s & 0xff};
}

// The hard limit far away, for the tests of what comes before it.
const std::string no_stuck_limit = "stuck_limit_ms = 60000\n";

std::string hostile(const std::string& fault) {
  return "[[behaviour]]\nname = \"hostile\"\nplugin = \"test_hostile\"\n[behaviour.params]\n"
         "fault = \"" +
         fault + "\"\nafter_steps = 30\ndrive_mm_s = 200\n";
}

void expect_stopped_and_reported(DaemonRig& rig) {
  ASSERT_TRUE(rig.wait_for(moving, 15s)) << "it drives before the fault";
  // The fault starts: the supervisor's zero drive, then nothing that moves.
  ASSERT_TRUE(rig.wait_for(zero_drive, 5s));
  const auto moved_again = rig.wait_for(moving, 2s);
  EXPECT_FALSE(moved_again) << "a moving command at t=" << moved_again->t;
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  const auto status = c.request({{"class", "status"}});
  ASSERT_TRUE(status);
  EXPECT_EQ((*status)["control"], "stalled");
  EXPECT_EQ((*status)["stalled_in"], "hostile");
  EXPECT_EQ((*status)["drive"]["left_mm_s"], 0.0);
  EXPECT_EQ((*status)["fresh"], false);
  // Both the I/O thread and the stop thread of its own (which a spinning real-time control
  // thread cannot starve) wrote zero drives.
  const auto stats = c.request({{"class", "stats"}});
  ASSERT_TRUE(stats);
  EXPECT_EQ((*stats)["supervisor"]["stalled"], true);
  EXPECT_GT((*stats)["supervisor"]["stops_written"].get<int>(), 0);
  EXPECT_GT((*stats)["supervisor"]["direct_stops_written"].get<int>(), 0);
}

void expect_sigterm_stops_and_exits(DaemonRig& rig) {
  rig.daemon().signal(SIGTERM);
  // The control thread never ends: the daemon writes the stop and exits without it.
  EXPECT_EQ(rig.daemon().wait_exit(10s), 1);
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return rx.op == 173; }, 5s));
  const auto& seen = rig.seen();
  ASSERT_GE(seen.size(), 3U);
  const auto n = seen.size();
  EXPECT_TRUE(zero_drive(seen[n - 3]));
  EXPECT_EQ(seen[n - 2].op, 128);
  EXPECT_THAT(rig.daemon().stderr_text(),
              ::testing::HasSubstr("behaviour 'hostile' still in step"));
}

TEST(Supervisor, AStepThatLoopsForEverIsStoppedReportedAndSigtermStillStops) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  rig.start_daemon(rig.write_config(hostile("loop"), "behaved.toml", no_stuck_limit));
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  expect_stopped_and_reported(rig);
  EXPECT_THAT(rig.daemon().stderr_text(), ::testing::HasSubstr("stalled in behaviour hostile"));
  expect_sigterm_stops_and_exits(rig);
}

TEST(Supervisor, AStepThatBlocksForEverIsStoppedReportedAndSigtermStillStops) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  rig.start_daemon(rig.write_config(hostile("block"), "behaved.toml", no_stuck_limit));
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  expect_stopped_and_reported(rig);
  expect_sigterm_stops_and_exits(rig);
}

// A step that sleeps 500 ms each time: the supervisor stops the robot during each sleep, the
// wall-time budget quarantines the behaviour after three in a row, and nothing moves after.
TEST(Supervisor, AStepThatSleepsIsStoppedAndThenQuarantinedByItsWallTime) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  rig.start_daemon(rig.write_config(hostile("sleep")));
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  ASSERT_TRUE(rig.wait_for(moving, 15s));
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  ASSERT_TRUE(c.send({{"class", "watch"}, {"rate_hz", 10}}));
  bool quarantined = false;
  while (auto m = c.receive_class("STATUS", 20s)) {
    const auto& b = (*m)["behaviours"][0];
    if (b.value("quarantined", false)) {
      quarantined = true;
      EXPECT_THAT(b.value("reason", ""), ::testing::HasSubstr("wall-time budget"));
      break;
    }
  }
  ASSERT_TRUE(quarantined);
  // Skip what was already on its way (commands of the ticks before the report), then: no
  // moving command at all.
  const auto moved = rig.wait_for_after(DaemonRig::mark() + 0.2, moving, 2s);
  EXPECT_FALSE(moved) << "a moving command at t=" << moved->t;
}

// The hostile plugin from a copy in the rig's directory (so that a test may change the file),
// over a scripted behaviour that drives at 100 mm/s when it is the one in charge.
std::string stuck_then_cruise(const std::string& plugin_path, int after_steps) {
  return "[[behaviour]]\nname = \"hostile\"\nplugin = \"" + plugin_path +
         "\"\n[behaviour.params]\nfault = \"loop\"\nafter_steps = " + std::to_string(after_steps) +
         "\ndrive_mm_s = 200\n\n" + test::scripted_behaviour("cruise", 100, 100);
}

bool cruising(const Rx& rx) {
  return rx.op == 145 && rx.data == std::vector<int>{0, 100, 0, 100};
}

// The first behaviour's entry in STATUS, once a tick has filled it in (an empty object if
// none came).
nlohmann::json hostile_status(DaemonRig& rig) {
  test::ApiClient c(rig.socket_path());
  if (!c.receive_class("VERSION")) return nlohmann::json::object();
  for (int attempt = 0; attempt < 50; ++attempt) {
    const auto status = c.request({{"class", "status"}});
    if (!status || !status->is_object()) break;
    const auto it = status->find("behaviours");
    if (it != status->end() && it->is_array() && !it->empty()) return it->front();
    c.receive(100ms);  // a bounded wait for the first tick
  }
  return nlohmann::json::object();
}

void expect_stuck_exit(DaemonRig& rig) {
  ASSERT_TRUE(rig.wait_for(moving, 15s)) << "it drives before the fault";
  EXPECT_EQ(rig.daemon().wait_exit(15s), 75) << rig.daemon().stderr_text();
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return rx.op == 173; }, 5s));
  // After the last moving drive: a zero drive, then Start, then the Stop, and nothing else
  // but zero drives (the supervisor's stop thread repeats its own while the tick is overdue,
  // and one may land between Start and Stop: the OI ignores it in Passive).
  const auto& seen = rig.seen();
  const auto last_move = std::find_if(seen.rbegin(), seen.rend(), moving);
  ASSERT_NE(last_move, seen.rend());
  const std::vector<Rx> after(last_move.base(), seen.end());
  std::vector<int> sequence;
  for (const auto& rx : after) {
    EXPECT_TRUE(zero_drive(rx) || rx.op == 128 || rx.op == 173) << "op " << rx.op;
    if (rx.op == 128 || rx.op == 173 || (zero_drive(rx) && sequence.empty()))
      sequence.push_back(rx.op);
  }
  EXPECT_EQ(sequence, (std::vector<int>{145, 128, 173}));
  EXPECT_THAT(rig.daemon().stderr_text(),
              ::testing::HasSubstr("stuck for over 500 ms in behaviour 'hostile'"));
}

// Past the hard limit the daemon writes the stop sequence, records the behaviour in step as
// quarantined in its state directory and exits 75, for systemd to restart it. After the
// restart it stays quarantined, with the reason in STATUS, while the next behaviour drives;
// `enable` clears it, and so does a changed plugin file.
TEST(Supervisor, AStepStuckPastTheHardLimitEndsTheDaemonAndStaysQuarantinedAfterARestart) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto plugin = rig.dir() + "/hostile.so";
  std::filesystem::copy_file(std::string(BEHAVE_TEST_PLUGIN_DIR) + "/test_hostile.so", plugin);
  const std::string limit = "stuck_limit_ms = 500\n";
  const auto sticks = rig.write_config(stuck_then_cruise(plugin, 30), "sticks.toml", limit);
  // The same behaviour and plugin file; its fault comes too late to matter here.
  const auto behaves = rig.write_config(stuck_then_cruise(plugin, 1000000), "behaves.toml", limit);

  rig.start_daemon(sticks);
  expect_stuck_exit(rig);

  rig.start_daemon(behaves);  // what systemd's Restart=on-failure does
  ASSERT_TRUE(rig.wait_for(cruising, 15s)) << "the next behaviour is in charge";
  auto status = hostile_status(rig);
  EXPECT_EQ(status["quarantined"], true) << status.dump();
  EXPECT_THAT(status.value("reason", ""), ::testing::HasSubstr("stuck in step over 500 ms"));

  {
    test::ApiClient c(rig.socket_path());
    ASSERT_TRUE(c.receive_class("VERSION"));
    const auto enabled = c.request({{"class", "enable"}, {"name", "hostile"}});
    ASSERT_TRUE(enabled);
    EXPECT_EQ((*enabled)["class"], "OK") << enabled->dump();
  }
  const auto enabled_at = DaemonRig::mark();
  EXPECT_EQ(hostile_status(rig)["quarantined"], false);
  EXPECT_TRUE(rig.wait_for_after(
      enabled_at, [](const Rx& rx) { return drive_at(rx, 200); }, 5s));
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 0);
  const auto restarted_at = DaemonRig::mark();
  rig.start_daemon(behaves);
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  EXPECT_TRUE(rig.wait_for_after(
      restarted_at, [](const Rx& rx) { return drive_at(rx, 200); }, 15s))
      << "enabled, the record is gone: it runs after a restart";
  EXPECT_EQ(hostile_status(rig)["quarantined"], false);
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 0);

  rig.start_daemon(sticks);
  expect_stuck_exit(rig);
  // A rebuilt plugin is another file: its record no longer applies.
  std::filesystem::last_write_time(
      plugin, std::filesystem::last_write_time(plugin) + std::chrono::seconds(1));
  const auto touched_at = DaemonRig::mark();
  rig.start_daemon(behaves);
  EXPECT_TRUE(rig.wait_for_after(
      touched_at, [](const Rx& rx) { return drive_at(rx, 200); }, 15s))
      << "a changed plugin file clears the quarantine";
  EXPECT_EQ(hostile_status(rig)["quarantined"], false);
}

// A step that keeps 256 KiB each time: over its per-step memory budget (64 KiB) three times,
// it is quarantined, and the behaviour below it drives; the daemon never runs out. (Its time
// budgets are wide: touching the memory is slow in a sanitizer build, and only the memory
// budget is under test.)
TEST(Supervisor, AStepThatLeaksIsQuarantinedAndTheNextBehaviourDrives) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  auto leaky = hostile("leak") + "leak_bytes = 262144\n";
  leaky.insert(leaky.find("[behaviour.params]"), "step_budget_ms = 500\nwall_budget_ms = 500\n");
  rig.start_daemon(rig.write_config(leaky + test::scripted_behaviour("cruise", 100, 100)));
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drive_at(rx, 200); }, 15s));
  ASSERT_TRUE(rig.wait_for(cruising, 5s)) << "the next behaviour never took over";
  const auto status = hostile_status(rig);
  EXPECT_EQ(status["quarantined"], true) << status.dump();
  EXPECT_THAT(status.value("reason", ""), ::testing::HasSubstr("memory"));
  EXPECT_FALSE(rig.wait_for([](const Rx& rx) { return drive_at(rx, 200); }, 1s));
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 0);
}

// abort(), std::terminate() or a segfault in step: the fatal-signal handler writes the stop, and
// the process dies of its signal (a failure: systemd restarts it).
TEST(ExitGuard, APluginThatAbortsOrSegfaultsStopsTheRobotAndDiesOfItsSignal) {
  for (const auto& [fault, signo] : {std::pair{"abort", SIGABRT}, std::pair{"terminate", SIGABRT},
                                     std::pair{"segfault", SIGSEGV}}) {
    DaemonRig rig(test::shipped_world("seed-arena"));
    // In a sanitizer build the runtime's own SIGSEGV handler would report and exit 1 before
    // behaved's: let behaved's run, as it does in production.
    const char* asan = std::getenv("ASAN_OPTIONS");
    rig.start_daemon(rig.write_config(hostile(fault)), {},
                     {"ASAN_OPTIONS=" + std::string(asan ? asan : "") + ":handle_segv=0"});
    ASSERT_TRUE(rig.wait_for(moving, 15s)) << fault;
    EXPECT_EQ(rig.daemon().wait_exit(10s), 128 + signo) << fault << rig.daemon().stderr_text();
    ASSERT_TRUE(rig.wait_for(zero_drive, 5s)) << fault;
    EXPECT_FALSE(rig.wait_for(moving, 1s)) << fault;
  }
}

// exit() from a plugin: the stop is written on the way out and the status says it was not
// asked for (Restart=on-failure restarts it).
TEST(ExitGuard, APluginThatCallsExitStopsTheRobotAndTheStatusIsNotZero) {
  for (const std::string fault : {"exit", "quick_exit"}) {
    DaemonRig rig(test::shipped_world("seed-arena"));
    rig.start_daemon(rig.write_config(hostile(fault)));
    ASSERT_TRUE(rig.wait_for(moving, 15s)) << fault;
    EXPECT_EQ(rig.daemon().wait_exit(10s), 70) << fault << rig.daemon().stderr_text();
    ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return rx.op == 128; }, 5s)) << fault;
    const auto& seen = rig.seen();
    ASSERT_GE(seen.size(), 2U);
    EXPECT_TRUE(zero_drive(seen[seen.size() - 2])) << fault;
    EXPECT_FALSE(rig.wait_for(moving, 1s)) << fault;
    EXPECT_THAT(rig.daemon().stderr_text(), ::testing::HasSubstr("exit() called by a plugin"));
  }
}

// Configure runs first in a child: its exit() is reported by path and stage, and neither
// the check nor the daemon goes on; the robot is not touched.
TEST(ExitGuard, AConfigureThatCallsExitFailsTheCheckAndTheStartNamingThePath) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto config = rig.write_config(hostile("exit_in_configure"));
  test::Process check({BEHAVE_DAEMON_BIN, "--check-config", config});
  EXPECT_EQ(check.wait_exit(10s), 1);
  EXPECT_THAT(check.stderr_text(), ::testing::HasSubstr("test_hostile.so, called exit()"));
  rig.start_daemon(config);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 1);
  EXPECT_THAT(rig.daemon().stderr_text(), ::testing::HasSubstr("test_hostile.so, called exit()"));
  EXPECT_FALSE(rig.wait_for([](const Rx& rx) { return rx.op >= 0; }, 500ms));
}

// Entry points that misbehave: the check and the daemon exit 1 naming the plugin's path, and
// the robot is not touched (no command reaches the simulator).
TEST(ExitGuard, MisbehavingEntryPointsFailTheCheckAndTheStartNamingThePath) {
  for (const std::string plugin :
       {"test_null_create", "test_throwing_create", "test_throwing_static"}) {
    DaemonRig rig(test::shipped_world("seed-arena"));
    const auto config =
        rig.write_config("[[behaviour]]\nname = \"bad\"\nplugin = \"" + plugin + "\"\n");
    test::Process check({BEHAVE_DAEMON_BIN, "--config", config, "--check-config"});
    EXPECT_EQ(check.wait_exit(10s), 1) << plugin;
    EXPECT_THAT(check.stderr_text(), ::testing::HasSubstr(plugin + ".so")) << plugin;
    rig.start_daemon(config);
    EXPECT_EQ(rig.daemon().wait_exit(10s), 1) << plugin;
    EXPECT_FALSE(rig.wait_for([](const Rx& rx) { return rx.op >= 0; }, 500ms)) << plugin;
  }
}

}  // namespace
}  // namespace behave
