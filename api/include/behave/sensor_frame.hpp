// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Every Create 2 sensor as a typed field, in the OI's own units (create2-oi.md §4.2).
// Fields keep the robot's integer resolution; names carry the unit.
#include <chrono>
#include <cstdint>
#include <string_view>

#include "behave/ir.hpp"

namespace behave {

using Clock = std::chrono::steady_clock;
using TimePoint = Clock::time_point;

// Packet 35. Values outside 0..3 are kept as received (some 6xx units report one too high).
enum class OiMode : std::uint8_t { off = 0, passive = 1, safe = 2, full = 3 };
constexpr bool is_known(OiMode mode) {
  return static_cast<std::uint8_t>(mode) <= 3;
}
constexpr std::string_view name(OiMode mode) {
  switch (mode) {
    case OiMode::off:
      return "off";
    case OiMode::passive:
      return "passive";
    case OiMode::safe:
      return "safe";
    case OiMode::full:
      return "full";
  }
  return "unknown";
}

// Packet 21.
enum class ChargingState : std::uint8_t {
  not_charging = 0,
  reconditioning = 1,
  full_charging = 2,
  trickle = 3,
  waiting = 4,
  fault = 5,
};

// Which packets (7..58) a frame carried; a stream or query fills only what it asked for.
struct PacketSet {
  std::uint64_t bits = 0;

  constexpr bool has(std::uint8_t id) const { return id < 64 && ((bits >> id) & 1U) != 0; }
  constexpr void add(std::uint8_t id) {
    if (id < 64) bits |= std::uint64_t{1} << id;
  }
  constexpr bool operator==(const PacketSet&) const = default;
};

struct Overcurrents {  // packet 14
  bool side_brush = false;
  bool main_brush = false;
  bool right_wheel = false;
  bool left_wheel = false;
  constexpr bool operator==(const Overcurrents&) const = default;
};

struct Buttons {  // packet 18
  bool clean = false, spot = false, dock = false, minute = false;
  bool hour = false, day = false, schedule = false, clock = false;
  constexpr bool operator==(const Buttons&) const = default;
};

struct ChargingSources {  // packet 34
  bool internal_charger = false;
  bool home_base = false;
  constexpr bool any() const { return internal_charger || home_base; }
  constexpr bool operator==(const ChargingSources&) const = default;
};

struct LightBumper {  // packet 45: a light-bump sensor sees something
  bool left = false, front_left = false, centre_left = false;
  bool centre_right = false, front_right = false, right = false;
  constexpr bool any() const {
    return left || front_left || centre_left || centre_right || front_right || right;
  }
  constexpr bool operator==(const LightBumper&) const = default;
};

struct Stasis {                   // packet 58
  bool forward_progress = false;  // bit0 "toggling"
  bool disabled = false;          // bit1: caster too dirty to read
  constexpr bool operator==(const Stasis&) const = default;
};

struct SensorFrame {
  TimePoint stamp{};    // when the frame's last byte arrived
  PacketSet present{};  // which packets the frame carried

  bool bump_right = false, bump_left = false;                  // 7
  bool wheel_drop_right = false, wheel_drop_left = false;      // 7
  bool wall = false;                                           // 8
  bool cliff_left = false, cliff_front_left = false;           // 9, 10
  bool cliff_front_right = false, cliff_right = false;         // 11, 12
  bool virtual_wall = false;                                   // 13
  Overcurrents overcurrents{};                                 // 14
  std::uint8_t dirt_detect = 0;                                // 15
  IrCharacter ir_omni{};                                       // 17
  Buttons buttons{};                                           // 18
  std::int16_t distance_mm = 0;                                // 19, since last request
  std::int16_t angle_deg = 0;                                  // 20, CCW positive
  ChargingState charging_state = ChargingState::not_charging;  // 21
  std::uint16_t voltage_mv = 0;                                // 22
  std::int16_t current_ma = 0;                                 // 23, negative discharging
  std::int8_t temperature_c = 0;                               // 24
  std::uint16_t battery_charge_mah = 0;                        // 25
  std::uint16_t battery_capacity_mah = 0;                      // 26
  std::uint16_t wall_signal = 0;                               // 27, 0..1023
  std::uint16_t cliff_left_signal = 0;                         // 28, 0..4095
  std::uint16_t cliff_front_left_signal = 0;                   // 29
  std::uint16_t cliff_front_right_signal = 0;                  // 30
  std::uint16_t cliff_right_signal = 0;                        // 31
  ChargingSources charging_sources{};                          // 34
  OiMode oi_mode = OiMode::off;                                // 35
  std::uint8_t song_number = 0;                                // 36
  bool song_playing = false;                                   // 37
  std::uint8_t stream_packet_count = 0;                        // 38
  std::int16_t requested_velocity_mm_s = 0;                    // 39
  std::int16_t requested_radius_mm = 0;                        // 40
  std::int16_t requested_right_velocity_mm_s = 0;              // 41
  std::int16_t requested_left_velocity_mm_s = 0;               // 42
  std::uint16_t left_encoder_counts = 0;                       // 43, wraps
  std::uint16_t right_encoder_counts = 0;                      // 44, wraps
  LightBumper light_bumper{};                                  // 45
  std::uint16_t light_bump_left_signal = 0;                    // 46, 0..4095
  std::uint16_t light_bump_front_left_signal = 0;              // 47
  std::uint16_t light_bump_centre_left_signal = 0;             // 48
  std::uint16_t light_bump_centre_right_signal = 0;            // 49
  std::uint16_t light_bump_front_right_signal = 0;             // 50
  std::uint16_t light_bump_right_signal = 0;                   // 51
  IrCharacter ir_left{};                                       // 52
  IrCharacter ir_right{};                                      // 53
  std::int16_t left_motor_current_ma = 0;                      // 54
  std::int16_t right_motor_current_ma = 0;                     // 55
  std::int16_t main_brush_current_ma = 0;                      // 56
  std::int16_t side_brush_current_ma = 0;                      // 57
  Stasis stasis{};                                             // 58

  constexpr bool any_bump() const { return bump_left || bump_right; }
  constexpr bool any_wheel_drop() const { return wheel_drop_left || wheel_drop_right; }
  constexpr bool any_cliff() const {
    return cliff_left || cliff_front_left || cliff_front_right || cliff_right;
  }
  // Charging in any state, the docking behaviour's "terminate" condition.
  constexpr bool is_charging() const {
    return charging_state != ChargingState::not_charging && charging_state != ChargingState::fault;
  }

  bool operator==(const SensorFrame&) const = default;
};

}  // namespace behave
