// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/scratch_file.hpp"

#include <filesystem>
#include <fstream>

namespace behave::core {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string write_config(const std::string& text) {
  return behave::test::scratch_file("behaved", text);
}

TEST(Config, TheShippedConfigLoadsWithTheSeedsThreeBehavioursInOrder) {
  auto c = load_config(std::string(BEHAVE_SOURCE_DIR) + "/config/behaved.toml");
  ASSERT_TRUE(c) << c.error();
  ASSERT_EQ(c->behaviours.size(), 3U);
  EXPECT_EQ(c->behaviours[0].name, "docking");
  EXPECT_EQ(c->behaviours[1].name, "obstacle_avoidance");
  EXPECT_EQ(c->behaviours[2].name, "wall_following");
  EXPECT_TRUE(c->behaviours[1].preempts_manual);
  EXPECT_EQ(c->start_mode, "idle");  // a reboot never starts the robot moving
  EXPECT_EQ(c->stream_packets, std::vector<std::uint8_t>(oi::default_stream_packets.begin(),
                                                         oi::default_stream_packets.end()));
}

// The parser's own list of what it reads, which behaved.toml(5) is generated from: every
// table's keys, with the values each accepts where it checks them.
TEST(Config, TheCatalogueListsEveryKeyTheParserReadsWithItsValues) {
  const auto keys = config_catalogue();
  EXPECT_EQ(keys.at("robot.baud"), "19200, 57600 or 115200");
  EXPECT_EQ(keys.at("control.realtime_priority"), "0..98");
  EXPECT_EQ(keys.at("control.period_ms"), "5..100");
  EXPECT_EQ(keys.at("socket.max_clients"), "1..1024");
  EXPECT_EQ(keys.at("behaviour.memory_budget_mib"), "0..4096");
  EXPECT_EQ(keys.at("plugins.dir"), "");
  EXPECT_TRUE(keys.contains("behaviour.params"));
  EXPECT_TRUE(keys.contains("behaviour.name"));
  EXPECT_FALSE(keys.contains("behaviour[0].name")) << "entries are listed once, by table";
  // Each key listed is one the parser takes: set to its type's zero or empty value, nothing
  // says "unknown key".
  for (const auto& [key, values] : keys) {
    (void)values;
    const auto dot = key.find('.');
    if (dot == std::string::npos || key.starts_with("behaviour")) continue;
    const std::string text = "[" + key.substr(0, dot) + "]\n" + key.substr(dot + 1) + " = \"x\"\n";
    const auto c = parse_config(text, "k.toml");
    if (!c) {
      EXPECT_THAT(c.error(), Not(HasSubstr("unknown key"))) << key;
    }
  }
}

TEST(Config, AnIntegerOutOfItsRangeNamesTheRange) {
  auto c = parse_config("[control]\nquarantine_after = 0\n", "q.toml");
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr("q.toml:2:20: control.quarantine_after: must be 1..1000"));
  c = parse_config("[socket]\nreserved_clients = 1024\n", "r.toml");
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr("socket.reserved_clients: must be 0..1023"));
}

TEST(Config, AnEmptyFileIsAllDefaults) {
  auto c = load_config(write_config(""));
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->period_ms, 15.0);
  EXPECT_EQ(c->device, "/dev/create2");
  EXPECT_TRUE(c->behaviours.empty());
}

TEST(Config, TextInMemoryReadsAsAFileWouldUnderTheNameGiven) {
  auto c = parse_config("[control]\nperiod_ms = 20\n", "mem.toml");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->period_ms, 20.0);
  EXPECT_EQ(c->source, "mem.toml");
  c = parse_config("[control]\nperiod_ms = nan\n", "mem.toml");
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr("mem.toml:2:13: control.period_ms"));
  c = parse_config("[control\n", "mem.toml");
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr("mem.toml:1:"));
}

// Found by the config fuzzer: an empty name was accepted, and no API request can name it.
TEST(Config, ABehavioursNameIsAWordThatTheApiCanName) {
  for (const std::string bad : {"\"\"", "\"two words\"", "\"tab\\there\"", "\"é\""}) {
    const auto c = parse_config("[[behaviour]]\nname = " + bad + "\n", "b.toml");
    ASSERT_FALSE(c) << bad;
    EXPECT_THAT(c.error(), HasSubstr("b.toml:2:8: behaviour[0].name: must be 1 to 64")) << bad;
  }
  EXPECT_TRUE(parse_config("[[behaviour]]\nname = \"wall_following-2.b\"\n", "b.toml"));
}

