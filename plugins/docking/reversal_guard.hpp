// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The Create 2's encoders are not quadrature: they count in the commanded direction, not the
// wheel's (docs/create2-oi.md). A wheel told to reverse while still turning counts its
// slowing-down travel the wrong way: a spin reversed at once puts the encoder heading about
// 3° off, and a 300 mm/s drive turned straight into a spin 11°. A bearing sweep lives on
// that heading. So a wheel about to reverse is first held at 1 mm/s its old way until the
// encoders show both wheels (nearly) stopped, then let go: a few ticks at most.
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "behave/behaviour.hpp"

namespace behave::plugins {

class ReversalGuard {
 public:
  // Each step, with the frame (its requested wheel velocities, packets 41 and 42, and the
  // encoder counts): the proposal, or a hold before it reverses a wheel that still turns.
  std::optional<Proposal> apply(std::optional<Proposal> p, const SensorFrame& f) {
    const int left_counts = counts_since(last_left_, f.left_encoder_counts);
    const int right_counts = counts_since(last_right_, f.right_encoder_counts);
    last_left_ = f.left_encoder_counts;
    last_right_ = f.right_encoder_counts;
    const bool known = seen_ && f.present.has(41) && f.present.has(42);
    seen_ = true;
    if (!p || !known) return p;
    const int was_left = f.requested_left_velocity_mm_s,
              was_right = f.requested_right_velocity_mm_s;
    const bool reverses =
        opposite(p->drive.left_mm_s, was_left) || opposite(p->drive.right_mm_s, was_right);
    const bool turning =
        std::abs(left_counts) > still_counts || std::abs(right_counts) > still_counts;
    if (!reverses || !turning) {
      held_ticks_ = 0;
      return p;
    }
    if (held_ticks_ >= max_hold_ticks) return p;  // let go until this reversal is over
    ++held_ticks_;
    return Proposal{DriveCommand{hold_speed(was_left), hold_speed(was_right)}, p->action};
  }

 private:
  static constexpr int still_counts = 1;     // per frame: under 30 mm/s
  static constexpr int max_hold_ticks = 20;  // 0.3 s: a wheel that will not stop is let go
  static int counts_since(std::uint16_t before, std::uint16_t now) {
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(now - before));
  }
  static bool opposite(double wanted_mm_s, int requested_mm_s) {
    return (wanted_mm_s > 0 && requested_mm_s < 0) || (wanted_mm_s < 0 && requested_mm_s > 0);
  }
  static double hold_speed(int requested_mm_s) {
    return requested_mm_s > 0 ? 1.0 : requested_mm_s < 0 ? -1.0 : 0.0;
  }

  std::uint16_t last_left_ = 0, last_right_ = 0;
  bool seen_ = false;
  int held_ticks_ = 0;
};

}  // namespace behave::plugins
