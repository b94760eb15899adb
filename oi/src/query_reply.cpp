// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/query_reply.hpp"

#include <algorithm>

#include "behave/oi/packets.hpp"

namespace behave::oi {

void QueryReply::expect(std::span<const std::uint8_t> ids) {
  ids_.assign(ids.begin(), ids.end());
  sizes_.clear();
  data_size_ = 0;
  fits_ = true;
  for (auto id : ids) {
    const auto size = data_size(id);
    if (!size) fits_ = false;
    sizes_.push_back(size.value_or(0));
    data_size_ += size.value_or(0);
  }
  fits_ = fits_ && data_size_ > 0 && data_size_ + ids_.size() <= payload_.size();
  awaiting_ = false;
  have_ = 0;
}

bool QueryReply::await() {
  have_ = 0;
  awaiting_ = fits_;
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
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    payload_[at++] = ids_[i];
    std::copy_n(data_.begin() + static_cast<long>(from), sizes_[i],
                payload_.begin() + static_cast<long>(at));
    at += sizes_[i];
    from += sizes_[i];
  }
  return {payload_.data(), at};
}

}  // namespace behave::oi
