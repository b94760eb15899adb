// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The doorways wall following has gone straight through, in odometry coordinates: the last
// `capacity` of them. One met within `known_mm` of another is the same doorway, from either
// side: the points a jamb is rounded to on its two sides lie a door's width less twice the
// rounding radius apart, and odometry drifts. Fixed size, allocation-free.
#include <array>
#include <cmath>
#include <cstddef>

namespace behave::plugins {

class Doorways {
 public:
  static constexpr std::size_t capacity = 16;

  explicit Doorways(double known_mm = 600.0) : known_mm_(known_mm) {}
  void set_known_mm(double known_mm) { known_mm_ = known_mm; }

  // True, and the doorway remembered, if none known lies within known_mm of (x, y).
  // A position that is not finite is never new: nothing is remembered of it.
  bool first_time_at(double x_mm, double y_mm) {
    if (!std::isfinite(x_mm) || !std::isfinite(y_mm)) return false;
    for (std::size_t i = 0; i < count_; ++i)
      if (std::hypot(points_[i].x_mm - x_mm, points_[i].y_mm - y_mm) < known_mm_) return false;
    points_[next_] = {x_mm, y_mm};
    next_ = (next_ + 1) % capacity;
    if (count_ < capacity) ++count_;
    return true;
  }
  std::size_t size() const { return count_; }

 private:
  struct Point {
    double x_mm = 0.0, y_mm = 0.0;
  };
  double known_mm_;
  std::array<Point, capacity> points_{};
  std::size_t count_ = 0, next_ = 0;
};

}  // namespace behave::plugins
