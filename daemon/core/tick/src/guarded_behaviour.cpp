// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/guarded_behaviour.hpp"

#include <cmath>
#include <cstdio>
#include <exception>

namespace behave::core {

GuardedBehaviour::GuardedBehaviour(std::string name, LoadedPlugin plugin, GuardPolicy policy,
                                   bool enabled, bool preempts_manual)
    : name_(std::move(name)),
      plugin_(std::move(plugin)),
      policy_(policy),
      enabled_(enabled),
      preempts_manual_(preempts_manual) {}

Status GuardedBehaviour::configure(const Params& params) {
  Status status;
  try {
    status = plugin_.behaviour().configure(params);
  } catch (const std::exception& e) {
    return Error{"behaviour '" + name_ + "': configure in " + plugin_.path() +
                 " threw: " + e.what()};
  } catch (...) {
    return Error{"behaviour '" + name_ + "': configure in " + plugin_.path() +
                 " threw a non-exception"};
  }
  if (!status) return Error{"behaviour '" + name_ + "': " + status.error()};
  if (!params.errors().empty()) {
    return Error{"behaviour '" + name_ + "': params." + params.errors().front()};
  }
  const auto unread = params.unread_keys();
  if (!unread.empty()) {
    const auto where = params.where(unread.front());
    return Error{(where.empty() ? "" : where + ": ") + "behaviour '" + name_ + "': params." +
                 unread.front() + ": unknown parameter"};
  }
  return status;
}

// Copies the reason into a fixed buffer: quarantine must not allocate or throw.
void GuardedBehaviour::strike(std::string_view why) {
  ++strikes_;
  if (strikes_ < policy_.strikes_to_quarantine || quarantined_) return;
  quarantined_ = true;
  std::snprintf(reason_.data(), reason_.size(), "%.*s (%d times)", static_cast<int>(why.size()),
                why.data(), strikes_);
  deactivate();
}

bool GuardedBehaviour::within_memory_budgets(std::int64_t kept_bytes) {
  stats_.held_bytes += kept_bytes;
  if (policy_.memory_budget_bytes > 0 && stats_.held_bytes > policy_.memory_budget_bytes) {
    strikes_ = policy_.strikes_to_quarantine - 1;  // a leak this size quarantines at once
    strike("it holds more memory than its budget (a leak?)");
    return false;
  }
  if (policy_.step_memory_budget_bytes > 0 && kept_bytes > policy_.step_memory_budget_bytes) {
    strike("step kept more memory than its per-step budget");
    return !quarantined_;
  }
  return true;
}

bool GuardedBehaviour::valid(const Proposal& p) const {
  const double limit = policy_.max_wheel_speed_mm_s;
  return p.drive.is_finite() && std::abs(p.drive.left_mm_s) <= limit &&
         std::abs(p.drive.right_mm_s) <= limit;
}

std::optional<Proposal> GuardedBehaviour::step(const Context& context, NowFn now, NowFn wall,
                                               HeldBytesFn held) {
  auto clocks = TickClocks::start(now, wall);
  return step(context, clocks, held);
}

std::optional<Proposal> GuardedBehaviour::step(const Context& context, TickClocks& clocks,
                                               HeldBytesFn held) {
  last_proposal_.reset();
  if (!enabled_ || quarantined_) return std::nullopt;
  const std::int64_t held_before = held ? held() : 0;
  std::optional<Proposal> proposal;
  bool threw = false;
  try {
    proposal = plugin_.behaviour().step(context);
  } catch (...) {
    threw = true;
  }
  const auto cpu_now = clocks.cpu();
  const auto wall_now = clocks.wall ? clocks.wall() : std::chrono::nanoseconds(0);
  const auto took = cpu_now - clocks.cpu_mark;
  const auto wall_took = wall_now - clocks.wall_mark;
  clocks.cpu_mark = cpu_now;
  clocks.wall_mark = wall_now;
  const std::int64_t kept_bytes = held ? held() - held_before : 0;
  ++stats_.steps;
  stats_.last = took;
  stats_.total += took;
  if (took > stats_.max) stats_.max = took;
  if (threw) {
    strike("step threw an exception");
    return std::nullopt;
  }
  if (!within_memory_budgets(kept_bytes)) return std::nullopt;
  // A late answer is still used (the tick is not lost), but it counts against the plugin.
  if (policy_.step_budget.count() > 0 && took > policy_.step_budget) {
    strike("step exceeded its time budget");
    if (quarantined_) return std::nullopt;
  }
  if (policy_.wall_budget.count() > 0 && wall_took > policy_.wall_budget) {
    if (++wall_overruns_ >= policy_.strikes_to_quarantine) {
      strikes_ = policy_.strikes_to_quarantine - 1;  // this one quarantines
      strike("step exceeded its wall-time budget (it sleeps or blocks)");
      return std::nullopt;
    }
  } else {
    wall_overruns_ = 0;
  }
  if (proposal && !valid(*proposal)) {
    strike("step proposed a non-finite or out-of-range drive");
    return std::nullopt;
  }
  if (proposal) ++stats_.proposals;
  last_proposal_ = proposal;
  return proposal;
}

void GuardedBehaviour::set_won(bool won) {
  won_last_tick_ = won;
  if (won) ++stats_.wins;
}

void GuardedBehaviour::activate() {
  if (active_ || !enabled_ || quarantined_) return;
  active_ = true;
  try {
    plugin_.behaviour().on_activate();
  } catch (...) {
    strike("on_activate threw an exception");
  }
}

void GuardedBehaviour::deactivate() {
  if (!active_) return;
  active_ = false;
  won_last_tick_ = false;
  last_proposal_.reset();  // back in the set, it starts as if new: not preempted
  try {
    plugin_.behaviour().on_deactivate();
  } catch (...) {
    // Leaving the set anyway; nothing else to undo.
  }
}

void GuardedBehaviour::quarantine(std::string_view reason) {
  quarantined_ = true;
  std::snprintf(reason_.data(), reason_.size(), "%.*s", static_cast<int>(reason.size()),
                reason.data());
  deactivate();
}

void GuardedBehaviour::set_enabled(bool enabled) {
  if (enabled && quarantined_) {
    quarantined_ = false;
    strikes_ = 0;
    wall_overruns_ = 0;
    reason_[0] = '\0';
    if (enabled_) activate();
  }
  if (enabled == enabled_) return;
  if (!enabled) deactivate();
  enabled_ = enabled;
  if (enabled) activate();
}

}  // namespace behave::core
