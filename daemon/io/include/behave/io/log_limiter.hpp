// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// One log line per key (a peer's uid) per interval, with how many were held back: a local
// peer that floods refused requests must not flood the journal.
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>

namespace behave::io {

class LogLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  explicit LogLimiter(std::chrono::nanoseconds interval) : interval_(interval) {}

  // nullopt: hold this one back. Otherwise log it, with the number held back since the
  // last line for the key.
  std::optional<std::uint64_t> allow(unsigned key, Clock::time_point now) {
    auto [it, fresh] = entries_.try_emplace(key);
    Entry& e = it->second;
    if (!fresh && now - e.last < interval_) {
      ++e.held_back;
      return std::nullopt;
    }
    const auto held = e.held_back;
    e = {now, 0};
    if (entries_.size() > max_keys) entries_.clear();  // bounded, whoever connects
    return held;
  }

 private:
  struct Entry {
    Clock::time_point last{};
    std::uint64_t held_back = 0;
  };
  static constexpr std::size_t max_keys = 1024;
  std::chrono::nanoseconds interval_;
  std::map<unsigned, Entry> entries_;
};

}  // namespace behave::io
