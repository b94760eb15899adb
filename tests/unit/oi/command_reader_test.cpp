// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/command_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "behave/oi/commands.hpp"
#include "behave/oi/opcodes.hpp"

namespace behave::oi {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

// Feeds one encoded command and returns the single command the robot side reads back.
RobotCommand read_back(const Bytes& bytes) {
  CommandReader reader;
  const auto commands = reader.feed(bytes);
  EXPECT_EQ(commands.size(), 1U);
  EXPECT_FALSE(reader.has_partial_command());
  return commands.empty() ? RobotCommand{} : commands.front();
}

TEST(CommandReader, EveryModeCommandRoundTrips) {
  for (const auto& bytes : {encode_start(), encode_reset(), encode_stop(), encode_safe(),
                            encode_full(), encode_seek_dock()}) {
    const auto command = read_back(bytes);
    EXPECT_EQ(command.opcode, bytes[0]);
    EXPECT_THAT(command.data, IsEmpty());
  }
}

TEST(CommandReader, DriveRoundTripsVelocityAndRadius) {
  const auto command = read_back(encode_drive(-200, radius_spin_cw_mm));
  EXPECT_EQ(command.opcode, byte(Opcode::drive));
  EXPECT_EQ(read_i16(command.data, 0), -200);
  EXPECT_EQ(read_i16(command.data, 2), radius_spin_cw_mm);
}

TEST(CommandReader, DriveDirectRoundTripsRightThenLeft) {
  const auto command = read_back(encode_drive_direct({-120, 340}));
  EXPECT_EQ(command.opcode, byte(Opcode::drive_direct));
  EXPECT_EQ(read_i16(command.data, 0), 340);
  EXPECT_EQ(read_i16(command.data, 2), -120);
}

TEST(CommandReader, DrivePwmRoundTripsRightThenLeft) {
  const auto command = read_back(encode_drive_pwm({-7, 200}));
  EXPECT_EQ(command.opcode, byte(Opcode::drive_pwm));
  EXPECT_EQ(read_i16(command.data, 0), 200);
  EXPECT_EQ(read_i16(command.data, 2), -7);
}

TEST(CommandReader, LedsDigitsAndPlayRoundTrip) {
  EXPECT_THAT(read_back(encode_leds(8, 200, 100)).data, ElementsAre(8, 200, 100));
  EXPECT_THAT(read_back(encode_digit_leds_ascii({'b', 'e', 'h', 'v'})).data,
              ElementsAre('b', 'e', 'h', 'v'));
  EXPECT_THAT(read_back(encode_play(3)).data, ElementsAre(3));
}

TEST(CommandReader, SongRoundTripsItsVariableLength) {
  const std::vector<SongNote> notes{{60, 8}, {64, 8}, {67, 16}};
  const auto command = read_back(encode_song(2, notes));
  EXPECT_EQ(command.opcode, byte(Opcode::song));
  EXPECT_THAT(command.data, ElementsAre(2, 3, 60, 8, 64, 8, 67, 16));
}

TEST(CommandReader, SensorRequestsRoundTripTheirIdLists) {
  const std::vector<std::uint8_t> ids{7, 100, 35};
  EXPECT_THAT(read_back(encode_stream(ids)).data, ElementsAre(3, 7, 100, 35));
  EXPECT_THAT(read_back(encode_query_list(ids)).data, ElementsAre(3, 7, 100, 35));
  EXPECT_THAT(read_back(encode_sensors(35)).data, ElementsAre(35));
  EXPECT_THAT(read_back(encode_pause_resume_stream(true)).data, ElementsAre(1));
}

TEST(CommandReader, WaitsForMissingDataBytesAsTheRobotDoes) {
  CommandReader reader;
  const auto drive = encode_drive(100, 0);
  EXPECT_THAT(reader.feed(std::span(drive).first(3)), IsEmpty());
  EXPECT_TRUE(reader.has_partial_command());
  EXPECT_THAT(reader.feed(std::span(drive).subspan(3, 1)), IsEmpty());
  const auto done = reader.feed(std::span(drive).subspan(4));
  ASSERT_EQ(done.size(), 1U);
  EXPECT_EQ(done[0].opcode, 137);
}

TEST(CommandReader, VariableLengthCommandsWaitForTheirCountBytesFirst) {
  CommandReader reader;
  const Bytes song_head{140, 0};
  EXPECT_THAT(reader.feed(song_head), IsEmpty());
  const Bytes length_and_notes{1, 69};
  EXPECT_THAT(reader.feed(length_and_notes), IsEmpty());
  const Bytes last{32};
  ASSERT_EQ(reader.feed(last).size(), 1U);
}

TEST(CommandReader, ReportsUnknownOpcodesAndCarriesOn) {
  CommandReader reader;
  const Bytes bytes{0, 200, 128, 131};
  const auto commands = reader.feed(bytes);
  ASSERT_EQ(commands.size(), 4U);
  EXPECT_FALSE(commands[0].known);
  EXPECT_FALSE(commands[1].known);
  EXPECT_EQ(commands[2].opcode, 128);
  EXPECT_EQ(commands[3].opcode, 131);
  EXPECT_EQ(reader.unknown_opcodes(), 2U);
  EXPECT_EQ(reader.commands(), 2U);
}

TEST(CommandReader, SplitsBackToBackCommandsInOneFeed) {
  Bytes bytes = encode_start();
  for (const auto& part : {encode_safe(), encode_drive_direct({50, 50}), encode_stop()}) {
    bytes.insert(bytes.end(), part.begin(), part.end());
  }
  CommandReader reader;
  const auto commands = reader.feed(bytes);
  ASSERT_EQ(commands.size(), 4U);
  EXPECT_EQ(commands[0].opcode, 128);
  EXPECT_EQ(commands[1].opcode, 131);
  EXPECT_EQ(commands[2].opcode, 145);
  EXPECT_EQ(commands[3].opcode, 173);
}

TEST(CommandReader, DataSizeOfVariableCommandsGrowsWithTheirCounts) {
  EXPECT_EQ(*command_data_size(140, {}), 2U);
  const Bytes song{0, 3};
  EXPECT_EQ(*command_data_size(140, song), 8U);
  const Bytes stream{4};
  EXPECT_EQ(*command_data_size(148, stream), 5U);
  EXPECT_EQ(*command_data_size(149, {}), 1U);
  EXPECT_FALSE(command_data_size(1, {}));
}

}  // namespace
}  // namespace behave::oi
