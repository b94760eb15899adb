// Controller::step with three behaviours loaded through the real loader (the scripted test
// plugin, configured to propose on bump / never / always), on a steady stream of frames.
#include <benchmark/benchmark.h>

#include "behave/core/controller.hpp"
#include "behave/core/plugin_loader.hpp"

namespace {

using namespace behave;
using namespace std::chrono_literals;

std::chrono::nanoseconds steady_now() { return Clock::now().time_since_epoch(); }

core::GuardedBehaviour scripted(const std::string& name, const std::string& propose) {
  auto plugin = core::load_plugin(std::string(BEHAVE_TEST_PLUGIN_DIR) + "/test_scripted.so", "");
  if (!plugin) throw std::runtime_error(plugin.error());
  core::GuardedBehaviour b(name, std::move(*plugin), {}, true, false);
  Params p;
  p.set("propose", propose);
  if (!b.configure(p)) throw std::runtime_error("configure");
  return b;
}

void BM_ControllerStepThreeBehaviours(benchmark::State& state) {
  std::vector<core::GuardedBehaviour> v;
  v.push_back(scripted("docking", "never"));
  v.push_back(scripted("obstacle_avoidance", "on_bump"));
  v.push_back(scripted("wall_following", "always"));
  core::Controller controller({}, std::move(v), steady_now);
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

}  // namespace

BENCHMARK_MAIN();
