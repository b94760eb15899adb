// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Quarantines that outlive the process: the record file, and applying it to a new set.
#include "behave/core/quarantine_store.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "behave/core/plugin_loader.hpp"
#include "support/core_fixtures.hpp"

namespace behave::core {
namespace {

using ::testing::HasSubstr;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("behave-state-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(QuarantineStore, WhatIsSavedIsLoadedBackAndNoFileHoldsNothing) {
  const auto dir = fresh_dir("roundtrip");
  const auto prepared = prepare_state_dir(dir.string());
  ASSERT_TRUE(prepared) << prepared.error();
  EXPECT_EQ(std::filesystem::status(dir).permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_all);
  QuarantineStore store(*prepared / "quarantine.json");
  ASSERT_TRUE(store.load());
  EXPECT_TRUE(store.load()->empty());
  const std::vector<QuarantineRecord> records{
      {"hostile", "/opt/p/hostile.so", {1, 2, 3, 4}, "stuck in step over 1000 ms"},
      {"other", "/opt/p/other.so", {5, 6, 7, 8}, "why"}};
  ASSERT_TRUE(store.save(records));
  const auto loaded = store.load();
  ASSERT_TRUE(loaded) << loaded.error();
  EXPECT_EQ(*loaded, records);
  std::filesystem::remove_all(dir);
}

TEST(QuarantineStore, AGarbledFileIsAnErrorNamingIt) {
  const auto dir = fresh_dir("garbled");
  ASSERT_TRUE(prepare_state_dir(dir.string()));
  std::ofstream(dir / "quarantine.json") << "{not json";
  const auto loaded = QuarantineStore(dir / "quarantine.json").load();
  ASSERT_FALSE(loaded);
  EXPECT_THAT(loaded.error(), HasSubstr("quarantine.json: not a quarantine record"));
  std::filesystem::remove_all(dir);
}

// Another local user could plant records (or remove them) through a link or their own
// directory: the state directory must be a directory of this user's own.
TEST(QuarantineStore, AStateDirectoryThatIsALinkIsRefused) {
  const auto dir = fresh_dir("real"), link = fresh_dir("link");
  std::filesystem::create_directory(dir);
  std::filesystem::create_directory_symlink(dir, link);
  const auto prepared = prepare_state_dir(link.string());
  ASSERT_FALSE(prepared);
  EXPECT_THAT(prepared.error(), HasSubstr("is not a directory of this user's own"));
  std::filesystem::remove(link);
  std::filesystem::remove_all(dir);
}

// The record applies to the same behaviour from the same file; a changed file drops it.
TEST(QuarantineStore, ARecordQuarantinesItsBehaviourUntilThePluginFileChanges) {
  std::vector<GuardedBehaviour> set;
  set.push_back(test::scripted("a"));
  set.push_back(test::scripted("b"));
  const auto& loaded = set[1].plugin();
  QuarantineRecord same{"b", loaded.path(), loaded.identity(), "stuck in step over 1000 ms"};
  auto changed = same;
  changed.behaviour = "a";
  changed.identity.modified_ns += 1;
  auto absent = same;
  absent.behaviour = "not_in_this_set";
  const auto kept = apply_quarantines({same, changed, absent}, set);
  ASSERT_EQ(kept.size(), 2U);
  EXPECT_EQ(kept[0], same);
  EXPECT_EQ(kept[1], absent) << "kept for when it comes back";
  EXPECT_FALSE(set[0].quarantined());
  EXPECT_TRUE(set[1].quarantined());
  EXPECT_EQ(std::string(set[1].quarantine_reason()), "stuck in step over 1000 ms");
  EXPECT_NE(loaded.identity().inode, 0U);  // the loader recorded which file it was
}

}  // namespace
}  // namespace behave::core
