// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Unit conversions the shipped behaviours share.
#include <chrono>
#include <cmath>
#include <numbers>

namespace behave::plugins {

constexpr double radians(double deg) {
  return deg * std::numbers::pi / 180.0;
}

// An angle in (−π, π].
inline double wrap_rad(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

inline std::chrono::nanoseconds seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

// How long an in-place turn through `angle_rad` takes at `omega_rad_s`.
inline std::chrono::nanoseconds turn_time(double angle_rad, double omega_rad_s) {
  return seconds(angle_rad / omega_rad_s);
}

}  // namespace behave::plugins
