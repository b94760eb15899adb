// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The reply to a Query List (149) of the stream's own list, sent at start-up: the robot
// answers it at once, where its first stream frame comes a whole stream period after the
// request. The reply is the raw data of each id in order, with no header and no checksum;
// it is laid out as a stream frame's payload (id, data, ...) so that it is proven as a frame
// is (copies, ranges, decoder, plausibility). The two copies stand in for the checksum.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace behave::oi {

class QueryReply {
 public:
  // The ids asked for (the stream request's list, copies included). Not yet awaited.
  void expect(std::span<const std::uint8_t> ids);
  // Awaits a reply from the next byte on; false (and nothing awaited) if the ids cannot be
  // laid out as one frame's payload.
  bool await();
  void stop_awaiting() { awaiting_ = false; }
  bool awaiting() const { return awaiting_; }

  // Takes what the reply still lacks from the front of `bytes`; how many bytes it took.
  std::size_t take(std::span<const std::uint8_t> bytes);
  bool complete() const { return data_size_ > 0 && have_ == data_size_; }
  std::size_t bytes_to_complete() const { return data_size_ - have_; }

  // The bytes taken, as they came (for the stream parser, if they prove no reply).
  std::span<const std::uint8_t> taken() const { return {data_.data(), have_}; }
  // Once complete: the reply laid out as a stream payload.
  std::span<const std::uint8_t> payload();

 private:
  std::vector<std::uint8_t> ids_;
  std::size_t data_size_ = 0;  // 0: the list cannot be laid out as one frame's payload
  bool awaiting_ = false;
  std::size_t have_ = 0;
  std::array<std::uint8_t, 255> data_{};
  std::array<std::uint8_t, 255> payload_{};
};

}  // namespace behave::oi
