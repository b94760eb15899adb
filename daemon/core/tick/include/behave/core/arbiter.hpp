// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Priority arbitration: every enabled behaviour is stepped on every new frame, in priority
// order; the first (highest) proposal wins at once. Losers are told through won_last_tick.
// A tick without a new frame (the control loop's deadline fallback for a late frame)
// arbitrates the behaviours' last proposals again without stepping them: each step sees a
// frame once, as in the lockstep runner, so filters and debounces count each frame once.
#include <atomic>
#include <optional>
#include <span>

#include "behave/core/guarded_behaviour.hpp"

namespace behave::core {

struct Arbitration {
  int winner = -1;  // index into the behaviour list, -1 when nobody proposed
  Proposal proposal;
};

// `eligible(i)` says whether behaviour i may win this tick (all of them in auto; only the
// ones that preempt manual driving in manual). Every enabled one is stepped regardless,
// unless `same_frame` (the frame is the one they were last stepped on).
// `stepping` is set to the index of the behaviour in step, -1 between them: a supervisor on
// another thread reads it to name a behaviour that never returns.
template <class Eligible>
Arbitration arbitrate(std::span<GuardedBehaviour> behaviours, const SensorFrame& frame,
                      TimePoint now, std::chrono::nanoseconds period, std::mt19937_64& rng,
                      NowFn clock, Eligible eligible, std::atomic<int>& stepping,
                      NowFn wall_clock = nullptr, HeldBytesFn held = nullptr,
                      bool same_frame = false) {
  Arbitration result;
  const auto offer = [&](std::size_t i, std::optional<Proposal> proposal) {
    if (proposal && result.winner < 0 && eligible(i)) {
      result.winner = static_cast<int>(i);
      result.proposal = *proposal;
    }
  };
  if (same_frame) {
    // Nothing is stepped, so no clock is read and no behaviour is named in step.
    for (std::size_t i = 0; i < behaviours.size(); ++i)
      offer(i, behaviours[i].repeat_last());
  } else {
    auto clocks = GuardedBehaviour::TickClocks::start(clock, wall_clock);
    for (std::size_t i = 0; i < behaviours.size(); ++i) {
      auto& b = behaviours[i];
      stepping.store(static_cast<int>(i), std::memory_order_relaxed);
      const bool preempted = b.last_proposal().has_value() && !b.won_last_tick();
      offer(i, b.step({frame, now, period, b.won_last_tick(), rng, preempted}, clocks, held));
    }
  }
  stepping.store(-1, std::memory_order_relaxed);
  for (std::size_t i = 0; i < behaviours.size(); ++i) {
    behaviours[i].set_won(static_cast<int>(i) == result.winner);
  }
  return result;
}

}  // namespace behave::core
