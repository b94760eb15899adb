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

}  // namespace

BENCHMARK_MAIN();
