// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The heading along the path, sampled every `spacing_mm` driven (either way): wall
// following reads it to know it has gone right round something. With the wall on its
// right, a robot that follows a room's walls turns left a full turn per lap, one that
// circles an island (a sofa, a partition, a table and its chairs) turns right a full turn;
// that holds whatever the odometry's position has drifted to, which a map of places does
// not. Fixed size, allocation-free.
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace behave::plugins {

class TurnHistory {
 public:
  static constexpr std::size_t capacity = 128;

  explicit TurnHistory(double spacing_mm = 200.0) : spacing_mm_(spacing_mm) {}

  // `driven_mm` only grows (distance either way); `heading_rad` is unwrapped.
  void update(double driven_mm, double heading_rad) {
    if (count_ > 0 && driven_mm - last_mm_ < spacing_mm_) return;
    last_mm_ = driven_mm;
    samples_[next_] = {driven_mm, heading_rad};
    next_ = (next_ + 1) % capacity;
    if (count_ < capacity) ++count_;
  }
  void clear() { count_ = next_ = 0; }

  // Whether, within the last `within_mm` driven, the heading turned `sign`'s way (CCW
  // positive) by at least `turns` full turns from some sample to now.
  bool turned(double sign, double turns, double within_mm, double driven_mm,
              double heading_rad) const {
    for (std::size_t i = 0; i < count_; ++i) {
      const auto& s = samples_[(next_ + capacity - 1 - i) % capacity];
      if (driven_mm - s.driven_mm > within_mm) break;
      if (sign * (heading_rad - s.heading_rad) >= turns * 2.0 * std::numbers::pi) return true;
    }
    return false;
  }

 private:
  struct Sample {
    double driven_mm = 0.0, heading_rad = 0.0;
  };
  double spacing_mm_;
  std::array<Sample, capacity> samples_{};
  std::size_t count_ = 0, next_ = 0;
  double last_mm_ = 0.0;
};

}  // namespace behave::plugins
