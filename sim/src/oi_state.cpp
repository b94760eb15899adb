// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/oi_state.hpp"

#include <cmath>

#include "behave/oi/commands.hpp"
#include "behave/oi/opcodes.hpp"
#include "behave/oi/packets.hpp"
#include "behave/sim/robot_body.hpp"

namespace behave::sim {

using oi::Opcode;

void OiState::enter(OiMode mode) {
  mode_ = mode;
  wheels_ = DriveCommand::stop();
  if (mode == OiMode::off) streaming_ = false;
}

bool OiState::trip(SafetyTrip) {
  if (mode_ != OiMode::safe) return false;
  enter(OiMode::passive);
  return true;
}

void OiState::advance(double dt_s) {
  if (!song_playing) return;
  song_left_s_ -= dt_s;
  if (song_left_s_ <= 0.0) song_playing = false;
}

namespace {

// Song (140): number, note count, then a note and its duration in 1/64 s per note.
double song_length_s(const std::vector<std::uint8_t>& data) {
  double sixty_fourths = 0.0;
  for (std::size_t i = 3; i < data.size(); i += 2)
    sixty_fourths += data[i];
  return sixty_fourths / 64.0;
}

}  // namespace

bool OiState::cliff_trips_now() const {
  const double v = wheels_.forward_mm_s();
  const double omega = wheels_.turn_rate_rad_s();
  if (v > 0) return true;
  if (omega == 0) return false;
  return std::abs(v / omega) < robot_radius_mm;  // a tight turn, backwards or in place
}

OiEffect OiState::apply(const oi::RobotCommand& c) {
  if (!c.known) return OiEffect::ignored;
  const auto op = static_cast<Opcode>(c.opcode);
  if (op == Opcode::reset) {
    enter(OiMode::off);
    return OiEffect::reset;
  }
  if (op == Opcode::start) {
    enter(OiMode::passive);
    return OiEffect::none;
  }
  if (mode_ == OiMode::off) return OiEffect::ignored;  // Off listens only for Start
  switch (op) {
    case Opcode::stop:
    case Opcode::power:
      enter(OiMode::off);
      return OiEffect::none;
    case Opcode::safe:
    case Opcode::control:
      enter(OiMode::safe);
      return OiEffect::none;
    case Opcode::full:
      enter(OiMode::full);
      return OiEffect::none;
    // Built-in cleaning and Seek Dock are not modelled: the robot goes Passive and waits.
    case Opcode::spot:
    case Opcode::clean:
    case Opcode::max_clean:
    case Opcode::seek_dock:
      enter(OiMode::passive);
      return OiEffect::none;
    case Opcode::song:
      if (c.data[0] <= oi::max_song_number) {
        songs_defined_[c.data[0]] = true;
        song_length_s_[c.data[0]] = song_length_s(c.data);
      }
      return OiEffect::none;
    case Opcode::sensors:
    case Opcode::query_list:
    case Opcode::stream:
    case Opcode::pause_resume_stream:
      return apply_sensors(c);
    default:
      break;
  }
  if (mode_ == OiMode::passive) return OiEffect::ignored;  // actuators need Safe or Full
  return apply_drive(c);
}

OiEffect OiState::apply_drive(const oi::RobotCommand& c) {
  switch (static_cast<Opcode>(c.opcode)) {
    case Opcode::drive: {
      requested_velocity_mm_s = oi::read_i16(c.data, 0);
      requested_radius_mm = oi::read_i16(c.data, 2);
      wheels_ = DriveCommand::from_velocity_radius(requested_velocity_mm_s, requested_radius_mm);
      return OiEffect::none;
    }
    case Opcode::drive_direct:
      requested_right_velocity_mm_s = oi::read_i16(c.data, 0);
      requested_left_velocity_mm_s = oi::read_i16(c.data, 2);
      wheels_ = DriveCommand{static_cast<double>(requested_left_velocity_mm_s),
                             static_cast<double>(requested_right_velocity_mm_s)}
                    .clamped(create2::max_wheel_speed_mm_s);
      return OiEffect::none;
    case Opcode::drive_pwm: {
      // PWM ±255 taken as a proportion of the top wheel speed.
      const double scale = create2::max_wheel_speed_mm_s / 255.0;
      wheels_ =
          DriveCommand{oi::read_i16(c.data, 2) * scale, oi::read_i16(c.data, 0) * scale}.clamped(
              create2::max_wheel_speed_mm_s);
      return OiEffect::none;
    }
    case Opcode::leds:
      led_bits = c.data[0];
      return OiEffect::none;
    case Opcode::digit_leds_ascii:
      for (std::size_t i = 0; i < 4; ++i)
        digits[i] = c.data[i];
      return OiEffect::none;
    case Opcode::play:
      if (c.data[0] <= oi::max_song_number && songs_defined_[c.data[0]]) {
        song_number = c.data[0];
        song_left_s_ = song_length_s_[c.data[0]];
        song_playing = song_left_s_ > 0.0;
      }
      return OiEffect::none;
    default:
      return OiEffect::none;  // motors, schedules, buttons, baud: accepted, no effect
  }
}

OiEffect OiState::apply_sensors(const oi::RobotCommand& c) {
  switch (static_cast<Opcode>(c.opcode)) {
    case Opcode::sensors:
      query_ids_ = {c.data[0]};
      return OiEffect::query;
    case Opcode::query_list:
      query_ids_.assign(c.data.begin() + 1, c.data.end());
      return OiEffect::query;
    case Opcode::stream:
      stream_ids_.clear();
      for (std::size_t i = 1; i < c.data.size(); ++i) {
        if (oi::data_size(c.data[i])) stream_ids_.push_back(c.data[i]);
      }
      streaming_ = !stream_ids_.empty();
      return OiEffect::stream_started;
    case Opcode::pause_resume_stream:
      streaming_ = c.data[0] != 0 && !stream_ids_.empty();
      return streaming_ ? OiEffect::stream_resumed : OiEffect::stream_paused;
    default:
      return OiEffect::none;
  }
}

}  // namespace behave::sim
