#pragma once
#include <string>

#include "behave/result.hpp"
#include "behave/sim/world.hpp"

namespace behave::sim {

// Reads a world TOML file; errors name file:line:column and the key.
Result<World> load_world(const std::string& path);

}  // namespace behave::sim
