// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// What the robot's sensors see in the world: light bumps by ray casting, cliff sensors by
// region, wheel drops, and the dock's beams at the omni, left and right IR receivers.
#include <array>
#include <optional>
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

// A light-bump or cliff signal in the OI's counts, 0..4095, rounded half away from zero as
// std::lround rounds; inline arithmetic, not lround's library call, since the four cliff
// signals are read every millisecond.
std::uint16_t clamp_signal(double value);

// Yaws of the six light-bump sensors, L..R, in radians.
std::array<double, 6> light_bump_yaws_rad(const LightBumpModel& model);

// A reading is what the robot's pose puts in each ray's or receiver's way (the geometry, the
// costly part) and then the noise drawn on it: the simulation keeps the geometry of a pose it
// sampled last, for a robot that stands (on the dock, resting), and draws the noise afresh.
struct LightBumpHits {
  std::array<std::optional<double>, 6> distance_mm{};  // to the edge each ray meets, L..R
};
LightBumpHits light_bump_hits(const World& world, const RobotBody& body);
LightBumpReading light_bumps_from(const World& world, const LightBumpHits& hits,
                                  std::mt19937_64& rng);
LightBumpReading read_light_bumps(const World& world, const RobotBody& body, std::mt19937_64& rng);
CliffReading read_cliffs(const World& world, const Pose& pose, std::mt19937_64& rng);
bool wheel_dropped(const World& world, const RobotBody& body, bool left_wheel);
// One wall or furniture edge as a mirror for the dock's beams, with what does not move with
// the robot worked out once: the emitter's side of it, and the emitter's mirror image.
struct DockMirror {
  Segment segment;
  Vec2 along = Vec2::UnitX();  // unit, a to b
  double length_mm = 0.0;
  double emitter_side_mm = 0.0;  // signed distance of the emitter from the segment's line
  Vec2 image_mm = Vec2::Zero();
  double image_heading_rad = 0.0;  // the dock's heading seen in the mirror
};

// What the dock's beams meet in a world: the occluders (walls and obstacles; the dock's own
// body does not hide its beams), and each of them as a mirror. Built once per world: the
// reflections were most of the simulator's cost when each read worked them out again.
struct DockOptics {
  std::vector<Segment> occluders;
  std::vector<DockMirror> mirrors;  // the occluders that can reflect the emitter at all
  Vec2 emitter_mm = Vec2::Zero();
};
DockOptics dock_optics(const World& world);

// The beams a receiver at `position` facing `facing_rad` with this field of view sees.
DockBeams beams_at(const World& world, const DockOptics& optics, const Vec2& position,
                   double facing_rad, double fov_rad, double range_scale);
struct IrBeams {
  DockBeams omni, left, right;  // what reaches each receiver, before flicker and dropouts
};
IrBeams ir_beams_at(const World& world, const Pose& pose, const DockOptics& optics);
IrReading receive_ir(const World& world, const IrBeams& beams, std::mt19937_64& rng);
IrReading read_ir(const World& world, const RobotBody& body, const DockOptics& optics,
                  std::mt19937_64& rng);
// Where the robot's centre sits when it is docked.
Pose docked_pose(const DockModel& dock);

// The docked pose and the dock's outward direction, for a contact test every millisecond.
struct DockSeat {
  Pose docked;
  Vec2 out_of_dock = Vec2::UnitX();
};
DockSeat dock_seat(const DockModel& dock);
DockContact read_dock_contact(const World& world, const DockSeat& seat, const Pose& pose);
DockContact read_dock_contact(const World& world, const Pose& pose);

}  // namespace behave::sim
