// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/behaviour_set.hpp"

#include "behave/core/plugin_preflight.hpp"

namespace behave::core {

Result<std::vector<GuardedBehaviour>> build_behaviours(const Config& config,
                                                       const std::string& plugin_dir,
                                                       bool step_budgets, bool preflight) {
  const std::string dir = config.plugin_dir.empty() ? plugin_dir : config.plugin_dir;
  std::vector<GuardedBehaviour> out;
  out.reserve(config.behaviours.size());
  for (const auto& b : config.behaviours) {
    if (preflight) {
      if (auto checked = preflight_plugin(b, dir); !checked)
        return Error{b.where + ": behaviour '" + b.name + "': " + checked.error()};
    }
    auto plugin = load_plugin(b.plugin, dir);
    if (!plugin) return Error{b.where + ": behaviour '" + b.name + "': " + plugin.error()};
    GuardPolicy policy;
    policy.step_budget = step_budgets
                             ? std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::duration<double, std::milli>(b.step_budget_ms))
                             : std::chrono::nanoseconds(0);
    policy.strikes_to_quarantine = config.quarantine_after;
    policy.wall_budget = step_budgets
                             ? std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::duration<double, std::milli>(b.wall_budget_ms))
                             : std::chrono::nanoseconds(0);
    policy.step_memory_budget_bytes = b.step_memory_budget_kib * 1024;
    policy.memory_budget_bytes = b.memory_budget_mib * 1024 * 1024;
    GuardedBehaviour guarded(b.name, std::move(*plugin), policy, b.enabled, b.preempts_manual);
    // A copy: reading a param marks it read, and trials on other threads share `config`.
    const Params params = b.params;
    const auto status = guarded.configure(params);
    if (!status) {
      const bool positioned = status.error().find(config.source) == 0;
      return Error{positioned ? status.error() : b.where + ": " + status.error()};
    }
    out.push_back(std::move(guarded));
  }
  return out;
}

ControllerConfig controller_config(const Config& c, std::uint64_t seed) {
  ControllerConfig out;
  out.modes.drive_mode = c.oi_mode == "full" ? OiMode::full : OiMode::safe;
  out.modes.undock_speed_mm_s = c.undock_speed_mm_s;
  out.modes.undock_time = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(c.undock_time_s));
  out.modes.evidence_frames = c.evidence_frames;
  out.safety.cliff_hold = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double, std::milli>(c.cliff_hold_ms));
  out.safety.bump_creep_mm_s = c.bump_creep_mm_s;
  out.modes.after_undock = parse_start_mode(c.after_undock).value_or(DaemonMode::idle);
  out.start_mode = parse_start_mode(c.start_mode).value_or(DaemonMode::automatic);
  out.max_wheel_speed_mm_s = c.max_wheel_speed_mm_s;
  out.stale_after = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double, std::milli>(c.stale_after_ms));
  out.seed = seed;
  return out;
}

}  // namespace behave::core
