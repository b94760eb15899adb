// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Any bytes, in any split and at any pace, through the whole proof path: parser, copy check,
// range checks, decoder and plausibility. No crash; every frame handed on has every value in its
// range and its encoders within what the wheels can do since the last one.
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "behave/oi/frame_check.hpp"
#include "behave/oi/packets.hpp"
#include "behave/oi/sensor_encode.hpp"
#include "behave/oi/sensor_stream.hpp"
#include "behave/oi/stream_copies.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace behave;
  if (size < 3) return 0;
  // The first byte picks the packet list (group 100, the default list once or twice) and
  // whether the start-up query's reply is awaited first, the second the chunk size, the
  // third the pace.
  static const std::uint8_t group_100[] = {100};
  static const auto twice = oi::stream_request(oi::default_stream_packets, 2);
  const std::span<const std::uint8_t> ids =
      data[0] % 3 == 1   ? std::span<const std::uint8_t>(group_100)
      : data[0] % 3 == 2 ? std::span<const std::uint8_t>(twice)
                         : std::span<const std::uint8_t>(oi::default_stream_packets);
  const std::size_t chunk = 1 + data[1] % 97;
  const auto pace = std::chrono::milliseconds(1 + data[2] % 40);
  oi::SensorStream stream(ids);
  if ((data[0] / 3) % 2 == 1) stream.await_reply();
  const std::span<const std::uint8_t> bytes(data + 3, size - 3);
  TimePoint now{}, last_stamp{};
  std::uint64_t frames = 0;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    now += pace;
    const auto fed = stream.feed(
        bytes.subspan(at, std::min(chunk, bytes.size() - at)), now, [&](const SensorFrame& f) {
          // What was accepted re-encodes to values in range.
          const auto again = oi::encode_stream_frame(ids, f);
          const std::span<const std::uint8_t> payload(again.data() + 2, again.size() - 3);
          if (oi::check_ranges(payload)) std::abort();
          // Stamped when its bytes came; of the frames one read completed (handed on or
          // rejected), each a nanosecond after the one before: stamps only rise.
          if (f.stamp <= last_stamp || f.stamp < now ||
              f.stamp - now >= std::chrono::microseconds(1))
            std::abort();
          last_stamp = f.stamp;
          ++frames;
        });
    if (fed.frames > 0 && frames == 0) std::abort();
  }
  if (frames + stream.rejected().frames_rejected != stream.stats().frames + stream.replies().taken)
    std::abort();
  return 0;
}
