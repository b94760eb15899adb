// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Three behaviours through the real loader, standing in for the shipped set in the loop
// benchmarks: the scripted test plugin proposing never / on bump / always.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "behave/core/guarded_behaviour.hpp"
#include "behave/core/plugin_loader.hpp"

namespace behave::bench {

// `plugin` by name in `dir`, configured with `params`; no step budget, so a busy machine
// cannot quarantine anything mid-run.
inline core::GuardedBehaviour load(const std::string& name, const std::string& plugin,
                                   const std::string& dir, const Params& params) {
  auto loaded = core::load_plugin(plugin, dir);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().c_str());
    std::exit(1);
  }
  core::GuardPolicy no_budget;
  no_budget.step_budget = std::chrono::nanoseconds(0);
  core::GuardedBehaviour b(name, std::move(*loaded), no_budget, true, false);
  if (!b.configure(params)) std::exit(1);
  return b;
}

inline core::GuardedBehaviour scripted(const std::string& name, const std::string& propose) {
  Params p;
  p.set("propose", propose);
  return load(name, "test_scripted", BEHAVE_TEST_PLUGIN_DIR, p);
}

inline std::vector<core::GuardedBehaviour> three_behaviours() {
  std::vector<core::GuardedBehaviour> v;
  v.push_back(scripted("docking", "never"));
  v.push_back(scripted("obstacle_avoidance", "on_bump"));
  v.push_back(scripted("wall_following", "always"));
  return v;
}

#ifdef BEHAVE_PLUGIN_DIR
// The shipped docking, obstacle avoidance and wall following, with their defaults.
inline std::vector<core::GuardedBehaviour> shipped_behaviours() {
  std::vector<core::GuardedBehaviour> v;
  for (const char* name : {"docking", "obstacle_avoidance", "wall_following"}) {
    v.push_back(load(name, name, BEHAVE_PLUGIN_DIR, Params{}));
  }
  return v;
}
#endif

inline std::chrono::nanoseconds steady_now() {
  return Clock::now().time_since_epoch();
}

}  // namespace behave::bench
