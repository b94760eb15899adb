// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// One shipped plugin through the real loader and the host's guard, stepped with scripted
// frames on a fake clock.
#include <gtest/gtest.h>

#include <random>

#include "behave/core/guarded_behaviour.hpp"
#include "support/core_fixtures.hpp"

namespace behave::test {

class PluginRig {
 public:
  explicit PluginRig(const std::string& plugin, const ParamMap& params = {}) {
    auto loaded = core::load_plugin(plugin, BEHAVE_PLUGIN_DIR);
    if (!loaded) {
      ADD_FAILURE() << loaded.error();
      return;
    }
    behaviour_.emplace(plugin, std::move(*loaded), core::GuardPolicy{}, true, false);
    status_ = behaviour_->configure(make_params(params));
    behaviour_->activate();
  }
  const Status& status() const { return status_; }

  // One tick at `now_`; the behaviour is told it won the last tick if it proposed then
  // (unless `preempted`), as the arbiter would when nothing outranks it. A frame with no
  // stamp is stamped as if it had just arrived.
  std::optional<Proposal> step(SensorFrame frame, bool preempted = false) {
    if (frame.stamp == TimePoint{}) frame.stamp = now_;
    const bool won = last_.has_value() && !preempted;
    const Context ctx{frame, now_, period_, won, rng_, last_.has_value() && !won};
    last_ = behaviour_->step(ctx, fake_now);
    now_ += period_;
    return last_;
  }
  // Steps with `frame` until the behaviour stops proposing `action`; returns how long that took.
  std::chrono::nanoseconds run_while(const SensorFrame& frame, std::string_view action,
                                     std::chrono::seconds limit = std::chrono::seconds(30)) {
    const auto started = now_;
    while (now_ - started < limit) {
      const auto p = step(frame);
      if (!p || p->action.view() != action) break;
    }
    return now_ - started;
  }
  // The behaviour leaves the running set and joins it again (a mode change and back).
  void deactivate() {
    behaviour_->deactivate();
    last_.reset();
  }
  void activate() { behaviour_->activate(); }
  TimePoint now() const { return now_; }
  void advance(std::chrono::nanoseconds d) { now_ += d; }
  // Ticks `period` apart from now on (the stream's 15 ms unless told).
  void tick_every(std::chrono::nanoseconds period) { period_ = period; }

 private:
  std::optional<core::GuardedBehaviour> behaviour_;
  Status status_;
  std::mt19937_64 rng_{3};
  TimePoint now_{std::chrono::seconds(100)};
  std::chrono::nanoseconds period_ = std::chrono::milliseconds(15);
  std::optional<Proposal> last_;
};

}  // namespace behave::test
