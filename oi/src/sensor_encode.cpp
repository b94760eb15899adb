#include "behave/oi/sensor_encode.hpp"

#include <numeric>

#include "behave/oi/opcodes.hpp"
#include "behave/oi/packets.hpp"

namespace behave::oi {
namespace {

constexpr std::uint8_t bits(std::initializer_list<bool> flags) {
  std::uint8_t value = 0;
  int n = 0;
  for (bool flag : flags) {
    if (flag) value = static_cast<std::uint8_t>(value | (1U << n));
    ++n;
  }
  return value;
}

std::uint8_t bumps_byte(const SensorFrame& f) {
  return bits({f.bump_right, f.bump_left, f.wheel_drop_right, f.wheel_drop_left});
}

std::uint8_t overcurrents_byte(const Overcurrents& o) {
  return bits({o.side_brush, false, o.main_brush, o.right_wheel, o.left_wheel});
}

std::uint8_t buttons_byte(const Buttons& b) {
  return bits({b.clean, b.spot, b.dock, b.minute, b.hour, b.day, b.schedule, b.clock});
}

std::uint8_t light_bumper_byte(const LightBumper& l) {
  return bits({l.left, l.front_left, l.centre_left, l.centre_right, l.front_right, l.right});
}

// The data of one single packet, as a 1- or 2-byte value.
int single_value(std::uint8_t id, const SensorFrame& f) {
  switch (id) {
    case 7:
      return bumps_byte(f);
    case 8:
      return f.wall;
    case 9:
      return f.cliff_left;
    case 10:
      return f.cliff_front_left;
    case 11:
      return f.cliff_front_right;
    case 12:
      return f.cliff_right;
    case 13:
      return f.virtual_wall;
    case 14:
      return overcurrents_byte(f.overcurrents);
    case 15:
      return f.dirt_detect;
    case 17:
      return f.ir_omni.code;
    case 18:
      return buttons_byte(f.buttons);
    case 19:
      return f.distance_mm;
    case 20:
      return f.angle_deg;
    case 21:
      return static_cast<int>(f.charging_state);
    case 22:
      return f.voltage_mv;
    case 23:
      return f.current_ma;
    case 24:
      return f.temperature_c;
    case 25:
      return f.battery_charge_mah;
    case 26:
      return f.battery_capacity_mah;
    case 27:
      return f.wall_signal;
    case 28:
      return f.cliff_left_signal;
    case 29:
      return f.cliff_front_left_signal;
    case 30:
      return f.cliff_front_right_signal;
    case 31:
      return f.cliff_right_signal;
    case 34:
      return bits({f.charging_sources.internal_charger, f.charging_sources.home_base});
    case 35:
      return static_cast<int>(f.oi_mode);
    case 36:
      return f.song_number;
    case 37:
      return f.song_playing;
    case 38:
      return f.stream_packet_count;
    case 39:
      return f.requested_velocity_mm_s;
    case 40:
      return f.requested_radius_mm;
    case 41:
      return f.requested_right_velocity_mm_s;
    case 42:
      return f.requested_left_velocity_mm_s;
    case 43:
      return f.left_encoder_counts;
    case 44:
      return f.right_encoder_counts;
    case 45:
      return light_bumper_byte(f.light_bumper);
    case 46:
      return f.light_bump_left_signal;
    case 47:
      return f.light_bump_front_left_signal;
    case 48:
      return f.light_bump_centre_left_signal;
    case 49:
      return f.light_bump_centre_right_signal;
    case 50:
      return f.light_bump_front_right_signal;
    case 51:
      return f.light_bump_right_signal;
    case 52:
      return f.ir_left.code;
    case 53:
      return f.ir_right.code;
    case 54:
      return f.left_motor_current_ma;
    case 55:
      return f.right_motor_current_ma;
    case 56:
      return f.main_brush_current_ma;
    case 57:
      return f.side_brush_current_ma;
    case 58:
      return bits({f.stasis.forward_progress, f.stasis.disabled});
    default:
      return 0;  // 16, 32, 33: unused
  }
}

void append_single(std::uint8_t id, const SensorFrame& frame, Bytes& out) {
  const int value = single_value(id, frame);
  if (packet_info(id)->size_bytes == 2) {
    append_i16(out, value);
  } else {
    out.push_back(static_cast<std::uint8_t>(value));
  }
}

}  // namespace

bool encode_packet(std::uint8_t id, const SensorFrame& frame, Bytes& out) {
  if (packet_info(id)) {
    append_single(id, frame, out);
    return true;
  }
  auto group = group_info(id);
  if (!group) return false;
  for (int member = group->first; member <= group->last; ++member) {
    append_single(static_cast<std::uint8_t>(member), frame, out);
  }
  return true;
}

Bytes encode_query_reply(std::span<const std::uint8_t> ids, const SensorFrame& frame) {
  Bytes out;
  for (auto id : ids)
    encode_packet(id, frame, out);
  return out;
}

std::uint8_t stream_checksum(std::span<const std::uint8_t> bytes) {
  const unsigned sum = std::accumulate(bytes.begin(), bytes.end(), 0U);
  return static_cast<std::uint8_t>((256U - (sum & 0xFFU)) & 0xFFU);
}

Bytes encode_stream_frame(std::span<const std::uint8_t> ids, const SensorFrame& frame) {
  Bytes out{stream_header, 0};
  for (auto id : ids) {
    if (!data_size(id)) continue;
    out.push_back(id);
    encode_packet(id, frame, out);
  }
  out[1] = static_cast<std::uint8_t>(out.size() - 2);
  out.push_back(stream_checksum(out));
  return out;
}

}  // namespace behave::oi
