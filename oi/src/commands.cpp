// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/commands.hpp"

#include "behave/oi/command.hpp"

#include <algorithm>
#include <cmath>

#include "behave/oi/opcodes.hpp"

namespace behave::oi {
namespace {

Bytes single(Opcode op) {
  return {byte(op)};
}

int clamp_wheel_mm_s(double velocity_mm_s) {
  if (!std::isfinite(velocity_mm_s)) return 0;
  const auto limit = create2::max_wheel_speed_mm_s;
  return static_cast<int>(std::lround(std::clamp(velocity_mm_s, -limit, limit)));
}

Bytes id_list(Opcode op, std::span<const std::uint8_t> packet_ids) {
  const auto count = std::min<std::size_t>(packet_ids.size(), 255);
  Bytes out;
  out.reserve(2 + count);
  out.push_back(byte(op));
  out.push_back(static_cast<std::uint8_t>(count));
  for (std::size_t i = 0; i < count; ++i)
    out.push_back(packet_ids[i]);
  return out;
}

Command one_byte(Opcode op) {
  Command c;
  c.bytes[0] = byte(op);
  c.size = 1;
  return c;
}

void put_i16(Command& c, int value) {
  const auto word = static_cast<std::uint16_t>(static_cast<std::int16_t>(value));
  c.bytes[c.size++] = static_cast<std::uint8_t>(word >> 8);
  c.bytes[c.size++] = static_cast<std::uint8_t>(word & 0xFF);
}

Bytes bytes_of(const Command& c) {
  return {c.view().begin(), c.view().end()};
}

}  // namespace

Command start_command() {
  return one_byte(Opcode::start);
}
Command safe_command() {
  return one_byte(Opcode::safe);
}
Command full_command() {
  return one_byte(Opcode::full);
}
Command stop_command() {
  return one_byte(Opcode::stop);
}

Command drive_direct_command(const DriveCommand& drive) {
  Command c = one_byte(Opcode::drive_direct);
  put_i16(c, clamp_wheel_mm_s(drive.right_mm_s));
  put_i16(c, clamp_wheel_mm_s(drive.left_mm_s));
  return c;
}

Command song_command(std::uint8_t song_number, std::span<const SongNote> notes) {
  Command c = one_byte(Opcode::song);
  const auto count = std::clamp<std::size_t>(notes.size(), 1, max_command_song_notes);
  c.bytes[c.size++] = std::min(song_number, max_song_number);
  c.bytes[c.size++] = static_cast<std::uint8_t>(count);
  for (std::size_t i = 0; i < count; ++i) {
    const SongNote note = i < notes.size() ? notes[i] : SongNote{};
    c.bytes[c.size++] = note.midi_note;
    c.bytes[c.size++] = note.duration_64ths;
  }
  return c;
}

Command play_command(std::uint8_t song_number) {
  Command c = one_byte(Opcode::play);
  c.bytes[c.size++] = std::min(song_number, max_song_number);
  return c;
}

void append_i16(Bytes& out, int value) {
  const auto word = static_cast<std::uint16_t>(static_cast<std::int16_t>(value));
  out.push_back(static_cast<std::uint8_t>(word >> 8));
  out.push_back(static_cast<std::uint8_t>(word & 0xFF));
}

std::uint16_t read_u16(std::span<const std::uint8_t> bytes, std::size_t offset) {
  return static_cast<std::uint16_t>((bytes[offset] << 8) | bytes[offset + 1]);
}

std::int16_t read_i16(std::span<const std::uint8_t> bytes, std::size_t offset) {
  return static_cast<std::int16_t>(read_u16(bytes, offset));
}

Bytes encode_start() {
  return bytes_of(start_command());
}
Bytes encode_reset() {
  return single(Opcode::reset);
}
Bytes encode_stop() {
  return bytes_of(stop_command());
}
Bytes encode_safe() {
  return bytes_of(safe_command());
}
Bytes encode_full() {
  return bytes_of(full_command());
}
Bytes encode_seek_dock() {
  return single(Opcode::seek_dock);
}

Bytes encode_drive(int velocity_mm_s, int radius_mm) {
  const int limit = static_cast<int>(create2::max_wheel_speed_mm_s);
  Bytes out{byte(Opcode::drive)};
  append_i16(out, std::clamp(velocity_mm_s, -limit, limit));
  append_i16(out, clamp_radius_mm(radius_mm));
  return out;
}

Bytes encode_drive_direct(const DriveCommand& command) {
  return bytes_of(drive_direct_command(command));
}

Bytes encode_drive_pwm(WheelPwm pwm) {
  Bytes out{byte(Opcode::drive_pwm)};
  append_i16(out, std::clamp(pwm.right, -255, 255));
  append_i16(out, std::clamp(pwm.left, -255, 255));
  return out;
}

Bytes encode_leds(std::uint8_t led_bits, std::uint8_t power_colour, std::uint8_t power_intensity) {
  return {byte(Opcode::leds), static_cast<std::uint8_t>(led_bits & 0x0F), power_colour,
          power_intensity};
}

Bytes encode_digit_leds_ascii(std::array<char, 4> digits) {
  Bytes out{byte(Opcode::digit_leds_ascii)};
  for (char c : digits) {
    const auto code = static_cast<unsigned char>(c);
    out.push_back(code >= 32 && code <= 126 ? code : static_cast<std::uint8_t>(' '));
  }
  return out;
}

Bytes encode_song(std::uint8_t song_number, std::span<const SongNote> notes) {
  const auto count = std::clamp<std::size_t>(notes.size(), 1, max_song_notes);
  Bytes out{byte(Opcode::song), std::min(song_number, max_song_number),
            static_cast<std::uint8_t>(count)};
  for (std::size_t i = 0; i < count; ++i) {
    const SongNote note = i < notes.size() ? notes[i] : SongNote{};
    out.push_back(note.midi_note);
    out.push_back(note.duration_64ths);
  }
  return out;
}

Bytes encode_play(std::uint8_t song_number) {
  return {byte(Opcode::play), std::min(song_number, max_song_number)};
}

Bytes encode_sensors(std::uint8_t packet_id) {
  return {byte(Opcode::sensors), packet_id};
}

Bytes encode_stream(std::span<const std::uint8_t> packet_ids) {
  return id_list(Opcode::stream, packet_ids);
}

Bytes encode_query_list(std::span<const std::uint8_t> packet_ids) {
  return id_list(Opcode::query_list, packet_ids);
}

Bytes encode_pause_resume_stream(bool resume) {
  return {byte(Opcode::pause_resume_stream), static_cast<std::uint8_t>(resume ? 1 : 0)};
}

}  // namespace behave::oi
