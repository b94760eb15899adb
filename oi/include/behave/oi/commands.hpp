// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Encoders for the commands a host sends. Each returns the whole command as one byte
// sequence, its values clamped to the spec's ranges, 16-bit fields big-endian.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "behave/drive_command.hpp"
#include "behave/oi/command.hpp"

namespace behave::oi {

using Bytes = std::vector<std::uint8_t>;

struct WheelPwm {
  int left = 0;   // -255..255
  int right = 0;  // -255..255
};

inline constexpr std::size_t max_song_notes = 16;
inline constexpr std::uint8_t max_song_number = 4;

Bytes encode_start();
Bytes encode_reset();
Bytes encode_stop();
Bytes encode_safe();
Bytes encode_full();
Bytes encode_seek_dock();
// 137: velocity ±500 mm/s, radius ±2000 mm or one of the special radii.
Bytes encode_drive(int velocity_mm_s, int radius_mm);
// 145: right wheel first; each wheel rounded and clamped to ±500 mm/s (a NaN is 0).
Bytes encode_drive_direct(const DriveCommand& command);
// 146: right wheel first; each ±255.
Bytes encode_drive_pwm(WheelPwm pwm);
// 139: LED bits (0..15), power colour and intensity 0..255.
Bytes encode_leds(std::uint8_t led_bits, std::uint8_t power_colour, std::uint8_t power_intensity);
// 164: four ASCII digits, leftmost first; characters outside 32..126 are shown as spaces.
Bytes encode_digit_leds_ascii(std::array<char, 4> digits);
// 140: song 0..4 with 1..16 notes (extra notes dropped; an empty song is one silent rest).
Bytes encode_song(std::uint8_t song_number, std::span<const SongNote> notes);
// 141: song 0..4.
Bytes encode_play(std::uint8_t song_number);
// 142: one packet or group.
Bytes encode_sensors(std::uint8_t packet_id);
// 148 / 149: at most 255 ids (extra ids dropped).
Bytes encode_stream(std::span<const std::uint8_t> packet_ids);
Bytes encode_query_list(std::span<const std::uint8_t> packet_ids);
// 150: false pauses the stream, true resumes it with its last packet list.
Bytes encode_pause_resume_stream(bool resume);

// 16-bit two's complement, high byte first.
void append_i16(Bytes& out, int value);
std::int16_t read_i16(std::span<const std::uint8_t> bytes, std::size_t offset);
std::uint16_t read_u16(std::span<const std::uint8_t> bytes, std::size_t offset);

}  // namespace behave::oi
