// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/query_reply.hpp"

#include <algorithm>

#include "behave/oi/packets.hpp"

namespace behave::oi {

// The sizes come from the packet table, as the stream parser's do: an unknown id, or a list
// whose frame payload would not fit its N byte, awaits nothing.
void QueryReply::expect(std::span<const std::uint8_t> ids) {
  ids_.assign(ids.begin(), ids.end());
  const auto payload = stream_payload_size(ids);
  data_size_ = payload && *payload <= payload_.size() ? *query_reply_size(ids) : 0;
  awaiting_ = false;
  have_ = 0;
}

bool QueryReply::await() {
  have_ = 0;
  awaiting_ = data_size_ > 0;
  return awaiting_;
}

std::size_t QueryReply::take(std::span<const std::uint8_t> bytes) {
  if (!awaiting_) return 0;
  const auto n = std::min(bytes.size(), data_size_ - have_);
  std::copy_n(bytes.begin(), n, data_.begin() + static_cast<long>(have_));
  have_ += n;
  return n;
}

std::span<const std::uint8_t> QueryReply::payload() {
  std::size_t at = 0, from = 0;
  for (const auto id : ids_) {
    const std::size_t size = *data_size(id);  // known: expect() took the list
    payload_[at++] = id;
    std::copy_n(data_.begin() + static_cast<long>(from), size,
                payload_.begin() + static_cast<long>(at));
    at += size;
    from += size;
  }
  return {payload_.data(), at};
}

}  // namespace behave::oi
