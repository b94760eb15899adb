#pragma once
// Three behaviours through the real loader, standing in for the shipped set in the loop
// benchmarks: the scripted test plugin proposing never / on bump / always.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "behave/core/guarded_behaviour.hpp"
#include "behave/core/plugin_loader.hpp"

namespace behave::bench {

inline core::GuardedBehaviour scripted(const std::string& name, const std::string& propose) {
  auto plugin = core::load_plugin(std::string(BEHAVE_TEST_PLUGIN_DIR) + "/test_scripted.so", "");
  if (!plugin) {
    std::fprintf(stderr, "%s\n", plugin.error().c_str());
    std::exit(1);
  }
  core::GuardPolicy no_budget;  // a busy machine must not quarantine anything mid-run
  no_budget.step_budget = std::chrono::nanoseconds(0);
  core::GuardedBehaviour b(name, std::move(*plugin), no_budget, true, false);
  Params p;
  p.set("propose", propose);
  if (!b.configure(p)) std::exit(1);
  return b;
}

inline std::vector<core::GuardedBehaviour> three_behaviours() {
  std::vector<core::GuardedBehaviour> v;
  v.push_back(scripted("docking", "never"));
  v.push_back(scripted("obstacle_avoidance", "on_bump"));
  v.push_back(scripted("wall_following", "always"));
  return v;
}

inline std::chrono::nanoseconds steady_now() {
  return Clock::now().time_since_epoch();
}

}  // namespace behave::bench
