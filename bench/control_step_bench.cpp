// Controller::step with three behaviours loaded through the real loader (the scripted test
// plugin, configured to propose on bump / never / always), on a steady stream of frames.
#include <benchmark/benchmark.h>

#include "behave/core/controller.hpp"
#include "three_behaviours.hpp"

namespace {

using namespace behave;
using namespace std::chrono_literals;

void BM_ControllerStepThreeBehaviours(benchmark::State& state) {
  core::Controller controller({}, bench::three_behaviours(), bench::steady_now);
  SensorFrame frame;
  frame.oi_mode = OiMode::safe;
  frame.present.bits = ~std::uint64_t{0};
  std::int64_t t = 0;
  for (auto _ : state) {
    frame.stamp = TimePoint(std::chrono::milliseconds(15 * t));
    frame.bump_left = t % 40 < 4;
    benchmark::DoNotOptimize(controller.step(frame, frame.stamp));
    ++t;
  }
}
BENCHMARK(BM_ControllerStepThreeBehaviours);

// The shipped three with their defaults, on frames that exercise wall following.
void BM_ControllerStepShippedBehaviours(benchmark::State& state) {
  std::vector<core::GuardedBehaviour> v;
  for (const char* name : {"docking", "obstacle_avoidance", "wall_following"}) {
    auto plugin = core::load_plugin(name, BEHAVE_PLUGIN_DIR);
    if (!plugin) {
      state.SkipWithError(plugin.error().c_str());
      return;
    }
    core::GuardPolicy no_budget;  // a busy machine must not quarantine anything mid-run
    no_budget.step_budget = std::chrono::nanoseconds(0);
    v.emplace_back(name, std::move(*plugin), no_budget, true, false);
    (void)v.back().configure(Params{});
  }
  core::Controller controller({}, std::move(v), bench::steady_now);
  SensorFrame frame;
  frame.oi_mode = OiMode::safe;
  frame.present.bits = ~std::uint64_t{0};
  std::int64_t t = 0;
  for (auto _ : state) {
    frame.stamp = TimePoint(std::chrono::milliseconds(15 * t));
    frame.light_bump_right_signal = static_cast<std::uint16_t>(500 + (t * 37) % 400);
    frame.bump_left = t % 400 == 0;
    benchmark::DoNotOptimize(controller.step(frame, frame.stamp));
    ++t;
  }
}
BENCHMARK(BM_ControllerStepShippedBehaviours);

}  // namespace

BENCHMARK_MAIN();
