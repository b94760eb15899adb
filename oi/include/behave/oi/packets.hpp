// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The OI's sensor packets 7..58 and groups 0..6, 100..107 (create2-oi.md §4.1, §4.2): the
// one table of each packet's id, size, sign, unit and SensorFrame field, from which both
// decoding and encoding are made.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>

#include "behave/sensor_frame.hpp"

namespace behave::oi {

// How a packet's value (1 or 2 bytes, sign-extended if the packet is signed) is written into
// its SensorFrame field and read back. Decoding and the simulator's encoding both use it.
struct FieldCodec {
  void (*write)(SensorFrame& frame, int raw) = nullptr;  // nullptr: an unused packet
  int (*read)(const SensorFrame& frame) = nullptr;
};

// The values the spec (or physics) allows for a packet's raw value; a frame carrying any
// other is not one the robot sent.
struct ValidRange {
  constexpr ValidRange() = default;
  constexpr ValidRange(int lo, int hi, bool (*set)(int) = nullptr)
      : min(lo), max(hi), accepts(set) {}
  int min = -32768;
  int max = 65535;
  bool (*accepts)(int raw) = nullptr;  // a value set instead of a range (IR characters)
  constexpr bool holds(int raw) const { return accepts ? accepts(raw) : raw >= min && raw <= max; }
};

struct PacketInfo {
  std::uint8_t id = 0;
  std::uint8_t size_bytes = 0;
  bool is_signed = false;
  std::string_view name;
  std::string_view unit;  // of the raw value
  FieldCodec field;
  ValidRange valid;
};

// A group is a contiguous run of packet ids, answered in id order.
struct GroupInfo {
  std::uint8_t id = 0;
  std::uint8_t first = 0;
  std::uint8_t last = 0;
  std::uint8_t size_bytes = 0;
};

inline constexpr std::uint8_t first_packet_id = 7;
inline constexpr std::uint8_t last_packet_id = 58;

namespace field {

// A plain value: the field takes the raw value as its own type.
template <auto Member>
constexpr FieldCodec value() {
  return {[](SensorFrame& f, int raw) {
            using T = std::remove_cvref_t<decltype(f.*Member)>;
            f.*Member = static_cast<T>(raw);
          },
          [](const SensorFrame& f) { return static_cast<int>(f.*Member); }};
}

// An IR character byte (17, 52, 53).
template <auto Member>
constexpr FieldCodec ir() {
  return {[](SensorFrame& f, int raw) { (f.*Member).code = static_cast<std::uint8_t>(raw); },
          [](const SensorFrame& f) { return static_cast<int>((f.*Member).code); }};
}

constexpr bool bit(int raw, int n) {
  return ((raw >> n) & 1) != 0;
}
constexpr int flag(bool on, int n) {
  return on ? 1 << n : 0;
}

// The bit packets, each with its layout written once.
inline void write_bumps(SensorFrame& f, int b) {  // 7
  f.bump_right = bit(b, 0);
  f.bump_left = bit(b, 1);
  f.wheel_drop_right = bit(b, 2);
  f.wheel_drop_left = bit(b, 3);
}
inline int read_bumps(const SensorFrame& f) {
  return flag(f.bump_right, 0) | flag(f.bump_left, 1) | flag(f.wheel_drop_right, 2) |
         flag(f.wheel_drop_left, 3);
}
inline void write_overcurrents(SensorFrame& f, int b) {  // 14; bit 1 is unused
  f.overcurrents = {bit(b, 0), bit(b, 2), bit(b, 3), bit(b, 4)};
}
inline int read_overcurrents(const SensorFrame& f) {
  const auto& o = f.overcurrents;
  return flag(o.side_brush, 0) | flag(o.main_brush, 2) | flag(o.right_wheel, 3) |
         flag(o.left_wheel, 4);
}
inline void write_buttons(SensorFrame& f, int b) {  // 18
  f.buttons = {bit(b, 0), bit(b, 1), bit(b, 2), bit(b, 3),
               bit(b, 4), bit(b, 5), bit(b, 6), bit(b, 7)};
}
inline int read_buttons(const SensorFrame& f) {
  const auto& b = f.buttons;
  return flag(b.clean, 0) | flag(b.spot, 1) | flag(b.dock, 2) | flag(b.minute, 3) |
         flag(b.hour, 4) | flag(b.day, 5) | flag(b.schedule, 6) | flag(b.clock, 7);
}
inline void write_charging_sources(SensorFrame& f, int b) {  // 34
  f.charging_sources = {bit(b, 0), bit(b, 1)};
}
inline int read_charging_sources(const SensorFrame& f) {
  return flag(f.charging_sources.internal_charger, 0) | flag(f.charging_sources.home_base, 1);
}
inline void write_light_bumper(SensorFrame& f, int b) {  // 45
  f.light_bumper = {bit(b, 0), bit(b, 1), bit(b, 2), bit(b, 3), bit(b, 4), bit(b, 5)};
}
inline int read_light_bumper(const SensorFrame& f) {
  const auto& l = f.light_bumper;
  return flag(l.left, 0) | flag(l.front_left, 1) | flag(l.centre_left, 2) |
         flag(l.centre_right, 3) | flag(l.front_right, 4) | flag(l.right, 5);
}
inline void write_stasis(SensorFrame& f, int b) {  // 58
  f.stasis = {bit(b, 0), bit(b, 1)};
}
inline int read_stasis(const SensorFrame& f) {
  return flag(f.stasis.forward_progress, 0) | flag(f.stasis.disabled, 1);
}

// The IR characters the OI knows (create2-oi.md §5), or 0 for nothing received.
constexpr bool known_ir_character(int c) {
  if (c == 0) return true;
  if (c >= 129 && c <= 143) return true;  // Roomba and scheduling remotes
  switch (c) {
    case 160:
    case 161:
    case 162:
    case 164:
    case 165:
    case 168:
    case 169:
    case 172:
    case 173:
    case 240:
    case 242:
    case 244:
    case 246:
    case 248:
    case 250:
    case 252:
    case 254:
      return true;  // the two docks' beams and force fields, the virtual wall
    default:
      break;
  }
  // An auto-on virtual wall: 0LLLL0BB with wall id LLLL in 1..11.
  const int wall_id = (c >> 3) & 0x0F;
  return c < 128 && (c & 0x04) == 0 && wall_id >= 1 && wall_id <= 11;
}

}  // namespace field

using F = SensorFrame;
inline constexpr std::array<PacketInfo, 52> packet_table{{
    {7, 1, false, "bumps_wheel_drops", "bits", {field::write_bumps, field::read_bumps}, {0, 15}},
    {8, 1, false, "wall", "bool", field::value<&F::wall>(), {0, 1}},
    {9, 1, false, "cliff_left", "bool", field::value<&F::cliff_left>(), {0, 1}},
    {10, 1, false, "cliff_front_left", "bool", field::value<&F::cliff_front_left>(), {0, 1}},
    {11, 1, false, "cliff_front_right", "bool", field::value<&F::cliff_front_right>(), {0, 1}},
    {12, 1, false, "cliff_right", "bool", field::value<&F::cliff_right>(), {0, 1}},
    {13, 1, false, "virtual_wall", "bool", field::value<&F::virtual_wall>(), {0, 1}},
    {14,
     1,
     false,
     "overcurrents",
     "bits",
     {field::write_overcurrents, field::read_overcurrents},
     {0, 31}},
    {15, 1, false, "dirt_detect", "count", field::value<&F::dirt_detect>(), {0, 255}},
    {16, 1, false, "unused_16", "", {}, {0, 0}},
    {17,
     1,
     false,
     "ir_omni",
     "IR character",
     field::ir<&F::ir_omni>(),
     {0, 0, field::known_ir_character}},
    {18, 1, false, "buttons", "bits", {field::write_buttons, field::read_buttons}, {0, 255}},
    {19, 2, true, "distance", "mm", field::value<&F::distance_mm>(), {-32768, 32767}},
    {20, 2, true, "angle", "deg", field::value<&F::angle_deg>(), {-32768, 32767}},
    {21, 1, false, "charging_state", "state", field::value<&F::charging_state>(), {0, 5}},
    {22, 2, false, "voltage", "mV", field::value<&F::voltage_mv>(), {0, 22000}},
    {23, 2, true, "current", "mA", field::value<&F::current_ma>(), {-8000, 8000}},
    {24, 1, true, "temperature", "degC", field::value<&F::temperature_c>(), {-40, 90}},
    {25, 2, false, "battery_charge", "mAh", field::value<&F::battery_charge_mah>(), {0, 10000}},
    {26, 2, false, "battery_capacity", "mAh", field::value<&F::battery_capacity_mah>(), {0, 10000}},
    {27, 2, false, "wall_signal", "0..1023", field::value<&F::wall_signal>(), {0, 1023}},
    {28,
     2,
     false,
     "cliff_left_signal",
     "0..4095",
     field::value<&F::cliff_left_signal>(),
     {0, 4095}},
    {29,
     2,
     false,
     "cliff_front_left_signal",
     "0..4095",
     field::value<&F::cliff_front_left_signal>(),
     {0, 4095}},
    {30,
     2,
     false,
     "cliff_front_right_signal",
     "0..4095",
     field::value<&F::cliff_front_right_signal>(),
     {0, 4095}},
    {31,
     2,
     false,
     "cliff_right_signal",
     "0..4095",
     field::value<&F::cliff_right_signal>(),
     {0, 4095}},
    {32, 1, false, "unused_32", "", {}, {0, 0}},
    {33, 2, false, "unused_33", "", {}, {0, 0}},
    {34,
     1,
     false,
     "charging_sources",
     "bits",
     {field::write_charging_sources, field::read_charging_sources},
     {0, 3}},
    {35, 1, false, "oi_mode", "mode", field::value<&F::oi_mode>(), {0, 3}},
    {36, 1, false, "song_number", "song", field::value<&F::song_number>(), {0, 15}},
    {37, 1, false, "song_playing", "bool", field::value<&F::song_playing>(), {0, 1}},
    {38,
     1,
     false,
     "stream_packet_count",
     "count",
     field::value<&F::stream_packet_count>(),
     {0, 108}},
    {39,
     2,
     true,
     "requested_velocity",
     "mm/s",
     field::value<&F::requested_velocity_mm_s>(),
     {-500, 500}},
    {40,
     2,
     true,
     "requested_radius",
     "mm",
     field::value<&F::requested_radius_mm>(),
     {-32768, 32767}},
    {41,
     2,
     true,
     "requested_right_velocity",
     "mm/s",
     field::value<&F::requested_right_velocity_mm_s>(),
     {-500, 500}},
    {42,
     2,
     true,
     "requested_left_velocity",
     "mm/s",
     field::value<&F::requested_left_velocity_mm_s>(),
     {-500, 500}},
    {43,
     2,
     false,
     "left_encoder_counts",
     "counts",
     field::value<&F::left_encoder_counts>(),
     {0, 65535}},
    {44,
     2,
     false,
     "right_encoder_counts",
     "counts",
     field::value<&F::right_encoder_counts>(),
     {0, 65535}},
    {45,
     1,
     false,
     "light_bumper",
     "bits",
     {field::write_light_bumper, field::read_light_bumper},
     {0, 127}},
    {46,
     2,
     false,
     "light_bump_left_signal",
     "0..4095",
     field::value<&F::light_bump_left_signal>(),
     {0, 4095}},
    {47,
     2,
     false,
     "light_bump_front_left_signal",
     "0..4095",
     field::value<&F::light_bump_front_left_signal>(),
     {0, 4095}},
    {48,
     2,
     false,
     "light_bump_centre_left_signal",
     "0..4095",
     field::value<&F::light_bump_centre_left_signal>(),
     {0, 4095}},
    {49,
     2,
     false,
     "light_bump_centre_right_signal",
     "0..4095",
     field::value<&F::light_bump_centre_right_signal>(),
     {0, 4095}},
    {50,
     2,
     false,
     "light_bump_front_right_signal",
     "0..4095",
     field::value<&F::light_bump_front_right_signal>(),
     {0, 4095}},
    {51,
     2,
     false,
     "light_bump_right_signal",
     "0..4095",
     field::value<&F::light_bump_right_signal>(),
     {0, 4095}},
    {52,
     1,
     false,
     "ir_left",
     "IR character",
     field::ir<&F::ir_left>(),
     {0, 0, field::known_ir_character}},
    {53,
     1,
     false,
     "ir_right",
     "IR character",
     field::ir<&F::ir_right>(),
     {0, 0, field::known_ir_character}},
    {54,
     2,
     true,
     "left_motor_current",
     "mA",
     field::value<&F::left_motor_current_ma>(),
     {-32768, 32767}},
    {55,
     2,
     true,
     "right_motor_current",
     "mA",
     field::value<&F::right_motor_current_ma>(),
     {-32768, 32767}},
    {56,
     2,
     true,
     "main_brush_current",
     "mA",
     field::value<&F::main_brush_current_ma>(),
     {-32768, 32767}},
    {57,
     2,
     true,
     "side_brush_current",
     "mA",
     field::value<&F::side_brush_current_ma>(),
     {-32768, 32767}},
    {58, 1, false, "stasis", "bits", {field::write_stasis, field::read_stasis}, {0, 3}},
}};

inline constexpr std::array<GroupInfo, 11> group_table{{
    {0, 7, 26, 26},
    {1, 7, 16, 10},
    {2, 17, 20, 6},
    {3, 21, 26, 10},
    {4, 27, 34, 14},
    {5, 35, 42, 12},
    {6, 7, 42, 52},
    {100, 7, 58, 80},
    {101, 43, 58, 28},
    {106, 46, 51, 12},
    {107, 54, 58, 9},
}};

constexpr bool is_packet_id(std::uint8_t id) {
  return id >= first_packet_id && id <= last_packet_id;
}

// The hot paths (every packet of every frame) test is_packet_id and read packet_table's
// entry in place: this copy of the entry, names and all, was most of their cost.
constexpr std::optional<PacketInfo> packet_info(std::uint8_t id) {
  if (!is_packet_id(id)) return std::nullopt;
  return packet_table[id - first_packet_id];
}

constexpr std::optional<GroupInfo> group_info(std::uint8_t id) {
  for (const auto& group : group_table) {
    if (group.id == id) return group;
  }
  return std::nullopt;
}

// Data bytes that a packet or group id answers with; nullopt for an id the OI does not have.
constexpr std::optional<std::uint8_t> data_size(std::uint8_t id) {
  if (is_packet_id(id)) return packet_table[id - first_packet_id].size_bytes;
  if (auto group = group_info(id)) return group->size_bytes;
  return std::nullopt;
}

// Bytes a query (142/149) for these ids is answered with; nullopt if any id is unknown.
constexpr std::optional<std::size_t> query_reply_size(std::span<const std::uint8_t> ids) {
  std::size_t total = 0;
  for (auto id : ids) {
    auto size = data_size(id);
    if (!size) return std::nullopt;
    total += *size;
  }
  return total;
}

// The N byte of a stream frame: every id plus its data.
constexpr std::optional<std::size_t> stream_payload_size(std::span<const std::uint8_t> ids) {
  auto data = query_reply_size(ids);
  if (!data) return std::nullopt;
  return *data + ids.size();
}

// A whole stream frame on the wire: header, N, payload, checksum.
constexpr std::optional<std::size_t> stream_frame_size(std::span<const std::uint8_t> ids) {
  auto payload = stream_payload_size(ids);
  if (!payload) return std::nullopt;
  return *payload + 3;
}

// At 115200 8N1 about 172 bytes fit in one 15 ms stream slot; more corrupts the stream.
inline constexpr std::size_t stream_slot_bytes = 172;

// What behaved streams by default: the packets the daemon and the shipped plugins read,
// each by its own id, so that every id byte is a check on the frame's layout (a group
// carries one). Bumps and wheel drops, cliffs, the three IR receivers, charging state and
// sources, the battery, OI mode, the requested wheel velocities, the encoders and the six
// light-bump signals: 69 bytes on the wire, 6.0 ms of the 15 ms period at 115200 8N1.
inline constexpr std::array<std::uint8_t, 26> default_stream_packets{
    7,  9,  10, 11, 12, 17, 21, 22, 23, 24, 25, 26, 34,
    35, 41, 42, 43, 44, 46, 47, 48, 49, 50, 51, 52, 53};

namespace detail {
constexpr bool group_sizes_add_up() {
  for (const auto& group : group_table) {
    std::size_t sum = 0;
    for (int id = group.first; id <= group.last; ++id) {
      sum += packet_table[static_cast<std::size_t>(id - first_packet_id)].size_bytes;
    }
    if (sum != group.size_bytes) return false;
  }
  return true;
}
constexpr bool packet_ids_in_order() {
  for (std::size_t i = 0; i < packet_table.size(); ++i) {
    if (packet_table[i].id != first_packet_id + i) return false;
  }
  return true;
}
}  // namespace detail

static_assert(detail::packet_ids_in_order());
static_assert(stream_frame_size(default_stream_packets) == 69);
static_assert(detail::group_sizes_add_up(), "group sizes must match their member packets");

}  // namespace behave::oi
