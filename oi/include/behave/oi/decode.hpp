// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Sensor bytes (stream frames and query replies) into a SensorFrame. Pure: the caller
// sets the frame's timestamp.
#include <cstdint>
#include <span>

#include "behave/sensor_frame.hpp"

namespace behave::oi {

// One packet's or group's data bytes; false if the id is unknown or the size is wrong.
bool decode_packet(std::uint8_t id, std::span<const std::uint8_t> data, SensorFrame& frame);

// A stream frame's payload (id, data, id, data, ...), as StreamParser hands it out.
bool decode_stream_payload(std::span<const std::uint8_t> payload, SensorFrame& frame);

// A 142/149 reply: the raw data of `ids` in request order, groups included.
bool decode_query_reply(std::span<const std::uint8_t> ids, std::span<const std::uint8_t> data,
                        SensorFrame& frame);

}  // namespace behave::oi
