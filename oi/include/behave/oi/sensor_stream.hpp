#pragma once
// Bytes from the robot into SensorFrames: the stream parser and the decoder together. This
// is the one path behaved's serial link and the simulator's lockstep runner both take, so
// what the runner measures is what the daemon runs.
#include <cstdint>
#include <span>

#include "behave/oi/decode.hpp"
#include "behave/oi/stream_parser.hpp"
#include "behave/sensor_frame.hpp"

namespace behave::oi {

class SensorStream {
 public:
  SensorStream() = default;
  explicit SensorStream(std::span<const std::uint8_t> packet_ids) { expect(packet_ids); }

  bool expect(std::span<const std::uint8_t> packet_ids) { return parser_.expect(packet_ids); }

  // Calls `on_frame(const SensorFrame&)` for each whole frame these bytes complete, stamped
  // `stamp` (when the bytes arrived); returns how many.
  template <class OnFrame>
  std::size_t feed(std::span<const std::uint8_t> bytes, TimePoint stamp, OnFrame&& on_frame) {
    std::size_t decoded_frames = 0;
    for (const auto& frame : parser_.feed(bytes)) {
      SensorFrame decoded;
      decoded.stamp = stamp;
      if (!decode_stream_payload(frame.payload(), decoded)) {
        ++undecodable_;
        continue;
      }
      ++decoded_frames;
      on_frame(static_cast<const SensorFrame&>(decoded));
    }
    return decoded_frames;
  }

  const StreamStats& stats() const { return parser_.stats(); }
  std::uint64_t undecodable() const { return undecodable_; }

 private:
  StreamParser parser_;
  std::uint64_t undecodable_ = 0;
};

}  // namespace behave::oi
