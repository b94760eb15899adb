// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/stream_parser.hpp"

#include <algorithm>
#include <numeric>

#include "behave/oi/opcodes.hpp"
#include "behave/oi/packets.hpp"

namespace behave::oi {

bool StreamParser::expect(std::span<const std::uint8_t> packet_ids) {
  ids_.clear();
  id_offsets_.clear();
  payload_size_ = 0;
  pending_.clear();
  const auto payload = stream_payload_size(packet_ids);
  if (packet_ids.empty() || !payload || *payload > 255) return false;
  std::size_t offset = 0;
  for (auto id : packet_ids) {
    ids_.push_back(id);
    id_offsets_.push_back(static_cast<std::uint8_t>(offset));
    offset += 1 + *data_size(id);
  }
  payload_size_ = *payload;
  pending_.reserve(4 * (payload_size_ + 3));
  return true;
}

bool StreamParser::layout_matches(std::span<const std::uint8_t> payload) const {
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    if (payload[id_offsets_[i]] != ids_[i]) return false;
  }
  return true;
}

std::size_t StreamParser::bytes_to_complete() const {
  const std::size_t whole = payload_size_ + 3;  // header, N, payload, checksum
  if (payload_size_ == 0) return 1;
  if (pending_.size() >= whole) return 1;  // not expected after feed: bytes are waiting
  return whole - pending_.size();          // pending_ begins at a header, or is empty
}

// Whether a frame starts at `at`, given that pending_[at] is the header byte.
StreamParser::Candidate StreamParser::check_candidate(std::size_t at) const {
  const std::size_t available = pending_.size() - at;
  if (available < 2) return Candidate::need_more;
  if (pending_[at + 1] != payload_size_) return Candidate::bad;
  if (available < payload_size_ + 3) return Candidate::need_more;
  return Candidate::good;
}

void StreamParser::count_skipped(std::size_t count) {
  stats_.bytes_skipped += count;
}

std::span<const StreamFrame> StreamParser::feed(std::span<const std::uint8_t> bytes) {
  frames_.clear();
  if (payload_size_ == 0) {
    count_skipped(bytes.size());
    return {};
  }
  pending_.insert(pending_.end(), bytes.begin(), bytes.end());
  std::size_t at = 0;
  while (at < pending_.size()) {
    if (pending_[at] != stream_header) {
      const auto next =
          std::find(pending_.begin() + static_cast<long>(at), pending_.end(), stream_header);
      const auto header = static_cast<std::size_t>(next - pending_.begin());
      count_skipped(header - at);
      at = header;
      continue;
    }
    const Candidate candidate = check_candidate(at);
    if (candidate == Candidate::need_more) break;
    if (candidate == Candidate::bad) {
      count_skipped(1);
      ++at;
      continue;
    }
    const std::span<const std::uint8_t> whole(pending_.data() + at, payload_size_ + 3);
    const unsigned sum = std::accumulate(whole.begin(), whole.end(), 0U);
    const auto payload = whole.subspan(2, payload_size_);
    if ((sum & 0xFFU) != 0 || !layout_matches(payload)) {
      ++((sum & 0xFFU) != 0 ? stats_.checksum_errors : stats_.layout_errors);
      count_skipped(1);
      ++at;
      continue;
    }
    StreamFrame& frame = frames_.emplace_back();
    std::copy(payload.begin(), payload.end(), frame.bytes.begin());
    frame.size = static_cast<std::uint8_t>(payload.size());
    ++stats_.frames;
    at += whole.size();
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(at));
  return frames_;
}

}  // namespace behave::oi
