// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The out-of-tree example plugin, built against the installed SDK and installed into the
// installed daemon's plugin directory, is found by name and drives the (simulated) robot.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>

#include "support/daemon_rig.hpp"

namespace behave {
namespace {

using test::DaemonRig;
using test::Rx;
using test::shipped_world;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

constexpr int op_drive_direct = 145;

TEST(Sdk, TheInstalledDaemonLoadsTheOutOfTreePluginByNameAndItDrives) {
  DaemonRig rig(shipped_world("seed-arena"));
  ASSERT_TRUE(rig.ready());
  // No plugins.dir: the daemon searches its install's own plugin directory.
  const auto config = rig.dir() + "/behaved.toml";
  std::ofstream(config)
      << "[robot]\ndevice = \"" << rig.dir() << "/create2\"\n"
      << "[control]\nrealtime_priority = 0\nlock_memory = false\nstart_mode = \"auto\"\n"
      << "[socket]\npath = \"" << rig.socket_path() << "\"\n"
      << "[[behaviour]]\nname = \"cruise\"\n"
      << "[behaviour.params]\nspeed_mm_s = 120\n";
  rig.start_daemon(config);
  // Open space at the start pose: both wheels at 120 mm/s, right wheel first, big-endian.
  const auto drive = rig.wait_for([](const Rx& rx) {
    return rx.op == op_drive_direct && rx.data == std::vector{0, 120, 0, 120};
  });
  ASSERT_TRUE(drive) << rig.daemon().stderr_text();
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait_exit(10s), 0);
  EXPECT_THAT(rig.daemon().stderr_text(), HasSubstr(BEHAVE_INSTALLED_PLUGIN_DIR));
}

}  // namespace
}  // namespace behave
