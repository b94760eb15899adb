// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/sensor_encode.hpp"

#include <numeric>

#include "behave/oi/commands.hpp"

#include "behave/oi/opcodes.hpp"
#include "behave/oi/packets.hpp"

namespace behave::oi {
namespace {

void append_single(std::uint8_t id, const SensorFrame& frame, Bytes& out) {
  const PacketInfo& packet = packet_table[id - first_packet_id];
  const int value = packet.field.read ? packet.field.read(frame) : 0;  // unused: zero
  if (packet.size_bytes == 2) {
    append_i16(out, value);
  } else {
    out.push_back(static_cast<std::uint8_t>(value));
  }
}

}  // namespace

bool encode_packet(std::uint8_t id, const SensorFrame& frame, Bytes& out) {
  if (is_packet_id(id)) {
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
