// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A second copy of every packet in each stream frame, and the check that both copies agree.
// The OI's one-byte additive checksum passes two corrupt bytes whose errors cancel (about
// 1 in 256 of them); range and plausibility checks cannot see such a frame when its values
// stay possible. With every packet sent twice, a corrupt frame passes only if the same error
// hits both copies of each changed byte and still cancels in the sum: four or more faults
// in one frame, in matching places.
#include <cstdint>
#include <span>
#include <vector>

#include "behave/oi/frame_check.hpp"

namespace behave::oi {

// The list to request for `packets` sent `copies` times (1 or 2). Distance (19) and angle
// (20), and the groups that hold them, count from their last report, so the robot would
// answer their second copy with zero: they are sent once.
std::vector<std::uint8_t> stream_request(std::span<const std::uint8_t> packets, int copies);

// Where a stream payload holds the same packet twice, and whether both copies agree.
class CopyCheck {
 public:
  CopyCheck() = default;
  explicit CopyCheck(std::span<const std::uint8_t> request) { expect(request); }
  void expect(std::span<const std::uint8_t> request);

  // The first packet whose copies differ; none if all agree (or nothing is copied).
  // The payload's layout has been checked by the parser.
  Rejection check(std::span<const std::uint8_t> payload) const;
  bool copies_anything() const { return !pairs_.empty(); }

 private:
  struct Pair {
    std::uint8_t id;
    std::uint8_t first;   // offset of the first copy's data in the payload
    std::uint8_t second;  // and of the second's
    std::uint8_t size;
  };
  std::vector<Pair> pairs_;
};

// Whether the robot itself sends copies that differ (firmware that samples a packet again
// for its second copy), as opposed to a noisy cable: on a cable, a checksum-valid frame with
// differing copies is rare (about 1 in 10³ frames at 1% of bytes corrupt); a robot that
// resamples makes most frames differ while it moves. Decided over a window of frames.
class CopyAgreement {
 public:
  static constexpr int window_frames = 64;
  static constexpr int disagreeing_to_conclude = 16;

  // One checksum-valid frame; true once the robot is judged to resample its copies.
  bool add(bool copies_differ);
  void reset() { bits_ = 0; }

 private:
  std::uint64_t bits_ = 0;  // the last window_frames verdicts, 1 = differed
};

}  // namespace behave::oi
