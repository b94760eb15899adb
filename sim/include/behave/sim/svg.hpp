// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A picture of a run: walls, obstacles, cliff regions, the dock and its beams, the robot's
// path coloured by the behaviour in control, and events.
#include <span>
#include <string>
#include <vector>

#include "behave/sim/simulation.hpp"

namespace behave::sim {

std::string render_svg(const World& world, std::span<const TracePoint> trace,
                       std::span<const std::string> labels, std::span<const SimEvent> events);

}  // namespace behave::sim
