// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Reload, against behave-sim with real plugin files: a plugin rebuilt between two reloads
// runs its new code, and a slow configure never holds up the commands to the robot.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>

#include "support/api_client.hpp"
#include "support/daemon_rig.hpp"

namespace behave {
namespace {

using test::DaemonRig;
using test::Rx;
using namespace std::chrono_literals;

bool drive_at(const Rx& rx, int mm_s) {
  return rx.op == 145 &&
         rx.data == std::vector<int>{mm_s >> 8, mm_s & 0xff, mm_s >> 8, mm_s & 0xff};
}

std::string test_plugin(const std::string& name) {
  return std::string(BEHAVE_TEST_PLUGIN_DIR) + "/" + name + ".so";
}

nlohmann::json reload(DaemonRig& rig) {
  test::ApiClient c(rig.socket_path());
  if (!c.receive_class("VERSION")) return nlohmann::json::object();
  const auto reply = c.request({{"class", "reload"}}, 60s);
  return reply ? *reply : nlohmann::json::object();
}

// A rebuild replaces the file as the linker and `install` do: a new file renamed over the
// old (copying over a loaded library in place changes the code under the running process).
// The old build stays resident (GNU unique symbols), so dlopen of the same path alone would
// give the old code back.
void rebuild(const std::string& from, const std::string& to) {
  std::filesystem::copy_file(from, to + ".new");
  std::filesystem::rename(to + ".new", to);
}

TEST(Reload, APluginRebuiltBetweenTwoReloadsRunsItsNewCode) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto plugin = rig.dir() + "/versioned.so";
  std::filesystem::copy_file(test_plugin("test_versioned_1"), plugin);
  rig.start_daemon(
      rig.write_config("[[behaviour]]\nname = \"cruise\"\nplugin = \"" + plugin + "\"\n"));
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drive_at(rx, 100); }, 15s));
  EXPECT_EQ(reload(rig).value("class", ""), "OK");  // unchanged: the same code
  ASSERT_TRUE(rig.wait_for_after(
      DaemonRig::mark(), [](const Rx& rx) { return drive_at(rx, 100); }, 5s));

  rebuild(test_plugin("test_versioned_2"), plugin);
  const auto reply = reload(rig);
  EXPECT_EQ(reply.value("class", ""), "OK") << reply.dump() << rig.daemon().stderr_text();
  EXPECT_TRUE(rig.wait_for([](const Rx& rx) { return drive_at(rx, 200); }, 5s))
      << "still the old build after the reload";

  rebuild(test_plugin("test_versioned_1"), plugin);
  EXPECT_EQ(reload(rig).value("class", ""), "OK");
  EXPECT_TRUE(rig.wait_for_after(
      DaemonRig::mark(), [](const Rx& rx) { return drive_at(rx, 100); }, 5s))
      << "back to the first build";
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 0);
}

// A configure that takes 3 s runs on the reload worker: the drive commands keep coming at
// the tick rate meanwhile (before, they stopped for the whole 3 s). The bound is generous
// (1 s) so that a busy machine does not fail it; the stall it catches is 3 s.
TEST(Reload, ASlowConfigureNeverHoldsUpTheCommandsToTheRobot) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto cruise = test::scripted_behaviour("cruise", 100, 100);
  const auto config = rig.write_config(cruise);
  rig.start_daemon(config);
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drive_at(rx, 100); }, 15s));
  rig.write_config(
      "[[behaviour]]\nname = \"slow\"\nplugin = \"test_hostile\"\n"
      "[behaviour.params]\nfault = \"slow_configure\"\nconfigure_ms = 3000\n"
      "drive_mm_s = 200\n\n" +
      cruise);
  test::ApiClient c(rig.socket_path());
  ASSERT_TRUE(c.receive_class("VERSION"));
  ASSERT_TRUE(c.send({{"class", "reload"}}));
  double last_t = -1, longest_gap_s = 0;
  const auto swapped = rig.wait_for(
      [&](const Rx& rx) {
        if (rx.op != 145) return false;
        if (last_t >= 0) longest_gap_s = std::max(longest_gap_s, rx.t - last_t);
        last_t = rx.t;
        return drive_at(rx, 200);
      },
      30s);
  ASSERT_TRUE(swapped) << "the slow behaviour never took over" << rig.daemon().stderr_text();
  EXPECT_LT(longest_gap_s, 1.0) << "no drive command for " << longest_gap_s << " s";
  const auto reply = c.receive_class("OK", 10s);
  EXPECT_TRUE(reply);
}

// A reload whose plugin exits in configure is refused, naming the plugin, and the running
// set keeps driving: the check ran in its own process.
TEST(Reload, APluginThatExitsInConfigureIsRefusedAndTheRunningSetStays) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto cruise = test::scripted_behaviour("cruise", 100, 100);
  rig.start_daemon(rig.write_config(cruise));
  ASSERT_TRUE(rig.wait_for([](const Rx& rx) { return drive_at(rx, 100); }, 15s));
  rig.write_config(
      "[[behaviour]]\nname = \"bad\"\nplugin = \"test_hostile\"\n"
      "[behaviour.params]\nfault = \"exit_in_configure\"\n\n" +
      cruise);
  const auto reply = reload(rig);
  EXPECT_EQ(reply.value("class", ""), "ERROR") << reply.dump();
  EXPECT_THAT(reply.value("message", ""), ::testing::HasSubstr("test_hostile.so"));
  EXPECT_TRUE(rig.wait_for_after(
      DaemonRig::mark(), [](const Rx& rx) { return drive_at(rx, 100); }, 5s));
  EXPECT_FALSE(rig.daemon().wait_exit(0ms));
}

}  // namespace
}  // namespace behave
