// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A SensorFrame with a distinct, non-default value in every field, so that a codec that
// drops or swaps a field fails a round trip.
#include "behave/sensor_frame.hpp"

namespace behave::test {

inline SensorFrame sample_frame() {
  SensorFrame f;
  f.bump_left = true;
  f.wheel_drop_right = true;
  f.wall = true;
  f.cliff_front_left = true;
  f.cliff_right = true;
  f.virtual_wall = true;
  f.overcurrents = {true, false, true, true};
  f.dirt_detect = 42;
  f.ir_omni = {173};
  f.buttons = {true, false, true, false, false, true, false, true};
  f.distance_mm = -321;
  f.angle_deg = 123;
  f.charging_state = ChargingState::trickle;
  f.voltage_mv = 16030;
  f.current_ma = -111;
  f.temperature_c = -5;
  f.battery_charge_mah = 1888;
  f.battery_capacity_mah = 2068;
  f.wall_signal = 1001;
  f.cliff_left_signal = 2801;
  f.cliff_front_left_signal = 537;
  f.cliff_front_right_signal = 4095;
  f.cliff_right_signal = 3;
  f.charging_sources = {false, true};
  f.oi_mode = OiMode::passive;
  f.song_number = 3;
  f.song_playing = true;
  f.stream_packet_count = 7;
  f.requested_velocity_mm_s = -200;
  f.requested_radius_mm = 500;
  f.requested_right_velocity_mm_s = 250;
  f.requested_left_velocity_mm_s = -499;
  f.left_encoder_counts = 65530;
  f.right_encoder_counts = 12;
  f.light_bumper = {true, false, false, true, false, true};
  f.light_bump_left_signal = 11;
  f.light_bump_front_left_signal = 222;
  f.light_bump_centre_left_signal = 3333;
  f.light_bump_centre_right_signal = 4000;
  f.light_bump_front_right_signal = 55;
  f.light_bump_right_signal = 666;
  f.ir_left = {168};
  f.ir_right = {164};
  f.left_motor_current_ma = -77;
  f.right_motor_current_ma = 88;
  f.main_brush_current_ma = 99;
  f.side_brush_current_ma = -1;
  f.stasis = {true, true};
  return f;
}

}  // namespace behave::test
