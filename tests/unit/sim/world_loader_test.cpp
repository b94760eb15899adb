// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/world_loader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/scratch_file.hpp"

#include <filesystem>
#include <fstream>

namespace behave::sim {
namespace {

using ::testing::HasSubstr;

std::string shipped(const std::string& name) {
  return std::string(BEHAVE_SOURCE_DIR) + "/config/worlds/" + name + ".toml";
}

std::string write_temp(const std::string& text) {
  return behave::test::scratch_file("behave-world", text);
}

TEST(WorldLoader, LoadsEveryShippedWorld) {
  for (const auto* name : {"dock-approach", "seed-arena", "corners", "room"}) {
    auto world = load_world(shipped(name));
    ASSERT_TRUE(world) << world.error();
    EXPECT_EQ(world->name, name);
    EXPECT_FALSE(world->starts.empty());
    EXPECT_FALSE(world->walls.empty());
  }
}

// Every world file shipped, the held-out and the unseen homes too, loads and has a start.
TEST(WorldLoader, EveryWorldFileLoads) {
  int homes = 0;
  for (const auto& dir : {std::string("/config/worlds"), std::string("/config/worlds/homes"),
                          std::string("/config/worlds/unseen")}) {
    for (const auto& entry : std::filesystem::directory_iterator(BEHAVE_SOURCE_DIR + dir)) {
      if (entry.path().extension() != ".toml") continue;
      auto world = load_world(entry.path().string());
      ASSERT_TRUE(world) << world.error();
      EXPECT_FALSE(world->starts.empty()) << entry.path();
      homes += dir.ends_with("homes") && world->has_dock;
    }
  }
  EXPECT_GE(homes, 10);
}

TEST(WorldLoader, ReadsTheDockAndConvertsDegrees) {
  auto world = load_world(shipped("dock-approach"));
  ASSERT_TRUE(world);
  EXPECT_TRUE(world->has_dock);
  EXPECT_NEAR(world->dock.pose.heading_rad, degrees_to_radians(90), 1e-12);
  EXPECT_DOUBLE_EQ(world->dock.buoy_range_mm, 2000);
}

TEST(WorldLoader, RoomHasObstaclesAndACliff) {
  auto world = load_world(shipped("room"));
  ASSERT_TRUE(world);
  EXPECT_EQ(world->obstacles.size(), 3U);
  EXPECT_EQ(world->cliffs.size(), 1U);
}

TEST(WorldLoader, ReadsPartHeightObstaclesRugsThresholdsAndDarkFloors) {
  auto world = parse_world(
      "name = \"x\"\n[[start]]\nx_mm = 1\ny_mm = 2\nheading_deg = 0\n"
      "[[obstacle]]\nblocks_ir = false\npoints = [[0, 0], [10, 0], [10, 10]]\n"
      "[[obstacle]]\npoints = [[0, 0], [10, 0], [10, 10]]\n"
      "[[rug]]\npoints = [[0, 0], [10, 0], [10, 10]]\n"
      "[[threshold]]\nspeed_factor = 0.4\npoints = [[0, 0], [10, 0], [10, 10]]\n"
      "[[dark_floor]]\npoints = [[0, 0], [10, 0], [10, 10]]\n",
      "inline.toml");
  ASSERT_TRUE(world) << world.error();
  ASSERT_EQ(world->obstacles.size(), 2U);
  EXPECT_FALSE(world->obstacles[0].blocks_ir);
  EXPECT_TRUE(world->obstacles[0].blocks_body);
  EXPECT_TRUE(world->obstacles[1].blocks_ir);
  ASSERT_EQ(world->floor_patches.size(), 2U);
  EXPECT_DOUBLE_EQ(world->floor_patches[0].speed_factor, 0.85);  // a rug's default slip
  EXPECT_DOUBLE_EQ(world->floor_patches[1].speed_factor, 0.4);
  EXPECT_EQ(world->dark_floors.size(), 1U);
  auto bad = parse_world(
      "[[start]]\nx_mm = 1\ny_mm = 2\nheading_deg = 0\n"
      "[[rug]]\nspeed_factor = nan\npoints = [[0, 0], [10, 0], [10, 10]]\n",
      "bad.toml");
  ASSERT_FALSE(bad);
  EXPECT_THAT(bad.error(), HasSubstr("bad.toml:6:16: rug[0].speed_factor"));
}

TEST(WorldLoader, UnknownKeyNamesFileLineColumnAndKey) {
  const auto path = write_temp(
      "name = \"x\"\n[[start]]\nx_mm = 1\ny_mm = 2\nheading_deg = 0\n"
      "\n[dock]\nx_mm = 0\ny_mm = 0\nheading_deg = 0\nbuoy_rnage_mm = 3\n");
  auto world = load_world(path);
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(), HasSubstr(path + ":11:1: dock.buoy_rnage_mm: unknown key"));
}

TEST(WorldLoader, WrongTypeIsAnError) {
  const auto path = write_temp("[[start]]\nx_mm = \"far\"\ny_mm = 2\nheading_deg = 0\n");
  auto world = load_world(path);
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(), HasSubstr(":2:8: start[0].x_mm: expected a number"));
}

