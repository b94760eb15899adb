// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Controller::step with three behaviours loaded through the real loader: the scripted test
// plugin (proposing never / on bump / always) and the shipped three.
#include <benchmark/benchmark.h>

#include "behave/core/controller.hpp"
#include "three_behaviours.hpp"

namespace {

using namespace behave;
using namespace std::chrono_literals;

// Steps a controller over frames in which a wall comes and goes and a bump now and then.
void step_controller(benchmark::State& state, std::vector<core::GuardedBehaviour> behaviours) {
  core::Controller controller({}, std::move(behaviours), bench::steady_now);
  SensorFrame frame;
  frame.oi_mode = OiMode::safe;
  frame.present.bits = ~std::uint64_t{0};
  std::int64_t t = 0;
  for (auto _ : state) {
    frame.stamp = TimePoint(std::chrono::milliseconds(15 * t));
    frame.light_bump_right_signal = static_cast<std::uint16_t>(500 + (t * 37) % 400);
    frame.bump_left = t % 40 < 4;
    benchmark::DoNotOptimize(controller.step(frame, frame.stamp));
    ++t;
  }
}

void BM_ControllerStepThreeBehaviours(benchmark::State& state) {
  step_controller(state, bench::three_behaviours());
}
BENCHMARK(BM_ControllerStepThreeBehaviours);

void BM_ControllerStepShippedBehaviours(benchmark::State& state) {
  step_controller(state, bench::shipped_behaviours());
}
BENCHMARK(BM_ControllerStepShippedBehaviours);

}  // namespace

BENCHMARK_MAIN();
