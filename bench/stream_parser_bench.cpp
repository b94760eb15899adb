// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Parsing a streamed group-100 frame: how many bytes and frames per second the I/O thread
// can split and decode. At 115200 baud the robot sends at most 11 520 bytes/s.
#include <benchmark/benchmark.h>

#include "behave/oi/decode.hpp"
#include "behave/oi/sensor_encode.hpp"
#include "behave/oi/stream_parser.hpp"

namespace {

using namespace behave;

const std::vector<std::uint8_t> group_100{100};

// A second of stream: 66 frames back to back, as a burst from a USB serial adapter.
oi::Bytes stream_bytes(int frames) {
  SensorFrame frame;
  oi::Bytes bytes;
  for (int i = 0; i < frames; ++i) {
    frame.left_encoder_counts = static_cast<std::uint16_t>(i * 37);
    frame.voltage_mv = static_cast<std::uint16_t>(15000 + i);
    const auto one = oi::encode_stream_frame(group_100, frame);
    bytes.insert(bytes.end(), one.begin(), one.end());
  }
  return bytes;
}

void BM_ParseGroup100Stream(benchmark::State& state) {
  const auto bytes = stream_bytes(66);
  const auto chunk = static_cast<std::size_t>(state.range(0));
  oi::StreamParser parser(group_100);
  SensorFrame decoded;
  std::int64_t frames = 0;
  for (auto _ : state) {
    for (std::size_t at = 0; at < bytes.size(); at += chunk) {
      const auto part = std::span(bytes).subspan(at, std::min(chunk, bytes.size() - at));
      for (const auto& frame : parser.feed(part)) {
        oi::decode_stream_payload(frame.payload(), decoded);
        ++frames;
      }
    }
    benchmark::DoNotOptimize(decoded);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
// Chunk sizes: one byte at a time (worst case), one frame, a 4 KiB read.
BENCHMARK(BM_ParseGroup100Stream)->Arg(1)->Arg(84)->Arg(4096);

}  // namespace

BENCHMARK_MAIN();
