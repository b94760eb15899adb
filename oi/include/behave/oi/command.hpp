// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// One whole OI command held by value, and a fixed-capacity list of them: what a control
// tick tells the robot, built without allocating.
#include <array>
#include <cstdint>
#include <span>

#include "behave/drive_command.hpp"

namespace behave::oi {

// Long enough for every command a tick sends (Drive Direct is the longest, 5 bytes).
struct Command {
  static constexpr std::size_t capacity = 8;
  std::array<std::uint8_t, capacity> bytes{};
  std::uint8_t size = 0;

  std::span<const std::uint8_t> view() const { return {bytes.data(), size}; }
  std::uint8_t opcode() const { return size ? bytes[0] : 0; }
  bool operator==(const Command& other) const { return size == other.size && bytes == other.bytes; }
};

struct SongNote {
  std::uint8_t midi_note = 0;       // 31..127; anything else is a rest
  std::uint8_t duration_64ths = 0;  // 1/64 s
};

Command start_command();
Command safe_command();
Command full_command();
Command stop_command();
// 145: right wheel first; each wheel rounded and clamped to ±500 mm/s (a NaN is 0).
Command drive_direct_command(const DriveCommand& drive);
// 140: song 0..4 with the notes one Command holds (two; more are dropped, none is one rest).
inline constexpr std::size_t max_command_song_notes = (Command::capacity - 3) / 2;
Command song_command(std::uint8_t song_number, std::span<const SongNote> notes);
// 141: song 0..4.
Command play_command(std::uint8_t song_number);

class CommandList {
 public:
  static constexpr std::size_t capacity = 6;
  // False (and nothing added) when full; the tick's commands never come near it.
  bool push(const Command& command) {
    if (size_ == capacity) return false;
    commands_[size_++] = command;
    return true;
  }
  const Command* begin() const { return commands_.data(); }
  const Command* end() const { return commands_.data() + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const Command& operator[](std::size_t i) const { return commands_[i]; }
  bool contains_opcode(std::uint8_t opcode) const {
    for (const auto& c : *this) {
      if (c.opcode() == opcode) return true;
    }
    return false;
  }

 private:
  std::array<Command, capacity> commands_{};
  std::size_t size_ = 0;
};

}  // namespace behave::oi
