// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Where the robot has been, in odometry coordinates: a coarse grid of how often the path
// passed through each cell. Wall following reads it to tell a loop (the same cells again
// and again, round an island or between a cliff and the furniture) from new ground, and to
// leave a wall towards the side it has seen least. Fixed size and allocation-free, as the
// control thread needs: the grid wraps every 64 cells (25.6 m at the default cell), and the
// counts halve every `halve_every` samples so that hours of running keep it telling.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "grid_cell.hpp"

namespace behave::plugins {

class VisitMap {
 public:
  static constexpr std::size_t side_cells = 64;
  static constexpr std::size_t recent_samples = 16;

  explicit VisitMap(double cell_mm = 400.0, std::size_t halve_every = 1024)
      : cell_mm_(cell_mm), halve_every_(halve_every) {}

  // The path sampled every cell_mm of straight-line travel (spinning on the spot adds
  // nothing, nor does jitter across a cell's edge); each sample counts once in its cell.
  void visit(double x_mm, double y_mm) {
    if (sampled_ && std::hypot(x_mm - last_x_mm_, y_mm - last_y_mm_) < cell_mm_) return;
    sampled_ = true;
    last_x_mm_ = x_mm;
    last_y_mm_ = y_mm;
    auto& count = counts_[index(x_mm, y_mm)];
    recent_[samples_ % recent_samples] = count > 0;
    ++samples_;
    count = static_cast<std::uint8_t>(std::min(255, count + 1));
    if (samples_ % halve_every_ == 0)
      for (auto& c : counts_)
        c = static_cast<std::uint8_t>(c / 2);
  }

  int visits(double x_mm, double y_mm) const { return counts_[index(x_mm, y_mm)]; }

  // Of the last recent_samples samples, the share that fell in cells already visited; 0
  // until there are that many.
  double revisit_share() const {
    if (samples_ < recent_samples) return 0.0;
    return static_cast<double>(std::count(recent_.begin(), recent_.end(), true)) /
           static_cast<double>(recent_samples);
  }

  // Visits along a ray from (x, y) at `heading_rad`, a cell at a time for `reach_mm`: how
  // well known the ground that way is.
  int known_along(double x_mm, double y_mm, double heading_rad, double reach_mm) const {
    int sum = 0;
    for (double d = cell_mm_; d <= reach_mm; d += cell_mm_)
      sum += visits(x_mm + d * std::cos(heading_rad), y_mm + d * std::sin(heading_rad));
    return sum;
  }

  std::size_t samples() const { return samples_; }

 private:
  std::size_t index(double x_mm, double y_mm) const {
    return wrapped_cell(y_mm, cell_mm_, side_cells) * side_cells +
           wrapped_cell(x_mm, cell_mm_, side_cells);
  }

  double cell_mm_;
  std::size_t halve_every_;
  std::array<std::uint8_t, side_cells * side_cells> counts_{};
  std::array<bool, recent_samples> recent_{};
  std::size_t samples_ = 0;
  bool sampled_ = false;
  double last_x_mm_ = 0.0, last_y_mm_ = 0.0;
};

}  // namespace behave::plugins
