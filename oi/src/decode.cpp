// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/decode.hpp"

#include "behave/oi/commands.hpp"
#include "behave/oi/packets.hpp"

namespace behave::oi {
namespace {

// One single packet whose data size has already been checked, through its table entry.
void decode_single(std::uint8_t id, std::span<const std::uint8_t> d, SensorFrame& f) {
  const PacketInfo& packet = packet_table[id - first_packet_id];
  int raw = 0;
  if (packet.size_bytes == 2) {
    raw = packet.is_signed ? read_i16(d, 0) : read_u16(d, 0);
  } else {
    raw = packet.is_signed ? static_cast<std::int8_t>(d[0]) : d[0];
  }
  if (packet.field.write) packet.field.write(f, raw);  // 16, 32, 33: unused, always zero
  f.present.add(id);
}

}  // namespace

bool decode_packet(std::uint8_t id, std::span<const std::uint8_t> data, SensorFrame& frame) {
  if (is_packet_id(id)) {
    if (data.size() != packet_table[id - first_packet_id].size_bytes) return false;
    decode_single(id, data, frame);
    return true;
  }
  auto group = group_info(id);
  if (!group || data.size() != group->size_bytes) return false;
  std::size_t offset = 0;
  for (int member = group->first; member <= group->last; ++member) {
    const auto member_id = static_cast<std::uint8_t>(member);
    const auto size = packet_table[member_id - first_packet_id].size_bytes;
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
