// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/commands.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace behave::oi {
namespace {

using ::testing::ElementsAre;

TEST(Commands, DriveMatchesTheSpecExample) {
  EXPECT_THAT(encode_drive(-200, 500), ElementsAre(137, 255, 56, 1, 244));
}

TEST(Commands, DriveKeepsSpecialRadiiAndClampsTheRest) {
  EXPECT_THAT(encode_drive(100, radius_straight_mm), ElementsAre(137, 0, 100, 0x7F, 0xFF));
  EXPECT_THAT(encode_drive(100, radius_straight_alt_mm), ElementsAre(137, 0, 100, 0x80, 0x00));
  EXPECT_THAT(encode_drive(100, radius_spin_cw_mm), ElementsAre(137, 0, 100, 0xFF, 0xFF));
  EXPECT_THAT(encode_drive(100, radius_spin_ccw_mm), ElementsAre(137, 0, 100, 0x00, 0x01));
  EXPECT_THAT(encode_drive(900, 3000), ElementsAre(137, 0x01, 0xF4, 0x07, 0xD0));
  EXPECT_THAT(encode_drive(-900, -3000), ElementsAre(137, 0xFE, 0x0C, 0xF8, 0x30));
}

TEST(Commands, DriveDirectSendsTheRightWheelFirst) {
  EXPECT_THAT(encode_drive_direct({-100, 250}), ElementsAre(145, 0, 250, 0xFF, 0x9C));
}

TEST(Commands, DriveDirectRoundsClampsAndZeroesNonFiniteWheels) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(encode_drive_direct({nan, 612.7}), ElementsAre(145, 0x01, 0xF4, 0, 0));
  EXPECT_THAT(encode_drive_direct({-99.6, 0.4}), ElementsAre(145, 0, 0, 0xFF, 0x9C));
}

TEST(Commands, DrivePwmSendsTheRightWheelFirstWithinPlusMinus255) {
  EXPECT_THAT(encode_drive_pwm({-300, 128}), ElementsAre(146, 0, 128, 0xFF, 0x01));
}

TEST(Commands, SingleByteCommandsAreTheirOpcodes) {
  EXPECT_THAT(encode_start(), ElementsAre(128));
  EXPECT_THAT(encode_reset(), ElementsAre(7));
  EXPECT_THAT(encode_stop(), ElementsAre(173));
  EXPECT_THAT(encode_safe(), ElementsAre(131));
  EXPECT_THAT(encode_full(), ElementsAre(132));
  EXPECT_THAT(encode_seek_dock(), ElementsAre(143));
}

TEST(Commands, LedsMatchTheSpecExample) {
  EXPECT_THAT(encode_leds(4, 0, 128), ElementsAre(139, 4, 0, 128));
  EXPECT_THAT(encode_leds(0xFF, 255, 255), ElementsAre(139, 0x0F, 255, 255));
}

TEST(Commands, DigitLedsAsciiShowsLeftmostFirstAndBlanksUnprintables) {
  EXPECT_THAT(encode_digit_leds_ascii({'A', 'B', 'C', 'D'}), ElementsAre(164, 65, 66, 67, 68));
  EXPECT_THAT(encode_digit_leds_ascii({'\n', 'o', '\x7f', 'k'}),
              ElementsAre(164, 32, 'o', 32, 'k'));
}

TEST(Commands, SongCarriesNumberLengthAndNotesWithinTheSpecRanges) {
  const std::vector<SongNote> notes{{69, 32}, {72, 16}};
  EXPECT_THAT(encode_song(1, notes), ElementsAre(140, 1, 2, 69, 32, 72, 16));
  const std::vector<SongNote> long_song(20, SongNote{60, 8});
  const auto encoded = encode_song(9, long_song);
  EXPECT_EQ(encoded[1], max_song_number);
  EXPECT_EQ(encoded[2], 16);
  EXPECT_EQ(encoded.size(), 3U + 2 * 16);
  EXPECT_THAT(encode_song(0, {}), ElementsAre(140, 0, 1, 0, 0));
}

TEST(Commands, PlayClampsTheSongNumber) {
  EXPECT_THAT(encode_play(2), ElementsAre(141, 2));
  EXPECT_THAT(encode_play(7), ElementsAre(141, 4));
}

TEST(Commands, SensorRequestsCarryTheirIdLists) {
  const std::vector<std::uint8_t> ids{29, 13};
  EXPECT_THAT(encode_stream(ids), ElementsAre(148, 2, 29, 13));
  EXPECT_THAT(encode_query_list(ids), ElementsAre(149, 2, 29, 13));
  EXPECT_THAT(encode_sensors(100), ElementsAre(142, 100));
  EXPECT_THAT(encode_pause_resume_stream(false), ElementsAre(150, 0));
  EXPECT_THAT(encode_pause_resume_stream(true), ElementsAre(150, 1));
}

TEST(Commands, SixteenBitFieldsAreBigEndianTwosComplement) {
  Bytes out;
  append_i16(out, -2);
  append_i16(out, 0x1234);
  EXPECT_THAT(out, ElementsAre(0xFF, 0xFE, 0x12, 0x34));
  EXPECT_EQ(read_i16(out, 0), -2);
  EXPECT_EQ(read_u16(out, 2), 0x1234);
}

}  // namespace
}  // namespace behave::oi
