// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Drives a lockstep Simulation as a host would: sends command bytes, steps the world, and
// splits what the robot sends into decoded stream frames.
#include <vector>

#include "behave/oi/commands.hpp"
#include "behave/oi/decode.hpp"
#include "behave/oi/stream_parser.hpp"
#include "behave/sim/simulation.hpp"

namespace behave::test {

using namespace std::chrono_literals;

// A 6 m x 6 m empty room; the dock, when asked for, on the south wall at x = 3000 facing north.
inline sim::World box_world(bool with_dock = false,
                            sim::Pose start = {sim::Vec2(3000, 3000), 0.0}) {
  sim::World w;
  w.name = "box";
  w.walls.push_back({{sim::Vec2(0, 0), sim::Vec2(6000, 0), sim::Vec2(6000, 6000),
                      sim::Vec2(0, 6000), sim::Vec2(0, 0)}});
  w.has_dock = with_dock;
  w.dock.pose = {sim::Vec2(3000, 0), sim::degrees_to_radians(90)};
  w.starts.push_back({start, 0.0, 0.0});
  return w;
}

class SimHost {
 public:
  explicit SimHost(sim::World world, sim::SimOptions options = {})
      : sim(std::move(world), options) {}

  void send(const oi::Bytes& bytes) { sim.receive(bytes); }

  // Start, a mode, and a stream of `ids`.
  void start(oi::Bytes mode = oi::encode_safe(), std::vector<std::uint8_t> ids = {100}) {
    stream_ids = std::move(ids);
    parser.expect(stream_ids);
    send(oi::encode_start());
    send(mode);
    send(oi::encode_stream(stream_ids));
  }

  // Steps for `duration` one physics step at a time, returning every frame sent meanwhile.
  std::vector<SensorFrame> run(sim::SimDuration duration) {
    std::vector<SensorFrame> frames;
    const auto until = sim.now() + duration;
    while (sim.now() < until) {
      sim.step(sim::physics_step);
      const auto bytes = sim.take_output();
      raw.insert(raw.end(), bytes.begin(), bytes.end());
      for (const auto& frame : parser.feed(bytes)) {
        SensorFrame decoded;
        decoded.stamp = TimePoint(sim.now());
        oi::decode_stream_payload(frame.payload(), decoded);
        frames.push_back(decoded);
      }
    }
    return frames;
  }

  SensorFrame latest(sim::SimDuration duration = 30ms) {
    auto frames = run(duration);
    return frames.empty() ? SensorFrame{} : frames.back();
  }

  sim::Simulation sim;
  oi::StreamParser parser;
  std::vector<std::uint8_t> stream_ids;
  oi::Bytes raw;
};

}  // namespace behave::test