TEST(Config, ParamsKeepTheirTypesAndPositions) {
  const auto path = write_config(
      "[[behaviour]]\nname = \"w\"\n[behaviour.params]\nside = \"left\"\nkp = 0.5\nn = 3\non = "
      "true\n");
  auto c = load_config(path);
  ASSERT_TRUE(c) << c.error();
  const auto& p = c->behaviours[0].params;
  EXPECT_EQ(p.text("side", ""), "left");
  EXPECT_EQ(p.number("kp", 0), 0.5);
  EXPECT_EQ(p.integer("n", 0), 3);
  EXPECT_TRUE(p.flag("on", false));
  EXPECT_EQ(p.where("kp"), path + ":5:6");
  EXPECT_EQ(c->behaviours[0].plugin, "w");
}

TEST(Config, AnUnknownKeyNamesFileLineColumnAndKey) {
  const auto path = write_config("[control]\nperiod_ms = 15\nperoid_ms = 20\n");
  auto c = load_config(path);
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr(path + ":3:1: control.peroid_ms: unknown key"));
}

TEST(Config, AWrongTypeNamesTheValuesPosition) {
  const auto path = write_config("[robot]\nbaud = \"fast\"\n");
  auto c = load_config(path);
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr(path + ":2:8: robot.baud: expected an integer"));
}

TEST(Config, OutOfRangeValuesAreRefused) {
  auto c = load_config(write_config("[control]\nperiod_ms = 500\n"));
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(),
              HasSubstr("control.period_ms: must be a finite number between 5 and 100, not 500"));
}

// nan compares false with everything: every float key must still refuse it, with its place.
TEST(Config, NanAndInfinityAreRefusedForEveryFloatKey) {
  for (const std::string key :
       {"[control]\nmax_wheel_speed_mm_s", "[control]\nmanual_timeout_ms", "[control]\nperiod_ms",
        "[control]\nstale_after_ms", "[control]\ncliff_hold_ms", "[control]\nbump_creep_mm_s",
        "[robot]\nreconnect_max_s", "[robot]\nstream_timeout_ms", "[robot]\nkeep_awake_s",
        "[control]\nstuck_limit_ms", "[control]\nframe_grace_ms"}) {
    for (const std::string value : {"nan", "inf", "-inf"}) {
      const auto path = write_config(key + " = " + value + "\n");
      auto c = load_config(path);
      ASSERT_FALSE(c) << key << " = " << value;
      EXPECT_THAT(c.error(), HasSubstr(path + ":2:")) << c.error();
      EXPECT_THAT(c.error(), HasSubstr("must be a finite number")) << c.error();
    }
  }
}

TEST(Config, TheSupervisorsAndTheGuardsLimitsAreBounded) {
  EXPECT_THAT(load_config(write_config("[control]\nstuck_limit_ms = 10\n")).error(),
              HasSubstr("control.stuck_limit_ms: must be a finite number between 100 and 60000"));
  const std::string entry = "[[behaviour]]\nname = \"a\"\n";
  EXPECT_THAT(load_config(write_config(entry + "step_memory_budget_kib = -1\n")).error(),
              HasSubstr("step_memory_budget_kib: must be 0..1048576"));
  EXPECT_THAT(load_config(write_config(entry + "memory_budget_mib = 5000\n")).error(),
              HasSubstr("memory_budget_mib: must be 0..4096"));
  auto c =
      load_config(write_config("[control]\nstuck_limit_ms = 250\n[plugins]\n"
                               "state_dir = \"/var/tmp/b\"\n" +
                               entry + "step_memory_budget_kib = 8\nmemory_budget_mib = 2\n"));
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->stuck_limit_ms, 250.0);
  EXPECT_EQ(c->state_dir, "/var/tmp/b");
  EXPECT_EQ(c->behaviours[0].step_memory_budget_kib, 8);
  EXPECT_EQ(c->behaviours[0].memory_budget_mib, 2);
}

