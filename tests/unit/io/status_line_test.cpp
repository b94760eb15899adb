// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// STATUS is built once per published snapshot and shared: every status reply and every
// watcher of that snapshot gets the same line, and a new snapshot, link state or word from
// the supervisor builds a new one.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "behave/io/control_api.hpp"

namespace behave::io {
namespace {

struct StatusRig {
  asio::io_context io;
  LoopChannels channels;
  StatusSnapshot snapshot;
  std::vector<std::string> names{"docking", "wall_following"};
  LinkState link = LinkState::streaming;
  bool stalled = false;
  ControlApi api{
      io, channels,
      ApiSources{snapshot, names, link, [] { return nlohmann::json::object(); }, [](ChangeDone) {},
                 [this] {
                   return ControlWord{stalled, stalled ? "docking" : ""};
                 },
                 [this] { channels.status.take(snapshot); }}};
};

// The control thread writes a tick's commands before the I/O thread drains its output: a
// status asked for in between takes the newest snapshot, not the one drained last.
TEST(StatusLine, AStatusShowsTheNewestPublishedSnapshotNotTheLastDrained) {
  StatusRig rig;
  rig.snapshot.output.mode = core::DaemonMode::idle;
  EXPECT_EQ(rig.api.status()["mode"], "idle");
  StatusSnapshot published;
  published.output.mode = core::DaemonMode::automatic;
  published.stats.ticks = 9;
  rig.channels.status.publish(published);
  EXPECT_EQ(rig.api.status()["mode"], "auto");
  published.output.mode = core::DaemonMode::manual;
  published.stats.ticks = 10;
  rig.channels.status.publish(published);
  EXPECT_EQ(nlohmann::json::parse(*rig.api.status_line())["mode"], "manual");
}

TEST(StatusLine, OneSnapshotIsOneSharedLine) {
  StatusRig rig;
  rig.snapshot.stats.ticks = 7;
  const auto first = rig.api.status_line();
  for (int watcher = 0; watcher < 64; ++watcher)
    EXPECT_EQ(rig.api.status_line().get(), first.get());
  const auto j = nlohmann::json::parse(*first);
  EXPECT_EQ(j["class"], "STATUS");
  EXPECT_EQ(j["control"], "running");
  EXPECT_EQ(first->back(), '\n');
}

TEST(StatusLine, ANewSnapshotLinkStateOrSupervisorWordBuildsANewLine) {
  StatusRig rig;
  auto line = rig.api.status_line();
  const auto changed = [&] {
    auto next = rig.api.status_line();
    const bool is_new = next.get() != line.get();
    line = next;
    return is_new;
  };
  rig.snapshot.stats.ticks = 8;
  EXPECT_TRUE(changed());
  rig.link = LinkState::stalled;
  EXPECT_TRUE(changed());
  EXPECT_EQ(nlohmann::json::parse(*line)["link"], "stalled");
  rig.stalled = true;
  EXPECT_TRUE(changed());
  const auto stalled = nlohmann::json::parse(*line);
  EXPECT_EQ(stalled["control"], "stalled");
  EXPECT_EQ(stalled["stalled_in"], "docking");
  EXPECT_EQ(stalled["action"], "stop");
  EXPECT_FALSE(changed());
}

}  // namespace
}  // namespace behave::io
