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
#include "behave/oi/query_reply.hpp"
#include "behave/oi/stream_copies.hpp"
#include "behave/oi/stream_parser.hpp"
#include "behave/sensor_frame.hpp"

namespace behave::oi {

struct FeedResult {
  std::size_t frames = 0;         // proven frames handed on
  std::size_t hazard_claims = 0;  // rejected frames that claim a bump, cliff or wheel drop
  bool copies_resampled = false;  // the robot's own copies differ: ask for one copy instead
  bool reply_rejected = false;    // the bytes awaited as the query's reply proved none
};

struct ReplyCounts {
  std::uint64_t taken = 0;     // start-up query replies proven and handed on as frames
  std::uint64_t rejected = 0;  // awaited, but the bytes proved no reply (fed to the parser)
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
    reply_.expect(packet_ids);
    return parser_.expect(packet_ids);
  }

  // A Query List (149) of the expected list goes out next: its reply is awaited as the next
  // bytes, ahead of any stream frame. Only with copies, which stand in for the checksum a
  // reply lacks; false (nothing awaited, so send no query) without them.
  bool await_reply() { return copies_.copies_anything() && reply_.await(); }

  // Calls `on_frame(const SensorFrame&)` for each proven frame these bytes complete,
  // stamped `stamp` (when the bytes arrived). A rejected frame is counted; if it claims a
  // hazard, the caller may stop the robot at once (stopping never waits for proof).
  // Stamps only rise: frames completed by one read are a nanosecond apart, since a frame's
  // stamp is how the control core tells a new frame from the one it has already stepped on.
  template <class OnFrame>
  FeedResult feed(std::span<const std::uint8_t> bytes, TimePoint stamp, OnFrame&& on_frame) {
    FeedResult result;
    if (reply_.awaiting()) {
      bytes = bytes.subspan(reply_.take(bytes));
      if (!reply_.complete()) return result;
      reply_.stop_awaiting();
      // Bytes that are no reply (a stream already running, a byte lost) lose nothing: the
      // parser finds any frame among them.
      if (!take_reply(stamp, on_frame, result))
        feed_frames(reply_.taken(), stamp, on_frame, result);
    }
    feed_frames(bytes, stamp, on_frame, result);
    return result;
  }

  // Inside on_frame: the payload (ids and data) of the frame being handed on (a reply's laid
  // out as a frame's).
  std::span<const std::uint8_t> handed_on() const { return handed_on_; }

  const StreamStats& stats() const { return parser_.stats(); }
  std::size_t bytes_to_complete() const {
    return reply_.awaiting() ? reply_.bytes_to_complete() : parser_.bytes_to_complete();
  }
  const RejectionCounts& rejected() const { return rejected_; }
  const ReplyCounts& replies() const { return replies_; }

 private:
  template <class OnFrame>
  void feed_frames(std::span<const std::uint8_t> bytes, TimePoint stamp, OnFrame& on_frame,
                   FeedResult& result) {
    for (const auto& frame : parser_.feed(bytes)) {
      SensorFrame decoded;
      decoded.stamp = rising(stamp);
      Rejection rejection = copies_.check(frame.payload());
      if (copies_.copies_anything() && agreement_.add(static_cast<bool>(rejection)))
        result.copies_resampled = true;
      if (!rejection) rejection = prove(frame.payload(), decoded);
      if (rejection) {
        rejected_.add(rejection);
        result.hazard_claims += claims_hazard(frame.payload());
        continue;
      }
      hand_on(frame.payload(), decoded, on_frame, result);
    }
  }

  // The reply's copies are not counted towards resampling: one reply says too little.
  template <class OnFrame>
  bool take_reply(TimePoint stamp, OnFrame& on_frame, FeedResult& result) {
    const auto payload = reply_.payload();
    SensorFrame decoded;
    decoded.stamp = rising(stamp);
    Rejection rejection = copies_.check(payload);
    if (!rejection) rejection = prove(payload, decoded);
    if (rejection) {
      ++replies_.rejected;
      result.reply_rejected = true;
      return false;
    }
    ++replies_.taken;
    hand_on(payload, decoded, on_frame, result);
    return true;
  }

  template <class OnFrame>
  void hand_on(std::span<const std::uint8_t> payload, const SensorFrame& decoded, OnFrame& on_frame,
               FeedResult& result) {
    ++result.frames;
    handed_on_ = payload;
    on_frame(decoded);
  }

  TimePoint rising(TimePoint stamp) {
    last_stamp_ = stamp > last_stamp_ ? stamp : last_stamp_ + std::chrono::nanoseconds(1);
    return last_stamp_;
  }

  // A payload whose copies agree: its ranges, its decoding and its plausibility.
  Rejection prove(std::span<const std::uint8_t> payload, SensorFrame& decoded);
  // Whether the bump/wheel-drop or cliff packets, read alone, say there is a hazard.
  static bool claims_hazard(std::span<const std::uint8_t> payload);

  StreamParser parser_;
  CopyCheck copies_;
  CopyAgreement agreement_;
  QueryReply reply_;
  ReplyCounts replies_;
  Plausibility plausibility_;
  RejectionCounts rejected_;
  std::span<const std::uint8_t> handed_on_;
  TimePoint last_stamp_{};
};

}  // namespace behave::oi
