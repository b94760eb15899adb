// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Unit-testing a plugin without the daemon or a robot: a fake clock, scripted sensor frames,
// and a rig that makes the behaviour from the plugin's own descriptor and steps it the way
// behaved's controller does (the context's time, period, won_last_tick, preempted and a
// seeded rng; unread params refused). It uses no test framework: call it from GoogleTest,
// Catch2 or plain asserts. Compile the plugin's source into the test and pass
// behave_plugin_descriptor():
//
//   behave::testing::PluginRig rig(behave_plugin_descriptor());
//   assert(rig.configure({{"speed_mm_s", 200.0}}));
//   behave::testing::ScriptedFrames frames;
//   frames.hold(behave::SensorFrame{}, 10).then([](auto& f) { f.bump_left = true; }, 5);
//   for (const auto& proposal : rig.run(frames)) ...
#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "behave/plugin.hpp"

// Defined by BEHAVE_PLUGIN in the plugin source compiled into the test (one plugin per test
// executable: each defines this function).
extern "C" const ::behave::PluginDescriptor* behave_plugin_descriptor();

namespace behave::testing {

// Time only moves when the test says so.
class FakeClock {
 public:
  explicit FakeClock(TimePoint start = TimePoint{std::chrono::seconds(100)}) : now_(start) {}
  TimePoint now() const { return now_; }
  void advance(std::chrono::nanoseconds by) { now_ += by; }

 private:
  TimePoint now_;
};

// A run's frames, one per tick: each frame is held for a number of ticks, and `then` edits
// the last one, so a script reads as what changes ("the left bumper presses for 5 ticks").
class ScriptedFrames {
 public:
  ScriptedFrames& hold(const SensorFrame& frame, int ticks = 1) {
    for (int i = 0; i < ticks; ++i)
      frames_.push_back(frame);
    return *this;
  }
  template <class Edit>
  ScriptedFrames& then(Edit edit, int ticks = 1) {
    SensorFrame next = frames_.empty() ? SensorFrame{} : frames_.back();
    edit(next);
    return hold(next, ticks);
  }
  std::size_t ticks() const { return frames_.size(); }
  const SensorFrame& operator[](std::size_t tick) const { return frames_.at(tick); }
  auto begin() const { return frames_.begin(); }
  auto end() const { return frames_.end(); }

 private:
  std::vector<SensorFrame> frames_;
};

// The behaviour of one plugin, made from its descriptor, with nothing above it: when it
// proposes it wins, unless the test preempts it, as a higher behaviour would.
class PluginRig {
 public:
  using Param = std::pair<std::string, Params::Value>;

  explicit PluginRig(const PluginDescriptor* plugin, std::uint64_t seed = 1,
                     std::chrono::nanoseconds period = std::chrono::milliseconds(15))
      : plugin_(plugin), behaviour_(plugin->create()), rng_(seed), period_(period) {}
  ~PluginRig() {
    if (active_) behaviour_->on_deactivate();
    plugin_->destroy(behaviour_);
  }
  PluginRig(const PluginRig&) = delete;
  PluginRig& operator=(const PluginRig&) = delete;

  // As behaved configures it: its status, then a param of the wrong type, then one it never
  // read is an error. On success the behaviour joins the running set (on_activate).
  Status configure(std::initializer_list<Param> params = {}) {
    Params p;
    for (const auto& [key, value] : params)
      p.set(key, value, "params." + key);
    auto status = behaviour_->configure(p);
    if (status && !p.errors().empty()) status = Error{"params." + p.errors().front()};
    if (status && !p.unread_keys().empty())
      status = Error{"params." + p.unread_keys().front() + ": unknown parameter"};
    if (status && !active_) {
      behaviour_->on_activate();
      active_ = true;
    }
    return status;
  }

  // One tick: the frame is stamped with the clock's time, as if it had just arrived; the
  // clock then moves on by the period.
  std::optional<Proposal> step(SensorFrame frame) {
    frame.stamp = clock_.now();
    const bool proposed = last_.has_value();
    const bool won = proposed && !preempt_next_;
    const Context context{frame, clock_.now(), period_, won, rng_, proposed && !won};
    preempt_next_ = false;
    last_ = behaviour_->step(context);
    clock_.advance(period_);
    return last_;
  }
  // Every tick of a script, in order.
  std::vector<std::optional<Proposal>> run(const ScriptedFrames& frames) {
    std::vector<std::optional<Proposal>> out;
    out.reserve(frames.ticks());
    for (const auto& frame : frames)
      out.push_back(step(frame));
    return out;
  }
  // The next step is told its last proposal lost to a higher behaviour.
  void preempt_next() { preempt_next_ = true; }
  // The behaviour leaves the running set (disable, reload) and, with `rejoin`, comes back.
  void deactivate(bool rejoin = false) {
    if (active_) behaviour_->on_deactivate();
    active_ = false;
    last_.reset();
    if (rejoin) {
      behaviour_->on_activate();
      active_ = true;
    }
  }

  FakeClock& clock() { return clock_; }
  Behaviour& behaviour() { return *behaviour_; }
  const PluginDescriptor& descriptor() const { return *plugin_; }

 private:
  const PluginDescriptor* plugin_;
  Behaviour* behaviour_;
  FakeClock clock_;
  std::mt19937_64 rng_;
  std::chrono::nanoseconds period_;
  std::optional<Proposal> last_;
  bool preempt_next_ = false;
  bool active_ = false;
};

}  // namespace behave::testing
