// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "behave/result.hpp"
#include "behave/sim/world.hpp"

namespace behave::sim {

// Reads a world TOML file; errors name file:line:column and the key. Each override is
// "table.key=value" (a TOML value), applied before reading, so a parameter sweep can vary
// one value of a world without copying it: "dock.buoy_lobe_deg=25", "noise.ir_dropout=0.1".
Result<World> load_world(const std::string& path, const std::vector<std::string>& overrides = {});
// The same for text in memory, named `source` in errors (the world fuzzer uses it).
Result<World> parse_world(std::string_view text, const std::string& source);

}  // namespace behave::sim
