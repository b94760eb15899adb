// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/stream_copies.hpp"

#include <algorithm>
#include <bit>

#include "behave/oi/packets.hpp"

static_assert(behave::oi::CopyAgreement::window_frames == 64, "the window is one 64-bit word");

namespace behave::oi {
namespace {

// Distance and angle reset when they are reported: a second copy would read zero.
bool reset_on_report(std::uint8_t id) {
  if (id == 19 || id == 20) return true;
  const auto group = group_info(id);
  return group && group->first <= 20 && 19 <= group->last;
}

}  // namespace

std::vector<std::uint8_t> stream_request(std::span<const std::uint8_t> packets, int copies) {
  std::vector<std::uint8_t> request(packets.begin(), packets.end());
  if (copies < 2) return request;
  for (auto id : packets) {
    if (!reset_on_report(id)) request.push_back(id);
  }
  return request;
}

void CopyCheck::expect(std::span<const std::uint8_t> request) {
  pairs_.clear();
  std::vector<std::uint8_t> offsets;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < request.size(); ++i) {
    const auto size = data_size(request[i]).value_or(0);
    offsets.push_back(static_cast<std::uint8_t>(offset + 1));
    for (std::size_t j = 0; j < i; ++j) {
      if (request[j] != request[i]) continue;
      pairs_.push_back({request[i], offsets[j], offsets[i], size});
      break;  // a third copy is compared with the first
    }
    offset += 1 + size;
    if (offset > 255) return pairs_.clear();  // no payload that large: the parser expects none
  }
}

Rejection CopyCheck::check(std::span<const std::uint8_t> payload) const {
  for (const auto& pair : pairs_) {
    if (pair.second + pair.size > payload.size()) return {RejectKind::copy_mismatch, pair.id};
    if (!std::equal(payload.begin() + pair.first, payload.begin() + pair.first + pair.size,
                    payload.begin() + pair.second))
      return {RejectKind::copy_mismatch, pair.id};
  }
  return {};
}

bool CopyAgreement::add(bool copies_differ) {
  bits_ = (bits_ << 1) | (copies_differ ? 1U : 0U);
  return std::popcount(bits_) >= disagreeing_to_conclude;
}

}  // namespace behave::oi
