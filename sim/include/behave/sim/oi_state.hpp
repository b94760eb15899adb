// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The robot's Open Interface state machine: modes and their transitions, what each command
// does in each mode, Safe's drops to Passive, the stream's packet list (create2-oi.md §2–4).
#include <array>
#include <cstdint>
#include <vector>

#include "behave/drive_command.hpp"
#include "behave/oi/command_reader.hpp"
#include "behave/sensor_frame.hpp"

namespace behave::sim {

// What a command asks of the rest of the simulated robot, beyond the mode change.
enum class OiEffect {
  none,
  ignored,         // not accepted in this mode
  reset,           // print the banner
  query,           // answer 142/149 with `query_ids`
  stream_started,  // 148: a new packet list
  stream_paused,
  stream_resumed,
};

// Why Safe mode fell back to Passive.
enum class SafetyTrip { cliff, wheel_drop, charger };

class OiState {
 public:
  OiEffect apply(const oi::RobotCommand& command);
  // Safe → Passive on a hazard; a no-op in other modes (Full has no safeties).
  bool trip(SafetyTrip why);
  // Time passing: a song plays for the sum of its notes' durations, then packet 37 is 0.
  void advance(double dt_s);

  OiMode mode() const { return mode_; }
  // Wheel velocities the motors are asked for; zero unless Safe or Full.
  const DriveCommand& wheels() const { return wheels_; }
  // Whether a cliff trips Safe with these wheels: moving forward, or turning tighter than
  // the robot's radius (not while reversing straight).
  bool cliff_trips_now() const;

  const std::vector<std::uint8_t>& stream_ids() const { return stream_ids_; }
  bool streaming() const { return streaming_; }
  const std::vector<std::uint8_t>& query_ids() const { return query_ids_; }

  std::int16_t requested_velocity_mm_s = 0;        // 39
  std::int16_t requested_radius_mm = 0;            // 40
  std::int16_t requested_right_velocity_mm_s = 0;  // 41
  std::int16_t requested_left_velocity_mm_s = 0;   // 42
  std::uint8_t song_number = 0;
  bool song_playing = false;
  std::uint8_t led_bits = 0;
  std::array<std::uint8_t, 4> digits{' ', ' ', ' ', ' '};

 private:
  OiEffect apply_drive(const oi::RobotCommand& command);
  OiEffect apply_sensors(const oi::RobotCommand& command);
  void enter(OiMode mode);

  OiMode mode_ = OiMode::off;
  DriveCommand wheels_;
  std::vector<std::uint8_t> stream_ids_;
  bool streaming_ = false;
  std::vector<std::uint8_t> query_ids_;
  std::array<bool, 5> songs_defined_{};
  std::array<double, 5> song_length_s_{};  // each note's duration is in 1/64 s
  double song_left_s_ = 0.0;
};

}  // namespace behave::sim
