#pragma once
// The OI's sensor packets 7..58 and groups 0..6, 100..107 (create2-oi.md §4.1, §4.2).
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace behave::oi {

struct PacketInfo {
  std::uint8_t id = 0;
  std::uint8_t size_bytes = 0;
  bool is_signed = false;
  std::string_view name;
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

inline constexpr std::array<PacketInfo, 52> packet_table{{
    {7, 1, false, "bumps_wheel_drops"},
    {8, 1, false, "wall"},
    {9, 1, false, "cliff_left"},
    {10, 1, false, "cliff_front_left"},
    {11, 1, false, "cliff_front_right"},
    {12, 1, false, "cliff_right"},
    {13, 1, false, "virtual_wall"},
    {14, 1, false, "overcurrents"},
    {15, 1, false, "dirt_detect"},
    {16, 1, false, "unused_16"},
    {17, 1, false, "ir_omni"},
    {18, 1, false, "buttons"},
    {19, 2, true, "distance"},
    {20, 2, true, "angle"},
    {21, 1, false, "charging_state"},
    {22, 2, false, "voltage"},
    {23, 2, true, "current"},
    {24, 1, true, "temperature"},
    {25, 2, false, "battery_charge"},
    {26, 2, false, "battery_capacity"},
    {27, 2, false, "wall_signal"},
    {28, 2, false, "cliff_left_signal"},
    {29, 2, false, "cliff_front_left_signal"},
    {30, 2, false, "cliff_front_right_signal"},
    {31, 2, false, "cliff_right_signal"},
    {32, 1, false, "unused_32"},
    {33, 2, false, "unused_33"},
    {34, 1, false, "charging_sources"},
    {35, 1, false, "oi_mode"},
    {36, 1, false, "song_number"},
    {37, 1, false, "song_playing"},
    {38, 1, false, "stream_packet_count"},
    {39, 2, true, "requested_velocity"},
    {40, 2, true, "requested_radius"},
    {41, 2, true, "requested_right_velocity"},
    {42, 2, true, "requested_left_velocity"},
    {43, 2, false, "left_encoder_counts"},
    {44, 2, false, "right_encoder_counts"},
    {45, 1, false, "light_bumper"},
    {46, 2, false, "light_bump_left_signal"},
    {47, 2, false, "light_bump_front_left_signal"},
    {48, 2, false, "light_bump_centre_left_signal"},
    {49, 2, false, "light_bump_centre_right_signal"},
    {50, 2, false, "light_bump_front_right_signal"},
    {51, 2, false, "light_bump_right_signal"},
    {52, 1, false, "ir_left"},
    {53, 1, false, "ir_right"},
    {54, 2, true, "left_motor_current"},
    {55, 2, true, "right_motor_current"},
    {56, 2, true, "main_brush_current"},
    {57, 2, true, "side_brush_current"},
    {58, 1, false, "stasis"},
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

constexpr std::optional<PacketInfo> packet_info(std::uint8_t id) {
  if (id < first_packet_id || id > last_packet_id) return std::nullopt;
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
  if (auto packet = packet_info(id)) return packet->size_bytes;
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
static_assert(detail::group_sizes_add_up(), "group sizes must match their member packets");

}  // namespace behave::oi