// What passed the check and then failed only at start, each now refused with the key's place.
TEST(Config, EveryValueThatWouldFailAtStartIsRefusedAtItsKey) {
  struct Case {
    std::string text, where, message;
  };
  const std::vector<Case> cases{
      {"[robot]\n\nbaud = 9600\n", ":3:8", "robot.baud: must be 19200, 57600 or 115200"},
      {"[socket]\nmode = \"7777777777777777777777777777\"\n", ":2:8",
       "socket.mode: must be an octal mode no more than 0777"},
      {"[socket]\nmode = \"1777\"\n", ":2:8", "socket.mode: must be an octal mode"},
      {"[socket]\ngroup = \"no-such-group-here\"\n", ":2:9",
       "socket.group: no such group 'no-such-group-here'"},
      {"[socket]\ncontrol_group = \"nobody-group-x\"\n", ":2:17",
       "socket.control_group: no such group"},
      {"[control]\nquarantine_after = 0\n", ":2:20", "control.quarantine_after: must be"},
      {"[robot]\nstream_retries = 4294967296\n", ":2:18", "robot.stream_retries: must be"},
  };
  for (const auto& c : cases) {
    const auto path = write_config(c.text);
    auto loaded = load_config(path);
    ASSERT_FALSE(loaded) << c.text;
    EXPECT_THAT(loaded.error(), HasSubstr(path + c.where + ": " + c.message)) << loaded.error();
  }
}

TEST(Config, AMissingFileOrADirectoryIsSaidPlainly) {
  auto missing = load_config("/nonexistent/behaved.toml");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error(), "/nonexistent/behaved.toml: no such file");
  const auto dir = std::filesystem::temp_directory_path().string();
  auto directory = load_config(dir);
  ASSERT_FALSE(directory);
  EXPECT_EQ(directory.error(), dir + ": not a regular file");
}

TEST(Config, AStreamThatDoesNotFitTheSlotIsRefused) {
  auto c = load_config(write_config("[robot]\nstream_packets = [100, 6, 101, 4]\n"));
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(),
              HasSubstr(":2:18: robot.stream_packets: the stream frame must be 1..172 bytes"));
}

// Each packet streams twice by default (both copies must agree); a list that fits once but
// not twice names the size and the copies, and fits with stream_copies = 1.
TEST(Config, AStreamThatFitsOnceButNotTwiceIsRefusedUnlessOneCopyIsAsked) {
  const std::string list = "[robot]\nstream_packets = [101, 4, 5, 3, 1, 106]\n";
  auto twice = load_config(write_config(list));
  ASSERT_FALSE(twice);
  EXPECT_THAT(twice.error(), HasSubstr(":2:18: robot.stream_packets: the stream frame must be "
                                       "1..172 bytes to fit the 15 ms slot (it is 187 bytes "
                                       "with 2 copies)"));
  auto once = load_config(write_config(list + "stream_copies = 1\n"));
  ASSERT_TRUE(once) << once.error();
  EXPECT_EQ(once->stream_copies, 1);
  EXPECT_EQ(load_config(write_config(""))->stream_copies, 2);
}

TEST(Config, StreamCopiesAreOneOrTwo) {
  auto c = load_config(write_config("[robot]\nstream_copies = 3\n"));
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr(":2:17: robot.stream_copies: must be 1 or 2"));
}

TEST(Config, UnknownPacketIdsAreRefused) {
  auto c = load_config(write_config("[robot]\nstream_packets = [7, 99]\n"));
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr("robot.stream_packets: not an OI packet or group id"));
}

TEST(Config, ABadModeNameIsRefused) {
  auto c = load_config(write_config("[robot]\noi_mode = \"turbo\"\n"));
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr("robot.oi_mode: must be \"safe\" or \"full\""));
  c = load_config(write_config("[control]\nstart_mode = \"docked\"\n"));
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr("control.start_mode: must be idle, auto or manual"));
}

TEST(Config, ABehaviourNeedsANameAndNamesAreUnique) {
  auto c = load_config(write_config("[[behaviour]]\nplugin = \"x\"\n"));
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr("behaviour[0].name: missing required key"));
  c = load_config(write_config("[[behaviour]]\nname = \"a\"\n[[behaviour]]\nname = \"a\"\n"));
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr(":3:1: behaviour[1].name: behaviour 'a' is listed twice"));
}

TEST(Config, NestedParamsAreRefused) {
  auto c = load_config(
      write_config("[[behaviour]]\nname = \"a\"\n[behaviour.params]\ngains = [1, 2]\n"));
  ASSERT_FALSE(c);
  EXPECT_THAT(
      c.error(),
      HasSubstr(":4:9: behaviour[0].params.gains: params are numbers, booleans or strings"));
}

TEST(Config, ASyntaxErrorHasItsPosition) {
  const auto path = write_config("[robot\n");
  auto c = load_config(path);
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr(path + ":1:"));
}

}  // namespace
}  // namespace behave::core
