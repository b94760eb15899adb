#pragma once
// A histogram of durations with geometric buckets (each 25% wider than the last, from 1 µs),
// so quantiles are good to about 12% at any scale; cheap and allocation-free for the
// control thread.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace behave::core {

class Histogram {
 public:
  static constexpr std::size_t bucket_count = 72;  // up to 1.25^71 µs ≈ 7.6 s
  static constexpr double growth = 1.25;

  // Upper bound of bucket i in microseconds.
  static double bucket_bound_us(std::size_t i) { return std::pow(growth, static_cast<double>(i)); }

  void record(std::chrono::nanoseconds value) {
    const double us = static_cast<double>(value.count()) / 1000.0;
    std::size_t i = 0;
    if (us > 1.0) {
      i = static_cast<std::size_t>(std::ceil(std::log(us) / std::log(growth)));
      if (i >= bucket_count) i = bucket_count - 1;
    }
    ++counts_[i];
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
  // The q-quantile (0..1), as its bucket's upper bound in microseconds (never above max).
  double quantile_us(double q) const {
    if (count_ == 0) return 0.0;
    const auto target = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < counts_.size(); ++i) {
      seen += counts_[i];
      if (seen > target)
        return std::min(bucket_bound_us(i), static_cast<double>(max_.count()) / 1000.0);
    }
    return static_cast<double>(max_.count()) / 1000.0;
  }

 private:
  std::array<std::uint64_t, bucket_count> counts_{};
  std::uint64_t count_ = 0;
  std::chrono::nanoseconds sum_{0};
  std::chrono::nanoseconds max_{0};
};

}  // namespace behave::core
