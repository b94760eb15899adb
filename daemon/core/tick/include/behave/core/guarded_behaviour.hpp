// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The host's wrapper around every call into a plugin: it times the call, catches what it
// throws, checks its output, and quarantines a behaviour that misbehaves too often.
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "behave/behaviour.hpp"
#include "behave/core/loaded_plugin.hpp"

namespace behave::core {

// Monotonic nanoseconds; the daemon passes the steady clock, tests a fake.
using NowFn = std::chrono::nanoseconds (*)();
// Bytes the calling thread holds on the heap; the daemon passes its allocator hooks' count.
using HeldBytesFn = std::int64_t (*)();

struct GuardPolicy {
  std::chrono::nanoseconds step_budget{std::chrono::milliseconds(2)};  // CPU time; 0 = none
  // Wall time: a step that sleeps or blocks uses no CPU but holds the tick. Counted only
  // when it happens strikes_to_quarantine times in a row, so that a step the scheduler
  // preempted once (without SCHED_FIFO, on a busy machine) is not the plugin's fault.
  std::chrono::nanoseconds wall_budget{std::chrono::milliseconds(10)};  // 0 = none
  int strikes_to_quarantine = 3;
  // Memory a step keeps (allocates and does not free): more than this in one step is a
  // strike; more than memory_budget_bytes held over all its steps quarantines at once.
  // Counted only where a HeldBytesFn is given; 0 = none.
  std::int64_t step_memory_budget_bytes = 64 * 1024;
  std::int64_t memory_budget_bytes = 16 * 1024 * 1024;
  double max_wheel_speed_mm_s = create2::max_wheel_speed_mm_s;
};

struct StepStats {
  std::uint64_t steps = 0;
  std::chrono::nanoseconds last{0};
  std::chrono::nanoseconds max{0};
  std::chrono::nanoseconds total{0};
  std::uint64_t proposals = 0;
  std::uint64_t wins = 0;
  std::int64_t held_bytes = 0;  // kept over all its steps (allocated minus freed)
};

class GuardedBehaviour {
 public:
  GuardedBehaviour(std::string name, LoadedPlugin plugin, GuardPolicy policy, bool enabled,
                   bool preempts_manual);

  // Configures the plugin; a refusal, a throw or an unread/mistyped param is an error.
  Status configure(const Params& params);

  // Steps the plugin: nullopt if it has no opinion, is disabled, quarantined, or failed.
  // `cpu` times the step against step_budget, `wall` (if given) against wall_budget;
  // `held` (if given) measures the memory it keeps against the memory budgets.
  std::optional<Proposal> step(const Context& context, NowFn cpu, NowFn wall = nullptr,
                               HeldBytesFn held = nullptr);

  // The clocks of a tick, read once at each boundary between steps: a step's end is the
  // next one's start, so a tick of N behaviours reads each clock N + 1 times, not 2N (the
  // CPU clock is a real syscall here, about 235 ns). The marks advance with every step.
  struct TickClocks {
    NowFn cpu = nullptr;
    NowFn wall = nullptr;
    std::chrono::nanoseconds cpu_mark{0}, wall_mark{0};
    static TickClocks start(NowFn cpu, NowFn wall) {
      return {cpu, wall, cpu(), wall ? wall() : std::chrono::nanoseconds(0)};
    }
  };
  std::optional<Proposal> step(const Context& context, TickClocks& clocks,
                               HeldBytesFn held = nullptr);

  // Joins or leaves the running set; the plugin's hooks are guarded too. Enabling clears a
  // quarantine: the user has asked for it to run again.
  void set_enabled(bool enabled);
  // Quarantined from outside the tick (a stuck step persisted across a restart).
  void quarantine(std::string_view reason);
  void activate();
  void deactivate();

  void set_won(bool won);
  bool won_last_tick() const { return won_last_tick_; }

  const std::string& name() const { return name_; }
  bool enabled() const { return enabled_; }
  bool preempts_manual() const { return preempts_manual_; }
  bool quarantined() const { return quarantined_; }
  std::string_view quarantine_reason() const { return {reason_.data()}; }
  int strikes() const { return strikes_; }
  const StepStats& stats() const { return stats_; }
  const std::optional<Proposal>& last_proposal() const { return last_proposal_; }
  // A tick with no new frame: the last step's proposal again, without a step (the frame has
  // nothing new to say, and a step would count it twice in its filters and debounces).
  std::optional<Proposal> repeat_last() const {
    return enabled_ && !quarantined_ ? last_proposal_ : std::nullopt;
  }
  LoadedPlugin& plugin() { return plugin_; }
  const LoadedPlugin& plugin() const { return plugin_; }

 private:
  void strike(std::string_view why);
  // What the step kept; false if that quarantined it.
  bool within_memory_budgets(std::int64_t kept_bytes);
  bool valid(const Proposal& proposal) const;

  std::string name_;
  LoadedPlugin plugin_;
  GuardPolicy policy_;
  bool enabled_;
  bool preempts_manual_;
  bool active_ = false;
  bool won_last_tick_ = false;
  bool quarantined_ = false;
  int strikes_ = 0;
  int wall_overruns_ = 0;  // in a row
  std::array<char, 128> reason_{};
  StepStats stats_;
  std::optional<Proposal> last_proposal_;
};

}  // namespace behave::core
