// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The one safety filter, after arbitration: every proposal of every priority (manual drives
// and the undock back-off too) passes through it, like a collision monitor under a planner.
//   wheel drop: the robot stops;
//   cliff: no forward motion and no turn towards the cliff's side until the cliff has been
//     clear for cliff_hold (all four cliff sensors are at the front); backing off and turning
//     away stay allowed;
//   bump: no wheel forward faster than bump_creep_mm_s while it is pressed. A bump is contact
//     already made: docking must keep pushing onto its contacts (at 60 mm/s), and obstacle
//     avoidance, next in priority, answers bumps; what is forbidden is ramming on at speed.
#include <chrono>
#include <cstdint>
#include <string_view>

#include "behave/drive_command.hpp"
#include "behave/sensor_frame.hpp"

namespace behave::core {

struct SafetyPolicy {
  std::chrono::nanoseconds cliff_hold{std::chrono::milliseconds(500)};
  double bump_creep_mm_s = 100.0;
};

enum class Veto : std::uint8_t { none, wheel_drop, cliff, bump };
inline constexpr std::size_t veto_kinds = 4;

constexpr std::string_view name(Veto veto) {
  switch (veto) {
    case Veto::none:
      return "none";
    case Veto::wheel_drop:
      return "wheel_drop";
    case Veto::cliff:
      return "cliff";
    case Veto::bump:
      return "bump";
  }
  return "?";
}

struct Filtered {
  DriveCommand drive;
  Veto veto = Veto::none;  // what changed the proposal, if anything did
};

class SafetyFilter {
 public:
  explicit SafetyFilter(SafetyPolicy policy = {}) : policy_(policy) {}

  // Notes the frame's hazards (every fresh frame, driven or not) and filters `drive`.
  Filtered apply(const SensorFrame& frame, DriveCommand drive, TimePoint now);

 private:
  SafetyPolicy policy_;
  TimePoint left_cliff_until_{};   // cliff left or front left seen, plus the hold
  TimePoint right_cliff_until_{};  // cliff right or front right
};

}  // namespace behave::core
