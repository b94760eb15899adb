// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Any text as behaved's config: no crash, every refusal names the file and says why, and an
// accepted config holds only finite, bounded values (nan passes no check).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "require.hpp"

#include "behave/core/config.hpp"

namespace {

using behave::fuzz::require;

void check_accepted(const behave::core::Config& c) {
  for (const double v :
       {c.stream_timeout_ms, c.reconnect_max_s, c.keep_awake_s, c.period_ms, c.align_after_ms,
        c.frame_grace_ms, c.stale_after_ms, c.max_wheel_speed_mm_s, c.manual_timeout_ms,
        c.stuck_limit_ms, c.cliff_hold_ms, c.bump_creep_mm_s, c.undock_speed_mm_s, c.undock_time_s,
        c.idle_timeout_s})
    require(std::isfinite(v) && v >= 0);
  require(c.period_ms > 0 && c.max_wheel_speed_mm_s <= 500);
  require(c.stream_retries >= 0 && c.quarantine_after >= 1 && c.evidence_frames >= 1);
  require(c.max_clients >= 1 && c.realtime_priority >= 0 && c.realtime_priority <= 98);
  require(c.socket_mode.size() <= 4);
  for (const auto& b : c.behaviours) {
    require(!b.name.empty());
    require(std::isfinite(b.step_budget_ms) && std::isfinite(b.wall_budget_ms));
    require(b.step_memory_budget_kib >= 0 && b.memory_budget_mib >= 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = behave::core::parse_config(text, "fuzz.toml");
  if (!parsed) {
    require(parsed.error().starts_with("fuzz.toml"));
    require(parsed.error().size() > std::string_view("fuzz.toml").size() + 2);
    return 0;
  }
  check_accepted(*parsed);
  return 0;
}
