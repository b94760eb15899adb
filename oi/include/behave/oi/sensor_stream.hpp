// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Bytes from the robot into proven SensorFrames: the stream parser (whole frames, checksum,
// the packet ids of the requested list), the agreement of each packet's two copies, the range check
// of every value, the decoder, and plausibility against the last accepted frame. This is the one
// path behaved's serial link and the simulator's lockstep runner both take, so what the runner
// measures is what the daemon runs.
#include <chrono>
#include <cstdint>
#include <span>

#include "behave/oi/decode.hpp"
#include "behave/oi/frame_check.hpp"
#include "behave/oi/stream_copies.hpp"
#include "behave/oi/stream_parser.hpp"
#include "behave/sensor_frame.hpp"

namespace behave::oi {

struct FeedResult {
  std::size_t frames = 0;         // proven frames handed on
  std::size_t hazard_claims = 0;  // rejected frames that claim a bump, cliff or wheel drop
  bool copies_resampled = false;  // the robot's own copies differ: ask for one copy instead
};

class SensorStream {
 public:
  SensorStream() = default;
  explicit SensorStream(std::span<const std::uint8_t> packet_ids) { expect(packet_ids); }

  // The stream request's list, second copies included (see stream_request).
  bool expect(std::span<const std::uint8_t> packet_ids) {
    plausibility_.reset();
    agreement_.reset();
    copies_.expect(packet_ids);
    return parser_.expect(packet_ids);
  }

  // Calls `on_frame(const SensorFrame&)` for each proven frame these bytes complete,
  // stamped `stamp` (when the bytes arrived). A rejected frame is counted; if it claims a
  // hazard, the caller may stop the robot at once (stopping never waits for proof).
  // Stamps only rise: frames completed by one read are a nanosecond apart, since a frame's
  // stamp is how the control core tells a new frame from the one it has already stepped on.
  template <class OnFrame>
  FeedResult feed(std::span<const std::uint8_t> bytes, TimePoint stamp, OnFrame&& on_frame) {
    FeedResult result;
    for (const auto& frame : parser_.feed(bytes)) {
      SensorFrame decoded;
      decoded.stamp = stamp > last_stamp_ ? stamp : last_stamp_ + std::chrono::nanoseconds(1);
      last_stamp_ = decoded.stamp;
      Rejection rejection = copies_.check(frame.payload());
      if (copies_.copies_anything() && agreement_.add(static_cast<bool>(rejection)))
        result.copies_resampled = true;
      if (!rejection) rejection = check_ranges(frame.payload());
      if (!rejection && !decode_stream_payload(frame.payload(), decoded))
        rejection = {RejectKind::out_of_range, 0};
      if (!rejection) rejection = plausibility_.check(decoded);
      if (rejection) {
        rejected_.add(rejection);
        result.hazard_claims += claims_hazard(frame.payload());
        continue;
      }
      ++result.frames;
      handed_on_ = frame.payload();
      on_frame(static_cast<const SensorFrame&>(decoded));
    }
    return result;
  }

  // Inside on_frame: the payload (ids and data) of the frame being handed on.
  std::span<const std::uint8_t> handed_on() const { return handed_on_; }

  const StreamStats& stats() const { return parser_.stats(); }
  std::size_t bytes_to_complete() const { return parser_.bytes_to_complete(); }
  const RejectionCounts& rejected() const { return rejected_; }

 private:
  // Whether the bump/wheel-drop or cliff packets, read alone, say there is a hazard.
  static bool claims_hazard(std::span<const std::uint8_t> payload);

  StreamParser parser_;
  CopyCheck copies_;
  CopyAgreement agreement_;
  Plausibility plausibility_;
  RejectionCounts rejected_;
  std::span<const std::uint8_t> handed_on_;
  TimePoint last_stamp_{};
};

}  // namespace behave::oi
