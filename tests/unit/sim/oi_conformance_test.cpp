// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The simulated robot's Open Interface: modes, what each mode accepts, queries and streams.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "behave/oi/packets.hpp"
#include "support/sim_host.hpp"

namespace behave::sim {
namespace {

using test::box_world;
using test::SimHost;
using ::testing::ElementsAre;
using namespace std::chrono_literals;

OiMode mode_of(SimHost& host) {
  return host.sim.oi().mode();
}

TEST(OiModes, PowerUpIsOffAndOffListensOnlyForStart) {
  SimHost host(box_world());
  EXPECT_EQ(mode_of(host), OiMode::off);
  host.send(oi::encode_safe());
  host.send(oi::encode_drive_direct({200, 200}));
  host.send(oi::encode_sensors(35));
  host.run(50ms);
  EXPECT_EQ(mode_of(host), OiMode::off);
  EXPECT_TRUE(host.raw.empty());
  EXPECT_EQ(host.sim.body().left_mm_s(), 0.0);
}

TEST(OiModes, StartSafeFullAndStopFollowTheSpec) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  EXPECT_EQ(mode_of(host), OiMode::passive);
  host.send(oi::encode_safe());
  EXPECT_EQ(mode_of(host), OiMode::safe);
  host.send(oi::encode_full());
  EXPECT_EQ(mode_of(host), OiMode::full);
  host.send(oi::encode_safe());
  EXPECT_EQ(mode_of(host), OiMode::safe);
  host.send(oi::encode_start());
  EXPECT_EQ(mode_of(host), OiMode::passive);
  host.send(oi::encode_stop());
  EXPECT_EQ(mode_of(host), OiMode::off);
}

// Reset takes seconds on a real robot: the banner comes out line by line over the boot, and
// the robot takes no command until it has booted.
TEST(OiModes, ResetBootsForSecondsPrintingItsBannerAndIgnoringCommands) {
  World w = box_world();
  w.reset_boot_s = 2.0;
  SimHost host(std::move(w));
  host.send(oi::encode_start());
  host.send(oi::encode_reset());
  const std::string banner(reset_banner());
  const auto text = [&] { return std::string(host.raw.begin(), host.raw.end()); };
  host.run(10ms);
  EXPECT_FALSE(text().empty());
  EXPECT_LT(text().size(), banner.size() / 4);  // the first line or so, not all of it
  host.send(oi::encode_start());                // while booting: lost
  host.run(1s);
  EXPECT_EQ(mode_of(host), OiMode::off);
  EXPECT_LT(text().size(), banner.size());
  host.run(1s);
  EXPECT_EQ(text(), banner);
  host.send(oi::encode_start());
  EXPECT_EQ(mode_of(host), OiMode::passive);
  EXPECT_EQ(host.sim.counters().bytes_ignored_booting, 1U);
}

TEST(OiModes, SeekDockAndCleaningCommandsLeaveThePassiveRobotStill) {
  for (auto op : {143, 134, 135, 136}) {
    SimHost host(box_world());
    host.send(oi::encode_start());
    host.send(oi::encode_full());
    host.send({static_cast<std::uint8_t>(op)});
    EXPECT_EQ(mode_of(host), OiMode::passive) << op;
  }
}

TEST(OiModes, PassiveIgnoresDriveCommands) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  host.send(oi::encode_drive_direct({200, 200}));
  host.run(200ms);
  EXPECT_EQ(host.sim.body().left_mm_s(), 0.0);
  EXPECT_EQ(host.sim.body().pose().position_mm, Vec2(3000, 3000));
}

TEST(OiModes, SafeAcceptsDriveDirectAndDrive) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  host.send(oi::encode_safe());
  host.send(oi::encode_drive_direct({100, 300}));
  EXPECT_EQ(host.sim.oi().wheels(), (DriveCommand{100, 300}));
  host.send(oi::encode_drive(-200, 500));
  EXPECT_EQ(host.sim.oi().wheels(), DriveCommand::from_velocity_radius(-200, 500));
}

