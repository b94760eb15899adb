// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A histogram of durations with log-linear buckets (HDR-style): 32 equal sub-buckets in
// every power of two of nanoseconds, so a bucket is at most 1/32 of its value wide and a
// quantile, reported at its bucket's middle, is within 1.6% of the truth at any scale from
// 32 ns to 17 s. Fixed size and allocation-free, for the control thread.
#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cstdint>

namespace behave::core {

class Histogram {
 public:
  static constexpr unsigned sub_bits = 5;
  static constexpr std::uint64_t sub_count = 1U << sub_bits;  // buckets per power of two
  static constexpr unsigned top_power = 33;                   // up to 2^34 ns ≈ 17 s
  static constexpr std::size_t bucket_count = sub_count * (top_power - sub_bits + 2);

  // The bucket that holds `ns`; values past the top land in the last one.
  static std::size_t bucket_of(std::uint64_t ns) {
    if (ns < sub_count) return static_cast<std::size_t>(ns);
    const unsigned power = static_cast<unsigned>(std::bit_width(ns)) - 1;
    if (power > top_power) return bucket_count - 1;
    const std::uint64_t sub = ns >> (power - sub_bits);  // sub_count .. 2 * sub_count - 1
    return static_cast<std::size_t>(sub_count * (power - sub_bits + 1) + (sub - sub_count));
  }
  // The smallest value bucket i holds, in nanoseconds.
  static std::uint64_t bucket_low_ns(std::size_t i) {
    if (i < sub_count) return i;
    const std::uint64_t block = i / sub_count;  // 1 for power sub_bits, 2 for the next ...
    const std::uint64_t sub = sub_count + i % sub_count;
    return sub << (block - 1);
  }
  // Upper bound of bucket i in microseconds (every value in it is below this).
  static double bucket_bound_us(std::size_t i) {
    return static_cast<double>(bucket_low_ns(i + 1)) / 1000.0;
  }

  void record(std::chrono::nanoseconds value) {
    const auto ns = static_cast<std::uint64_t>(std::max<std::int64_t>(value.count(), 0));
    ++counts_[bucket_of(ns)];
    ++count_;
    sum_ += value;
    if (value > max_) max_ = value;
  }
  const std::array<std::uint64_t, bucket_count>& counts() const { return counts_; }
  std::uint64_t count() const { return count_; }
  std::chrono::nanoseconds max() const { return max_; }
  std::chrono::nanoseconds mean() const {
    return count_ == 0 ? std::chrono::nanoseconds(0) : sum_ / static_cast<std::int64_t>(count_);
  }
  // The q-quantile (0..1) in microseconds: the middle of its bucket, never above the max.
  double quantile_us(double q) const {
    if (count_ == 0) return 0.0;
    const auto target = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1));
    const double max_us = static_cast<double>(max_.count()) / 1000.0;
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < counts_.size(); ++i) {
      seen += counts_[i];
      if (seen <= target) continue;
      if (i == bucket_count - 1) return max_us;
      const double low = static_cast<double>(bucket_low_ns(i));
      const double high = static_cast<double>(bucket_low_ns(i + 1));
      return std::min((low + high) / 2000.0, max_us);
    }
    return max_us;
  }

 private:
  std::array<std::uint64_t, bucket_count> counts_{};
  std::uint64_t count_ = 0;
  std::chrono::nanoseconds sum_{0};
  std::chrono::nanoseconds max_{0};
};

}  // namespace behave::core
