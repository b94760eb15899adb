// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Any text as a simulator world: no crash, every refusal names the file, and an accepted
// world has a start pose and finite coordinates within bounds.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "require.hpp"

#include "behave/sim/world_loader.hpp"

namespace {

using behave::fuzz::require;

void require_coordinate(double mm) {
  require(std::isfinite(mm) && std::abs(mm) <= 1e6);
}

// Any vector of polygons: walls, obstacles (with their IR and body flags), floor patches.
template <class Shape>
void check_polygons(const std::vector<Shape>& polygons, std::size_t min_points) {
  for (const auto& p : polygons) {
    require(p.points.size() >= min_points);
    for (const auto& point : p.points) {
      require_coordinate(point.x());
      require_coordinate(point.y());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = behave::sim::parse_world(text, "fuzz.toml");
  if (!parsed) {
    require(parsed.error().starts_with("fuzz.toml"));
    return 0;
  }
  const auto& w = *parsed;
  require(!w.starts.empty());
  for (const auto& s : w.starts) {
    require_coordinate(s.pose.position_mm.x());
    require_coordinate(s.pose.position_mm.y());
    require(std::isfinite(s.pose.heading_rad));
  }
  check_polygons(w.walls, 2);
  check_polygons(w.obstacles, 3);
  check_polygons(w.cliffs, 3);
  check_polygons(w.wheel_drop_regions, 3);
  check_polygons(w.floor_patches, 3);
  for (const auto& patch : w.floor_patches)
    require(std::isfinite(patch.speed_factor) && patch.speed_factor > 0);
  check_polygons(w.dark_floors, 3);
  return 0;
}
