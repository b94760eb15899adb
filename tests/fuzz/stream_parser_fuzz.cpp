// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Any bytes, in any split, through the stream parser and the frame decoder: no crash, and
// every frame handed out has the asked-for layout and a good checksum.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "behave/oi/decode.hpp"
#include "behave/oi/sensor_encode.hpp"
#include "behave/oi/stream_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace behave;
  if (size < 2) return 0;
  // The first byte picks a packet list, the second a feed chunk size.
  static const std::uint8_t lists[][4] = {{100, 0, 0, 0}, {29, 13, 0, 0}, {7, 35, 106, 52}};
  const auto& list = lists[data[0] % 3];
  const std::size_t count = data[0] % 3 == 0 ? 1 : data[0] % 3 == 1 ? 2 : 4;
  const std::size_t chunk = 1 + data[1] % 97;
  oi::StreamParser parser(std::span(list, count));
  const std::span<const std::uint8_t> bytes(data + 2, size - 2);
  std::uint64_t frames = 0;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    for (const auto& frame : parser.feed(bytes.subspan(at, std::min(chunk, bytes.size() - at)))) {
      SensorFrame decoded;
      if (!oi::decode_stream_payload(frame.payload(), decoded)) std::abort();
      ++frames;
    }
  }
  const auto& stats = parser.stats();
  if (stats.frames != frames) std::abort();
  // Every input byte is either in a frame, skipped, or still waiting in a partial frame.
  const std::uint64_t framed = frames * (parser.payload_size() + 3);
  if (framed + stats.bytes_skipped > bytes.size()) std::abort();
  return 0;
}
