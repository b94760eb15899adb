// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// What the robot is told to do with its wheels, as the two wheel velocities.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "behave/geometry.hpp"

namespace behave {

// Drive (137) radii with special meanings (create2-oi.md §3).
inline constexpr int radius_straight_mm = 32767;       // 0x7FFF
inline constexpr int radius_straight_alt_mm = -32768;  // 0x8000
inline constexpr int radius_spin_cw_mm = -1;           // 0xFFFF
inline constexpr int radius_spin_ccw_mm = 1;           // 0x0001
inline constexpr int max_radius_mm = 2000;

constexpr bool is_special_radius(int radius_mm) {
  return radius_mm == radius_straight_mm || radius_mm == radius_straight_alt_mm ||
         radius_mm == radius_spin_cw_mm || radius_mm == radius_spin_ccw_mm;
}

// The robot's own clamping of a Drive radius: ±2000 mm unless special.
constexpr int clamp_radius_mm(int radius_mm) {
  return is_special_radius(radius_mm) ? radius_mm
                                      : std::clamp(radius_mm, -max_radius_mm, max_radius_mm);
}

struct DriveCommand {
  double left_mm_s = 0.0;
  double right_mm_s = 0.0;

  static constexpr DriveCommand stop() { return {}; }
  static constexpr DriveCommand straight(double velocity_mm_s) {
    return {velocity_mm_s, velocity_mm_s};
  }
  // In place at ±wheel speed: positive turns counter-clockwise (right wheel forward).
  static constexpr DriveCommand spin(double wheel_speed_mm_s) {
    return {-wheel_speed_mm_s, wheel_speed_mm_s};
  }

  // Drive (137) semantics: velocity is the mean of the wheels, radius from the turn centre
  // to the robot's centre, positive = left. v_L = v(R - b/2)/R, v_R = v(R + b/2)/R.
  static constexpr DriveCommand from_velocity_radius(double velocity_mm_s, int radius_mm) {
    const double v =
        std::clamp(velocity_mm_s, -create2::max_wheel_speed_mm_s, create2::max_wheel_speed_mm_s);
    const int radius = clamp_radius_mm(radius_mm);
    if (radius == radius_straight_mm || radius == radius_straight_alt_mm) return straight(v);
    if (radius == radius_spin_ccw_mm) return spin(v);
    if (radius == radius_spin_cw_mm) return spin(-v);
    const double r = radius;
    const double half_b = create2::wheelbase_mm / 2.0;
    return {v * (r - half_b) / r, v * (r + half_b) / r};
  }

  constexpr double forward_mm_s() const { return (left_mm_s + right_mm_s) / 2.0; }
  // Counter-clockwise positive.
  constexpr double turn_rate_rad_s() const {
    return (right_mm_s - left_mm_s) / create2::wheelbase_mm;
  }
  constexpr bool is_stop() const { return left_mm_s == 0.0 && right_mm_s == 0.0; }
  bool is_finite() const { return std::isfinite(left_mm_s) && std::isfinite(right_mm_s); }

  // Both wheels within ±limit; a non-finite command becomes a stop.
  DriveCommand clamped(double limit_mm_s) const {
    if (!is_finite()) return stop();
    return {std::clamp(left_mm_s, -limit_mm_s, limit_mm_s),
            std::clamp(right_mm_s, -limit_mm_s, limit_mm_s)};
  }

  constexpr bool operator==(const DriveCommand&) const = default;
};

}  // namespace behave
