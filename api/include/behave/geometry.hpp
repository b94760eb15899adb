// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Create 2 geometry and encoder facts (create2-oi.md §4, §7).
#include <cstdint>
#include <numbers>

namespace behave::create2 {

inline constexpr double wheelbase_mm = 235.0;
inline constexpr double wheel_diameter_mm = 72.0;
inline constexpr double body_diameter_with_bumper_mm = 348.5;
inline constexpr double max_wheel_speed_mm_s = 500.0;
inline constexpr double encoder_counts_per_rev = 508.8;
inline constexpr double mm_per_encoder_count =
    std::numbers::pi * wheel_diameter_mm / encoder_counts_per_rev;

// The encoders are cumulative 16-bit counters that wrap; a delta is taken modulo 2^16.
constexpr std::int16_t encoder_delta(std::uint16_t previous, std::uint16_t current) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(current - previous));
}

// In-place rotation: each wheel at ±v gives ω = 2v / b.
constexpr double spin_rate_rad_s(double wheel_speed_mm_s) {
  return 2.0 * wheel_speed_mm_s / wheelbase_mm;
}

}  // namespace behave::create2
