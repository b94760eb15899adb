// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Where the walls the robot has followed are, in odometry coordinates: a fine grid marked
// beside the robot while it holds a wall. Leaving a wall, the follower reads how far it
// could drive each way before one of them. The visit map alone cannot tell: ground beyond a
// room's wall was never visited, so a ray through the wall looked like the best way out,
// and in a pocket between a wall and a sofa the robot left its wall for the wall it had
// come down, and went round the pocket for minutes. Fixed size and allocation-free: the grid
// wraps every 256 cells (25.6 m at the default cell), and marks halve every `halve_every`
// so that odometry's drift over hours does not leave old walls where there are none.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "grid_cell.hpp"

namespace behave::plugins {

class WallMarks {
 public:
  static constexpr std::size_t side_cells = 256;

  explicit WallMarks(double cell_mm = 100.0, std::size_t halve_every = 4096)
      : cell_mm_(cell_mm), halve_every_(halve_every) {}

  // A wall at (x, y), marked once per cell of the robot's travel along it.
  void mark(double x_mm, double y_mm) {
    if (marked_ && std::hypot(x_mm - last_x_mm_, y_mm - last_y_mm_) < cell_mm_) return;
    marked_ = true;
    last_x_mm_ = x_mm;
    last_y_mm_ = y_mm;
    auto& count = counts_[index(x_mm, y_mm)];
    count = static_cast<std::uint8_t>(std::min(255, count + 1));
    if (++marks_ % halve_every_ == 0)
      for (auto& c : counts_)
        c = static_cast<std::uint8_t>(c / 2);
  }

  bool wall_at(double x_mm, double y_mm) const { return counts_[index(x_mm, y_mm)] > 0; }

  // How far from (x, y) at `heading_rad` before a marked wall, up to `reach_mm`; the
  // first `from_mm` are not looked at (the wall being left is beside the robot).
  double free_mm(double x_mm, double y_mm, double heading_rad, double reach_mm,
                 double from_mm) const {
    const double c = std::cos(heading_rad), s = std::sin(heading_rad);
    for (double d = from_mm; d <= reach_mm; d += cell_mm_ / 2.0)
      if (wall_at(x_mm + d * c, y_mm + d * s)) return d;
    return reach_mm;
  }

  std::size_t marks() const { return marks_; }

 private:
  std::size_t index(double x_mm, double y_mm) const {
    return wrapped_cell(y_mm, cell_mm_, side_cells) * side_cells +
           wrapped_cell(x_mm, cell_mm_, side_cells);
  }

  double cell_mm_;
  std::size_t halve_every_;
  std::array<std::uint8_t, side_cells * side_cells> counts_{};
  std::size_t marks_ = 0;
  bool marked_ = false;
  double last_x_mm_ = 0.0, last_y_mm_ = 0.0;
};

}  // namespace behave::plugins
