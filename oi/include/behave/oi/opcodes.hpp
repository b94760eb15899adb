// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// OI opcodes (create2-oi.md §2–§4).
#include <cstdint>

namespace behave::oi {

enum class Opcode : std::uint8_t {
  reset = 7,
  start = 128,
  baud = 129,
  control = 130,
  safe = 131,
  full = 132,
  power = 133,
  spot = 134,
  clean = 135,
  max_clean = 136,
  drive = 137,
  motors = 138,
  leds = 139,
  song = 140,
  play = 141,
  sensors = 142,
  seek_dock = 143,
  pwm_motors = 144,
  drive_direct = 145,
  drive_pwm = 146,
  stream = 148,
  query_list = 149,
  pause_resume_stream = 150,
  scheduling_leds = 162,
  digit_leds_raw = 163,
  digit_leds_ascii = 164,
  buttons = 165,
  schedule = 167,
  set_day_time = 168,
  stop = 173,
};

constexpr std::uint8_t byte(Opcode op) {
  return static_cast<std::uint8_t>(op);
}

// The header byte of every stream frame.
inline constexpr std::uint8_t stream_header = 19;

}  // namespace behave::oi