TEST(OiModes, ResetGoesOffAndPrintsTheBanner) {
  SimHost host(box_world());
  host.start();
  host.send(oi::encode_reset());
  host.run(3s);  // the boot (2.5 s by default)
  EXPECT_EQ(mode_of(host), OiMode::off);
  const std::string text(host.raw.begin(), host.raw.end());
  EXPECT_THAT(text, ::testing::HasSubstr("r3_robot/tags/release-"));
  EXPECT_FALSE(host.sim.oi().streaming());
}

TEST(OiModes, UnknownOpcodesAreCountedAndIgnored) {
  SimHost host(box_world());
  host.send({1, 2, 200, 128});
  EXPECT_EQ(host.sim.counters().unknown_opcodes, 3U);
  EXPECT_EQ(mode_of(host), OiMode::passive);
}

TEST(OiModes, APartialCommandIsWaitedForHoweverLong) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  host.send(oi::encode_safe());
  const auto drive = oi::encode_drive_direct({150, 150});
  host.send(oi::Bytes(drive.begin(), drive.begin() + 3));
  host.run(2s);
  EXPECT_EQ(host.sim.oi().wheels(), DriveCommand::stop());
  host.send(oi::Bytes(drive.begin() + 3, drive.end()));
  EXPECT_EQ(host.sim.oi().wheels(), (DriveCommand{150, 150}));
}

TEST(OiQueries, SensorsGroup100AnswersEightyRawBytes) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  host.send(oi::encode_sensors(100));
  const auto reply = host.sim.take_output();
  ASSERT_EQ(reply.size(), 80U);
  SensorFrame decoded;
  const std::vector<std::uint8_t> ids{100};
  ASSERT_TRUE(oi::decode_query_reply(ids, reply, decoded));
  EXPECT_EQ(decoded.oi_mode, OiMode::passive);
  EXPECT_EQ(decoded.battery_capacity_mah, 2068);
}

TEST(OiQueries, QueryListAnswersInRequestOrderWithGroups) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  host.send(oi::encode_safe());
  const std::vector<std::uint8_t> ids{35, 26, 3};
  host.send(oi::encode_query_list(ids));
  const auto reply = host.sim.take_output();
  ASSERT_EQ(reply.size(), 1U + 2 + 10);
  EXPECT_EQ(reply[0], 2);  // Safe
  EXPECT_EQ(oi::read_u16(reply, 1), 2068);
}

TEST(OiStream, FramesHaveTheExactFormatAndComeEveryFifteenMilliseconds) {
  SimHost host(box_world());
  host.start(oi::encode_safe(), {7, 35, 106});
  const auto frames = host.run(1500ms);
  EXPECT_EQ(frames.size(), 100U);
  EXPECT_EQ(host.parser.stats().bytes_skipped, 0U);
  EXPECT_EQ(host.parser.stats().checksum_errors, 0U);
  for (std::size_t i = 1; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].stamp - frames[i - 1].stamp, 15ms);
  }
  const std::vector<std::uint8_t> ids{7, 35, 106};
  EXPECT_EQ(host.raw.size(), 100 * *oi::stream_frame_size(ids));
  EXPECT_EQ(host.raw[0], 19);
  EXPECT_EQ(host.raw[1], *oi::stream_payload_size(ids));
}

TEST(OiStream, PauseStopsTheStreamAndResumeRestartsItsList) {
  SimHost host(box_world());
  host.start();
  EXPECT_FALSE(host.run(100ms).empty());
  host.send(oi::encode_pause_resume_stream(false));
  EXPECT_TRUE(host.run(200ms).empty());
  host.send(oi::encode_pause_resume_stream(true));
  EXPECT_EQ(host.run(150ms).size(), 10U);
}

TEST(OiStream, StopEndsTheStream) {
  SimHost host(box_world());
  host.start();
  host.run(100ms);
  host.send(oi::encode_stop());
  EXPECT_TRUE(host.run(200ms).empty());
}

TEST(OiStream, AFrameOverTheSlotLimitArrivesCorrupt) {
  SimHost host(box_world());
  host.start(oi::encode_safe(), {100, 6, 101});  // 80+52+28+3 ids = 163 payload, 166 frame
  EXPECT_EQ(host.run(150ms).size(), 10U);
  SimHost overloaded(box_world());
  overloaded.start(oi::encode_safe(), {100, 6, 101, 4});  // 180-byte frame
  EXPECT_TRUE(overloaded.run(150ms).empty());
  EXPECT_GE(overloaded.parser.stats().checksum_errors, 10U);
}

