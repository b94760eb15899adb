// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The path the robot came by, in odometry coordinates: a point every `spacing_mm` driven,
// the last `capacity` of them. Obstacle avoidance retraces it out of a pocket or a wedge it
// is pinned in: the way in is a way out. Fixed size, allocation-free.
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

namespace behave::plugins {

struct TrailPoint {
  double x_mm = 0.0, y_mm = 0.0;
};

class Trail {
 public:
  static constexpr std::size_t capacity = 96;

  explicit Trail(double spacing_mm = 100.0) : spacing_mm_(spacing_mm) {}

  void add(double x_mm, double y_mm) {
    if (count_ > 0) {
      const auto& last = at(0);
      if (std::hypot(x_mm - last.x_mm, y_mm - last.y_mm) < spacing_mm_) return;
    }
    points_[next_] = {x_mm, y_mm};
    next_ = (next_ + 1) % capacity;
    if (count_ < capacity) ++count_;
  }
  void clear() { count_ = next_ = 0; }
  std::size_t size() const { return count_; }

  // The point `back` places before the newest (0: the newest).
  const TrailPoint& at(std::size_t back) const {
    return points_[(next_ + capacity - 1 - back) % capacity];
  }

  // How many places back the path first lies at least `reach_mm` in a straight line from
  // (x, y): where a retrace out of a pocket ends. None if the whole trail is closer.
  std::optional<std::size_t> first_beyond(double x_mm, double y_mm, double reach_mm) const {
    for (std::size_t i = 0; i < count_; ++i) {
      const auto& p = at(i);
      if (std::hypot(p.x_mm - x_mm, p.y_mm - y_mm) >= reach_mm) return i;
    }
    return std::nullopt;
  }

 private:
  double spacing_mm_;
  std::array<TrailPoint, capacity> points_{};
  std::size_t count_ = 0, next_ = 0;
};

}  // namespace behave::plugins