TEST(WorldLoader, OutOfRangeParameterIsAnError) {
  const auto path =
      write_temp("[[start]]\nx_mm = 1\ny_mm = 2\nheading_deg = 0\n[noise]\nir_dropout = 2\n");
  auto world = load_world(path);
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(),
              HasSubstr(":6:14: noise.ir_dropout: must be a finite number between 0 and 1"));
}

TEST(WorldLoader, SyntaxErrorHasItsPosition) {
  const auto path = write_temp("[[start]\nx_mm = 1\n");
  auto world = load_world(path);
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(), HasSubstr(path + ":1:"));
}

TEST(WorldLoader, AWorldNeedsAStartPose) {
  const auto path = write_temp("name = \"empty\"\n");
  auto world = load_world(path);
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(), HasSubstr("at least one [[start]]"));
}

TEST(WorldLoader, BadPointIsAnError) {
  const auto path = write_temp(
      "[[start]]\nx_mm = 1\ny_mm = 2\nheading_deg = 0\n[[wall]]\npoints = [[0, 0], [1]]\n");
  auto world = load_world(path);
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(), HasSubstr("wall[0].points: each point must be [x_mm, y_mm]"));
}

TEST(WorldLoader, ANanOrFarAwayCoordinateIsRefusedAtItsPosition) {
  const std::string start = "[[start]]\nx_mm = 1\ny_mm = 2\nheading_deg = 0\n";
  auto world = parse_world(start + "[[wall]]\npoints = [[0, 0], [nan, 5]]\n", "w.toml");
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(), HasSubstr("w.toml:6:19:"));
  EXPECT_THAT(world.error(), HasSubstr("finite and within"));
  world = parse_world(start + "[[wall]]\npoints = [[0, 0], [2e6, 5]]\n", "w.toml");
  ASSERT_FALSE(world);
  world = parse_world("[[start]]\nx_mm = inf\ny_mm = 2\nheading_deg = 0\n", "w.toml");
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(), HasSubstr("w.toml:2:8: start[0].x_mm: must be a finite number"));
  world = parse_world("[[start]]\nx_mm = 1\ny_mm = 2\nheading_deg = nan\n", "w.toml");
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(), HasSubstr("start[0].heading_deg"));
}

TEST(WorldLoader, MissingFileIsAnError) {
  auto world = load_world("/nonexistent/world.toml");
  ASSERT_FALSE(world);
  EXPECT_THAT(world.error(), HasSubstr("/nonexistent/world.toml"));
}

}  // namespace
}  // namespace behave::sim

namespace behave::sim {
namespace {

TEST(WorldLoader, OverridesSetOneValueBeforeItIsRead) {
  auto world =
      load_world(shipped("seed-arena"),
                 {"dock.buoy_lobe_deg=25", "receivers.side_fov_deg=60", "noise.ir_dropout=0.1"});
  ASSERT_TRUE(world) << world.error();
  EXPECT_NEAR(world->dock.buoy_lobe_deg, 25.0, 1e-9);
  EXPECT_NEAR(world->receivers.side_fov_deg, 60.0, 1e-9);
  EXPECT_NEAR(world->noise.ir_dropout, 0.1, 1e-9);
}

TEST(WorldLoader, ABadOverrideIsRefusedWithWhatWasWrong) {
  auto malformed = load_world(shipped("seed-arena"), {"dock.buoy_lobe_deg"});
  ASSERT_FALSE(malformed);
  EXPECT_THAT(malformed.error(), HasSubstr("expected table.key=value"));
  auto unknown = load_world(shipped("seed-arena"), {"dock.nonsense=3"});
  ASSERT_FALSE(unknown);
  EXPECT_THAT(unknown.error(), HasSubstr("(--set): dock.nonsense: unknown key"));
  auto out_of_range = load_world(shipped("seed-arena"), {"noise.ir_dropout=2"});
  ASSERT_FALSE(out_of_range);
  EXPECT_THAT(out_of_range.error(), HasSubstr("noise.ir_dropout"));
  EXPECT_FALSE(load_world(shipped("seed-arena"), {"dock.buoy_lobe_deg=twenty"}));
}

}  // namespace
}  // namespace behave::sim
