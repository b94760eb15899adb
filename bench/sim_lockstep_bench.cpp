// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Lockstep speed of the simulator: simulated seconds per wall-clock second for one robot
// with every sensor streamed (group 100), driving arcs through a world. Goal: ≥ 2000×.
#include <benchmark/benchmark.h>

#include "behave/oi/commands.hpp"
#include "behave/sim/simulation.hpp"
#include "behave/sim/world_loader.hpp"

namespace {

using namespace behave;
using namespace std::chrono_literals;

void BM_LockstepOneRobot(benchmark::State& state, const char* world_name) {
  auto world =
      sim::load_world(std::string(BEHAVE_SOURCE_DIR) + "/config/worlds/" + world_name + ".toml");
  if (!world) {
    state.SkipWithError(world.error().c_str());
    return;
  }
  sim::Simulation simulation(*world, {1, -1, {}});
  const std::vector<std::uint8_t> all{100};
  simulation.receive(oi::encode_start());
  simulation.receive(oi::encode_safe());
  simulation.receive(oi::encode_stream(all));
  std::int64_t ticks = 0;
  for (auto _ : state) {
    // One 15 ms control period: a new drive command, then the world steps to the next frame.
    const double turn = (ticks / 200) % 2 == 0 ? 60.0 : -60.0;
    simulation.receive(oi::encode_drive_direct({200 - turn, 200 + turn}));
    if (simulation.oi().mode() != OiMode::safe) simulation.receive(oi::encode_safe());
    simulation.step(sim::stream_period);
    benchmark::DoNotOptimize(simulation.take_output());
    ++ticks;
  }
  const double simulated_s = static_cast<double>(ticks) * 0.015;
  state.counters["sim_s_per_s"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_LockstepOneRobot, seed_arena, "seed-arena");
BENCHMARK_CAPTURE(BM_LockstepOneRobot, room, "room");
BENCHMARK_CAPTURE(BM_LockstepOneRobot, corners, "corners");

}  // namespace

BENCHMARK_MAIN();
