// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// What the robot's sensors see in the world: light bumps by ray casting, cliff sensors by
// region, wheel drops, and the dock's beams at the omni, left and right IR receivers.
#include <array>
#include <random>

#include "behave/ir.hpp"
#include "behave/sim/robot_body.hpp"
#include "behave/sim/world.hpp"

namespace behave::sim {

struct LightBumpReading {
  std::array<double, 6> distance_mm{};  // L, FL, CL, CR, FR, R; infinity if nothing
  std::array<std::uint16_t, 6> signal{};
  std::array<bool, 6> detected{};
};

struct CliffReading {
  std::array<bool, 4> cliff{};  // L, FL, FR, R
  std::array<std::uint16_t, 4> signal{};
};

struct IrReading {
  IrCharacter omni, left, right;
};

struct DockContact {
  bool touching = false;  // on the charging contacts
};

// Yaws of the six light-bump sensors, L..R, in radians.
std::array<double, 6> light_bump_yaws_rad(const LightBumpModel& model);

LightBumpReading read_light_bumps(const World& world, const RobotBody& body, std::mt19937_64& rng);
CliffReading read_cliffs(const World& world, const Pose& pose, std::mt19937_64& rng);
bool wheel_dropped(const World& world, const RobotBody& body, bool left_wheel);
// The beams a receiver at `position` facing `facing_rad` with this field of view sees.
DockBeams beams_at(const World& world, const std::vector<Segment>& occluders, const Vec2& position,
                   double facing_rad, double fov_rad, double range_scale);
// Occluders are the walls and obstacles (the dock's own body does not hide its beams).
IrReading read_ir(const World& world, const RobotBody& body, const std::vector<Segment>& occluders,
                  std::mt19937_64& rng);
DockContact read_dock_contact(const World& world, const Pose& pose);

// Where the robot's centre sits when it is docked.
Pose docked_pose(const DockModel& dock);

}  // namespace behave::sim
