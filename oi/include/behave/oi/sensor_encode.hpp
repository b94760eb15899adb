// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The robot's side of the sensor bytes, for the simulator: a SensorFrame into the exact
// stream frames and query replies a Create 2 sends.
#include <cstdint>
#include <span>

#include "behave/oi/commands.hpp"
#include "behave/sensor_frame.hpp"

namespace behave::oi {

// Appends one packet's or group's data bytes; false (nothing appended) for an unknown id.
bool encode_packet(std::uint8_t id, const SensorFrame& frame, Bytes& out);

// The reply to 142/149: the data of each id in order. Unknown ids contribute nothing.
Bytes encode_query_reply(std::span<const std::uint8_t> ids, const SensorFrame& frame);

// [19][N][id][data]...[checksum] with the sum of every byte ≡ 0 (mod 256).
Bytes encode_stream_frame(std::span<const std::uint8_t> ids, const SensorFrame& frame);

// The byte that makes the low 8 bits of the sum of `bytes` plus itself zero.
std::uint8_t stream_checksum(std::span<const std::uint8_t> bytes);

}  // namespace behave::oi
