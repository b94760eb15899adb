// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Splits the bytes of a 148 stream into whole, checksum-valid frames. Fed with byte spans
// in any split; resynchronises through garbage, ASCII text, truncated and corrupt frames.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace behave::oi {

struct StreamStats {
  std::uint64_t frames = 0;           // whole frames handed out
  std::uint64_t checksum_errors = 0;  // candidate frames whose checksum failed
  std::uint64_t layout_errors = 0;    // checksum passed but the ids were not the ones asked for
  std::uint64_t bytes_skipped = 0;    // bytes that belonged to no good frame
};

// A frame's payload: the ids and their data, between the N byte and the checksum.
struct StreamFrame {
  std::array<std::uint8_t, 255> bytes{};
  std::uint8_t size = 0;
  std::span<const std::uint8_t> payload() const { return {bytes.data(), size}; }
};

class StreamParser {
 public:
  StreamParser() = default;
  explicit StreamParser(std::span<const std::uint8_t> packet_ids) { expect(packet_ids); }

  // The packet list of the stream request; false (and nothing expected) if an id is unknown
  // or the payload would not fit the N byte. Drops any partly received frame.
  bool expect(std::span<const std::uint8_t> packet_ids);

  // Frames completed by these bytes, valid until the next call.
  std::span<const StreamFrame> feed(std::span<const std::uint8_t> bytes);

  const StreamStats& stats() const { return stats_; }
  std::size_t payload_size() const { return payload_size_; }
  // The fewest bytes that can complete the frame begun (a whole frame if none is), so a
  // reader can sleep until they are there: one wake per frame.
  std::size_t bytes_to_complete() const;

 private:
  enum class Candidate { good, need_more, bad };
  Candidate check_candidate(std::size_t at) const;
  bool layout_matches(std::span<const std::uint8_t> payload) const;
  void count_skipped(std::size_t count);  // the bytes themselves are passed over by the caller

  std::vector<std::uint8_t> ids_;
  std::vector<std::uint8_t> id_offsets_;  // where each id sits in the payload
  std::size_t payload_size_ = 0;
  std::vector<std::uint8_t> pending_;
  std::vector<StreamFrame> frames_;
  StreamStats stats_;
};

}  // namespace behave::oi