TEST(OiStream, RequestedVelocityPacketsEchoTheLastDriveCommands) {
  SimHost host(box_world());
  host.start(oi::encode_safe(), {39, 40, 41, 42});
  host.send(oi::encode_drive(-200, 500));
  host.send(oi::encode_drive_direct({-20, 30}));
  const auto frame = host.latest();
  EXPECT_EQ(frame.requested_velocity_mm_s, -200);
  EXPECT_EQ(frame.requested_radius_mm, 500);
  EXPECT_EQ(frame.requested_right_velocity_mm_s, 30);
  EXPECT_EQ(frame.requested_left_velocity_mm_s, -20);
}

}  // namespace
}  // namespace behave::sim

namespace behave::sim {
namespace {

using test::box_world;
using test::SimHost;
using namespace std::chrono_literals;

TEST(OiOpcodes, EveryOtherOpcodeIsAcceptedInSafeWithItsModelledEffect) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  host.send({130});  // Control: the same as Safe
  EXPECT_EQ(host.sim.oi().mode(), OiMode::safe);
  host.send({129, 11});          // baud 115200: accepted, the pty has no rate
  host.send({138, 13});          // motors: not modelled
  host.send({144, 10, 10, 10});  // PWM motors: not modelled
  host.send({162, 1, 1});        // scheduling LEDs
  host.send({163, 1, 2, 3, 4});  // digit LEDs raw (broken on real firmware)
  host.send({165, 1});           // buttons
  host.send({167, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});  // schedule
  host.send({168, 0, 12, 0});                                     // set day/time
  host.send(oi::encode_leds(4, 0, 128));
  host.send(oi::encode_digit_leds_ascii({'D', 'O', 'C', 'K'}));
  const std::vector<oi::SongNote> notes{{69, 16}};
  host.send(oi::encode_song(1, notes));
  host.send(oi::encode_play(1));
  EXPECT_EQ(host.sim.oi().mode(), OiMode::safe);
  EXPECT_EQ(host.sim.oi().led_bits, 4);
  EXPECT_EQ(host.sim.oi().digits[0], 'D');
  EXPECT_TRUE(host.sim.oi().song_playing);
  EXPECT_EQ(host.sim.oi().song_number, 1);
  EXPECT_EQ(host.sim.counters().unknown_opcodes, 0U);
  host.send(oi::encode_drive_pwm({255, 255}));
  EXPECT_NEAR(host.sim.oi().wheels().left_mm_s, 500, 1e-9);
  host.send({133});  // Power: the robot powers down
  EXPECT_EQ(host.sim.oi().mode(), OiMode::off);
}

TEST(OiOpcodes, PlayingAnUndefinedSongDoesNothing) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  host.send(oi::encode_safe());
  host.send(oi::encode_play(3));
  EXPECT_FALSE(host.sim.oi().song_playing);
}

TEST(OiOpcodes, PlayNeedsSafeOrFull) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  const std::vector<oi::SongNote> notes{{69, 16}};
  host.send(oi::encode_song(0, notes));
  host.send(oi::encode_play(0));
  EXPECT_FALSE(host.sim.oi().song_playing);
}

// Packet 37 is 1 only while a song plays: two notes of 16/64 s are half a second.
TEST(OiOpcodes, ASongPlaysForTheSumOfItsNotesThenPacket37IsZero) {
  SimHost host(box_world());
  host.send(oi::encode_start());
  host.send(oi::encode_safe());
  const std::vector<oi::SongNote> notes{{69, 16}, {72, 16}};
  host.send(oi::encode_song(2, notes));
  host.send(oi::encode_play(2));
  host.run(450ms);
  EXPECT_TRUE(host.sim.sense().song_playing);
  host.run(100ms);
  EXPECT_FALSE(host.sim.sense().song_playing);
  EXPECT_EQ(host.sim.sense().song_number, 2);
  host.send(oi::encode_play(2));  // played again, it plays again
  EXPECT_TRUE(host.sim.sense().song_playing);
}

}  // namespace
}  // namespace behave::sim
