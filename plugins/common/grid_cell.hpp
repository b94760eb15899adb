// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The cell of a wrapping grid that an odometry coordinate falls in, shared by the visit map
// and the wall marks. Odometry that is not finite, or beyond any room (a bad encoder count
// integrated for hours), falls in cell 0: converting it to an integer would be undefined.
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace behave::plugins {

inline std::size_t wrapped_cell(double v_mm, double cell_mm, std::size_t cells) {
  constexpr double beyond_any_room_mm = 1e12;
  if (!std::isfinite(v_mm) || std::abs(v_mm) > beyond_any_room_mm) return 0;
  const auto cell = static_cast<std::int64_t>(std::floor(v_mm / cell_mm));
  const auto n = static_cast<std::int64_t>(cells);
  return static_cast<std::size_t>(((cell % n) + n) % n);
}

}  // namespace behave::plugins
