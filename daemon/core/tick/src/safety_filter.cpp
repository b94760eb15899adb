// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/safety_filter.hpp"

#include <algorithm>

namespace behave::core {
namespace {

// Turn rates below this (rad/s) are straight: backing off a cliff need not be exact.
constexpr double straight_rad_s = 0.05;

}  // namespace

Filtered SafetyFilter::apply(const SensorFrame& f, DriveCommand drive, TimePoint now) {
  if (f.cliff_left || f.cliff_front_left) left_cliff_until_ = now + policy_.cliff_hold;
  if (f.cliff_right || f.cliff_front_right) right_cliff_until_ = now + policy_.cliff_hold;
  if (drive.is_stop()) return {drive, Veto::none};
  if (f.any_wheel_drop()) return {DriveCommand::stop(), Veto::wheel_drop};
  const bool left = now < left_cliff_until_;
  const bool right = now < right_cliff_until_;
  if (left || right) {
    const double turn = drive.turn_rate_rad_s();  // counter-clockwise (to the left) positive
    const bool towards = drive.forward_mm_s() > 0 || (left && turn > straight_rad_s) ||
                         (right && turn < -straight_rad_s);
    if (towards) return {DriveCommand::stop(), Veto::cliff};
  }
  if (f.any_bump()) {
    const DriveCommand capped{std::min(drive.left_mm_s, policy_.bump_creep_mm_s),
                              std::min(drive.right_mm_s, policy_.bump_creep_mm_s)};
    if (!(capped == drive)) return {capped, Veto::bump};
  }
  return {drive, Veto::none};
}

}  // namespace behave::core
