#include "behave/oi/decode.hpp"

#include "behave/oi/commands.hpp"
#include "behave/oi/packets.hpp"

namespace behave::oi {
namespace {

constexpr bool bit(std::uint8_t value, int n) {
  return ((value >> n) & 1U) != 0;
}

void decode_bumps(std::uint8_t b, SensorFrame& f) {
  f.bump_right = bit(b, 0);
  f.bump_left = bit(b, 1);
  f.wheel_drop_right = bit(b, 2);
  f.wheel_drop_left = bit(b, 3);
}

void decode_overcurrents(std::uint8_t b, SensorFrame& f) {
  f.overcurrents = {bit(b, 0), bit(b, 2), bit(b, 3), bit(b, 4)};
}

void decode_buttons(std::uint8_t b, SensorFrame& f) {
  f.buttons = {bit(b, 0), bit(b, 1), bit(b, 2), bit(b, 3),
               bit(b, 4), bit(b, 5), bit(b, 6), bit(b, 7)};
}

void decode_light_bumper(std::uint8_t b, SensorFrame& f) {
  f.light_bumper = {bit(b, 0), bit(b, 1), bit(b, 2), bit(b, 3), bit(b, 4), bit(b, 5)};
}

// One single packet whose data size has already been checked.
void decode_single(std::uint8_t id, std::span<const std::uint8_t> d, SensorFrame& f) {
  const auto u16 = [&] { return read_u16(d, 0); };
  const auto i16 = [&] { return read_i16(d, 0); };
  switch (id) {
    case 7:
      decode_bumps(d[0], f);
      break;
    case 8:
      f.wall = d[0] != 0;
      break;
    case 9:
      f.cliff_left = d[0] != 0;
      break;
    case 10:
      f.cliff_front_left = d[0] != 0;
      break;
    case 11:
      f.cliff_front_right = d[0] != 0;
      break;
    case 12:
      f.cliff_right = d[0] != 0;
      break;
    case 13:
      f.virtual_wall = d[0] != 0;
      break;
    case 14:
      decode_overcurrents(d[0], f);
      break;
    case 15:
      f.dirt_detect = d[0];
      break;
    case 17:
      f.ir_omni = {d[0]};
      break;
    case 18:
      decode_buttons(d[0], f);
      break;
    case 19:
      f.distance_mm = i16();
      break;
    case 20:
      f.angle_deg = i16();
      break;
    case 21:
      f.charging_state = static_cast<ChargingState>(d[0]);
      break;
    case 22:
      f.voltage_mv = u16();
      break;
    case 23:
      f.current_ma = i16();
      break;
    case 24:
      f.temperature_c = static_cast<std::int8_t>(d[0]);
      break;
    case 25:
      f.battery_charge_mah = u16();
      break;
    case 26:
      f.battery_capacity_mah = u16();
      break;
    case 27:
      f.wall_signal = u16();
      break;
    case 28:
      f.cliff_left_signal = u16();
      break;
    case 29:
      f.cliff_front_left_signal = u16();
      break;
    case 30:
      f.cliff_front_right_signal = u16();
      break;
    case 31:
      f.cliff_right_signal = u16();
      break;
    case 34:
      f.charging_sources = {bit(d[0], 0), bit(d[0], 1)};
      break;
    case 35:
      f.oi_mode = static_cast<OiMode>(d[0]);
      break;
    case 36:
      f.song_number = d[0];
      break;
    case 37:
      f.song_playing = d[0] != 0;
      break;
    case 38:
      f.stream_packet_count = d[0];
      break;
    case 39:
      f.requested_velocity_mm_s = i16();
      break;
    case 40:
      f.requested_radius_mm = i16();
      break;
    case 41:
      f.requested_right_velocity_mm_s = i16();
      break;
    case 42:
      f.requested_left_velocity_mm_s = i16();
      break;
    case 43:
      f.left_encoder_counts = u16();
      break;
    case 44:
      f.right_encoder_counts = u16();
      break;
    case 45:
      decode_light_bumper(d[0], f);
      break;
    case 46:
      f.light_bump_left_signal = u16();
      break;
    case 47:
      f.light_bump_front_left_signal = u16();
      break;
    case 48:
      f.light_bump_centre_left_signal = u16();
      break;
    case 49:
      f.light_bump_centre_right_signal = u16();
      break;
    case 50:
      f.light_bump_front_right_signal = u16();
      break;
    case 51:
      f.light_bump_right_signal = u16();
      break;
    case 52:
      f.ir_left = {d[0]};
      break;
    case 53:
      f.ir_right = {d[0]};
      break;
    case 54:
      f.left_motor_current_ma = i16();
      break;
    case 55:
      f.right_motor_current_ma = i16();
      break;
    case 56:
      f.main_brush_current_ma = i16();
      break;
    case 57:
      f.side_brush_current_ma = i16();
      break;
    case 58:
      f.stasis = {bit(d[0], 0), bit(d[0], 1)};
      break;
    default:
      break;  // 16, 32, 33: unused, always zero
  }
  f.present.add(id);
}

}  // namespace

bool decode_packet(std::uint8_t id, std::span<const std::uint8_t> data, SensorFrame& frame) {
  if (auto packet = packet_info(id)) {
    if (data.size() != packet->size_bytes) return false;
    decode_single(id, data, frame);
    return true;
  }
  auto group = group_info(id);
  if (!group || data.size() != group->size_bytes) return false;
  std::size_t offset = 0;
  for (int member = group->first; member <= group->last; ++member) {
    const auto member_id = static_cast<std::uint8_t>(member);
    const auto size = packet_info(member_id)->size_bytes;
    decode_single(member_id, data.subspan(offset, size), frame);
    offset += size;
  }
  return true;
}

bool decode_stream_payload(std::span<const std::uint8_t> payload, SensorFrame& frame) {
  std::size_t offset = 0;
  while (offset < payload.size()) {
    const auto id = payload[offset++];
    const auto size = data_size(id);
    if (!size || offset + *size > payload.size()) return false;
    if (!decode_packet(id, payload.subspan(offset, *size), frame)) return false;
    offset += *size;
  }
  return true;
}

bool decode_query_reply(std::span<const std::uint8_t> ids, std::span<const std::uint8_t> data,
                        SensorFrame& frame) {
  const auto expected = query_reply_size(ids);
  if (!expected || *expected != data.size()) return false;
  std::size_t offset = 0;
  for (auto id : ids) {
    const auto size = *data_size(id);
    decode_packet(id, data.subspan(offset, size), frame);
    offset += size;
  }
  return true;
}

}  // namespace behave::oi
