#pragma once
// A fixed-bucket histogram of durations, cheap enough for the control thread.
#include <array>
#include <chrono>
#include <cstdint>

namespace behave::core {

class Histogram {
 public:
  // Upper bounds of the buckets in microseconds; the last bucket is everything above.
  static constexpr std::array<std::int64_t, 12> bounds_us{10,   25,   50,   100,   250,   500,
                                                          1000, 2000, 5000, 10000, 15000, 30000};

  void record(std::chrono::nanoseconds value) {
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(value).count();
    std::size_t i = 0;
    while (i < bounds_us.size() && us >= bounds_us[i])
      ++i;
    ++counts_[i];
    ++count_;
    sum_ += value;
    if (value > max_) max_ = value;
  }
  const std::array<std::uint64_t, bounds_us.size() + 1>& counts() const { return counts_; }
  std::uint64_t count() const { return count_; }
  std::chrono::nanoseconds max() const { return max_; }
  std::chrono::nanoseconds mean() const {
    return count_ == 0 ? std::chrono::nanoseconds(0) : sum_ / static_cast<std::int64_t>(count_);
  }
  // The upper bound of the bucket holding the q-quantile (0..1), in microseconds.
  std::int64_t quantile_bound_us(double q) const {
    const auto target = static_cast<std::uint64_t>(q * static_cast<double>(count_));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < counts_.size(); ++i) {
      seen += counts_[i];
      if (seen > target) return i < bounds_us.size() ? bounds_us[i] : max_.count() / 1000;
    }
    return 0;
  }

 private:
  std::array<std::uint64_t, bounds_us.size() + 1> counts_{};
  std::uint64_t count_ = 0;
  std::chrono::nanoseconds sum_{0};
  std::chrono::nanoseconds max_{0};
};

}  // namespace behave::core
