// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/frame_check.hpp"

#include <cmath>
#include <cstdlib>

#include "behave/oi/commands.hpp"
#include "behave/oi/packets.hpp"

namespace behave::oi {
namespace {

int raw_value(const PacketInfo& p, std::span<const std::uint8_t> d) {
  if (p.size_bytes == 2) return p.is_signed ? read_i16(d, 0) : read_u16(d, 0);
  return p.is_signed ? static_cast<std::int8_t>(d[0]) : d[0];
}

// One packet's or group's data; the id of the first impossible member, or 0.
std::uint8_t first_impossible(std::uint8_t id, std::span<const std::uint8_t> data) {
  if (is_packet_id(id)) {
    const auto& packet = packet_table[id - first_packet_id];
    return packet.valid.holds(raw_value(packet, data)) ? 0 : id;
  }
  const auto group = group_info(id);
  if (!group) return id;
  std::size_t offset = 0;
  for (int member = group->first; member <= group->last; ++member) {
    const auto& p = packet_table[static_cast<std::size_t>(member - first_packet_id)];
    if (!p.valid.holds(raw_value(p, data.subspan(offset, p.size_bytes))))
      return static_cast<std::uint8_t>(member);
    offset += p.size_bytes;
  }
  return 0;
}

}  // namespace

Rejection check_ranges(std::span<const std::uint8_t> payload) {
  std::size_t offset = 0;
  while (offset < payload.size()) {
    const auto id = payload[offset++];
    const auto size = data_size(id);
    if (!size || offset + *size > payload.size()) return {RejectKind::out_of_range, id};
    if (const auto bad = first_impossible(id, payload.subspan(offset, *size)))
      return {RejectKind::out_of_range, bad};
    offset += *size;
  }
  return {};
}

Rejection Plausibility::compare(const SensorFrame& from, const SensorFrame& to) const {
  const double elapsed_s = std::chrono::duration<double>(to.stamp - from.stamp).count();
  const auto counts = [](std::uint16_t a, std::uint16_t b) {  // modular 16-bit difference
    return std::abs(static_cast<int>(static_cast<std::int16_t>(static_cast<std::uint16_t>(b - a))));
  };
  const double max_counts =
      limits_.max_counts_per_s * std::max(0.0, elapsed_s) + limits_.count_slack;
  if (to.present.has(43) && from.present.has(43) &&
      counts(from.left_encoder_counts, to.left_encoder_counts) > max_counts)
    return {RejectKind::encoder_jump, 43};
  if (to.present.has(44) && from.present.has(44) &&
      counts(from.right_encoder_counts, to.right_encoder_counts) > max_counts)
    return {RejectKind::encoder_jump, 44};
  const double max_charge =
      limits_.max_charge_mah_per_s * std::max(0.0, elapsed_s) + limits_.charge_slack_mah;
  if (to.present.has(25) && from.present.has(25) &&
      std::abs(to.battery_charge_mah - from.battery_charge_mah) > max_charge)
    return {RejectKind::charge_jump, 25};
  const auto moved = [&](std::uint8_t id, int a, int b, int limit) {
    return to.present.has(id) && from.present.has(id) && std::abs(b - a) > limit;
  };
  if (moved(24, from.temperature_c, to.temperature_c, limits_.max_temperature_step_c))
    return {RejectKind::slow_value_jump, 24};
  if (moved(22, from.voltage_mv, to.voltage_mv, limits_.max_voltage_step_mv))
    return {RejectKind::slow_value_jump, 22};
  if (moved(26, from.battery_capacity_mah, to.battery_capacity_mah, limits_.max_capacity_step_mah))
    return {RejectKind::slow_value_jump, 26};
  return {};
}

Rejection Plausibility::check(const SensorFrame& frame) {
  if (!has_reference_ || frame.stamp - reference_.stamp > limits_.rebase_after) {
    reference_ = frame;
    has_reference_ = true;
    agreeing_ = 0;
    return {};
  }
  const auto verdict = compare(reference_, frame);
  if (!verdict) {
    reference_ = frame;
    agreeing_ = 0;
    return {};
  }
  // Not what the reference allows: a corrupt frame, or a robot that really changed (a reset
  // zeroes its encoders). A run of frames that agree among themselves is the latter.
  agreeing_ = agreeing_ > 0 && !compare(candidate_, frame) ? agreeing_ + 1 : 1;
  candidate_ = frame;
  if (agreeing_ >= limits_.agree_to_rebase) {
    reference_ = frame;
    agreeing_ = 0;
    return {};
  }
  return verdict;
}

void RejectionCounts::add(const Rejection& r) {
  if (!r) return;
  ++frames_rejected;
  switch (r.kind) {
    case RejectKind::out_of_range:
      ++out_of_range[r.packet_id % out_of_range.size()];
      break;
    case RejectKind::encoder_jump:
      ++encoder_jumps;
      break;
    case RejectKind::charge_jump:
      ++charge_jumps;
      break;
    case RejectKind::slow_value_jump:
      ++slow_value_jumps;
      break;
    case RejectKind::copy_mismatch:
      ++copy_mismatches;
      break;
    case RejectKind::none:
      break;
  }
}

}  // namespace behave::oi

#include "behave/oi/sensor_stream.hpp"

namespace behave::oi {

Rejection SensorStream::prove(std::span<const std::uint8_t> payload, SensorFrame& decoded) {
  if (const Rejection rejection = check_ranges(payload)) return rejection;
  if (!decode_stream_payload(payload, decoded)) return {RejectKind::out_of_range, 0};
  return plausibility_.check(decoded);
}

bool SensorStream::claims_hazard(std::span<const std::uint8_t> payload) {
  std::size_t offset = 0;
  while (offset < payload.size()) {
    const auto id = payload[offset++];
    const auto size = data_size(id);
    if (!size || offset + *size > payload.size()) return false;
    const bool hazard_packet = id == 7 || (id >= 9 && id <= 12);
    if (hazard_packet && payload[offset] != 0 &&
        packet_table[id - first_packet_id].valid.holds(payload[offset]))
      return true;
    if (id == 100 || id == 0 || id == 1 || id == 6) {  // groups that start with 7..12
      for (std::size_t i = 0; i < 6 && i < *size; ++i) {
        if (i != 1 && payload[offset + i] != 0 && payload[offset + i] <= (i == 0 ? 15 : 1))
          return true;
      }
    }
    offset += *size;
  }
  return false;
}

}  // namespace behave::oi
