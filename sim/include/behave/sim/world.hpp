// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A simulated world: what config/worlds/*.toml describes. Lengths in mm, angles in degrees
// where a person writes them (the loader converts), times in seconds.
#include <cstdint>
#include <string>
#include <vector>

#include "behave/sim/geometry.hpp"

namespace behave::sim {

struct Polygon {
  std::vector<Vec2> points;
};

// Furniture is not all full height: a table's top lets the dock's beams through between its
// legs; a low shelf or a sofa's frame stops the robot's body (and its bumper's light) while
// the beams, near the floor, pass under it.
struct Obstacle : Polygon {
  bool blocks_ir = true;    // hides the dock's beams
  bool blocks_body = true;  // stops the robot and is seen by its light bumps
};

// A patch of floor the wheels feel: a rug slips, a threshold strip slows a wheel crossing it.
struct FloorPatch : Polygon {
  double speed_factor = 1.0;  // ground speed over wheel speed for a wheel on it
};

// Uncertain values (⚠ in create2-oi.md) are parameters with these defaults.
struct DockModel {
  Pose pose;                             // on the wall, heading = the way the dock faces
  double buoy_range_mm = 2000.0;         // ⚠ 1.5–2.5 m
  double buoy_lobe_deg = 28.0;           // ⚠ each lobe 25–30° wide
  double buoy_overlap_deg = 10.0;        // ⚠ red and green overlap at the centre
  double force_field_radius_mm = 550.0;  // ⚠ 0.5–0.6 m
  double body_depth_mm = 90.0;           // the dock's footprint in front of the wall
  double body_width_mm = 160.0;
  double contact_lateral_mm = 35.0;    // how far off centre the contacts still touch
  double contact_heading_deg = 20.0;   // how far off facing the dock they still touch
  double charge_detect_delay_s = 0.4;  // contacts → charging state reported (Passive)
  // ⚠ The buoys' light bounces off walls and furniture: a reflected beam is seen as far as
  // this fraction of the direct range (along its bounced path); 0 = no reflections.
  double reflection_range_scale = 0.5;
  // ⚠ Each frame, each beam (red, green, force field) may be missed by every receiver at
  // once with this probability: the emitters' bursts and the receivers' gain drift.
  double beam_flicker = 0.02;
};

struct Receivers {
  double omni_fov_deg = 360.0;     // ⚠ omni on the bumper's top front
  double side_yaw_deg = 35.0;      // ⚠ left receiver faces +yaw, right −yaw
  double side_fov_deg = 100.0;     // ⚠ each side receiver's field of view
  double side_range_scale = 1.0;   // ⚠ side receivers' range relative to the beams'
  double omni_forward_mm = 145.0;  // ⚠ the omni receiver ahead of the robot's centre
};

struct LightBumpModel {
  // ⚠ Positions are unknown: symmetric pairs on the bumper at these yaws (L, FL, CL).
  double yaw_left_deg = 70.0;
  double yaw_front_left_deg = 40.0;
  double yaw_centre_left_deg = 15.0;
  double range_mm = 250.0;       // nothing is seen beyond this
  double half_signal_mm = 25.0;  // signal = peak / (1 + (d / half)^2)
  double peak_signal = 4095.0;
  double detect_signal = 120.0;  // packet 45's bit is set at or above this
};

struct BumperModel {
  double both_within_deg = 30.0;  // contact within ± this of ahead sets both bits
  double side_to_deg = 90.0;      // and up to this, one side's bit; behind it is no bumper
  // The switch closes only when the shell is pushed: the touching point of the bumper must
  // move into the obstacle at least this fast. A wall grazed while spinning on the spot
  // (the point moves along it) presses nothing. ⚠ a guess: a few mm/s of push.
  double press_mm_s = 5.0;
  // Behind the bumper (the back, beyond side_to_deg) there is no switch, and the body drags
  // along what it backs into: straight into a wall it stays (its wheels slip), at a slant
  // it slides, losing this times the push into the wall. ⚠ plastic on paint, a guess.
  double rear_friction = 0.5;
};

struct Noise {
  double light_bump_sd = 0.0;    // counts
  double cliff_signal_sd = 0.0;  // counts
  double ir_dropout = 0.0;       // probability a receiver misses a character in a frame
  double wheel_slip_sd = 0.0;    // fraction of wheel speed
};

struct Battery {
  double capacity_mah = 2068.0;
  double charge_mah = 1888.0;
  double idle_current_ma = -111.0;
  double drive_current_ma_per_mm_s = -1.2;  // both wheels, per mm/s of mean |speed|
  double charging_current_ma = 1500.0;
  double temperature_c = 21.0;
};

struct StartPose {
  Pose pose;
  double spread_mm = 0.0;   // uniform in a square of ± this around the pose
  double spread_deg = 0.0;  // uniform in ± this around the heading
};

struct World {
  std::string name;
  std::uint64_t seed = 1;
  std::vector<Polygon> walls;               // polylines, not closed
  std::vector<Obstacle> obstacles;          // closed polygons
  std::vector<Polygon> cliffs;              // closed regions where the floor drops away
  std::vector<Polygon> wheel_drop_regions;  // closed regions where the wheels drop
  std::vector<FloorPatch> floor_patches;    // rugs and thresholds: wheels slip or slow
  // Dark carpet reflects as little as a drop: the cliff sensors read a cliff over it (and
  // Safe mode trips), though nothing falls.
  std::vector<Polygon> dark_floors;
  bool has_dock = false;
  DockModel dock;
  Receivers receivers;
  LightBumpModel light_bumps;
  BumperModel bumper;
  Noise noise;
  Battery battery;
  std::vector<StartPose> starts;
  double cliff_floor_signal = 2800.0;      // cliff signal over floor
  double cliff_drop_signal = 20.0;         // over a drop
  double cliff_dark_floor_signal = 60.0;   // ⚠ over dark carpet: under the cliff threshold
  double max_acceleration_mm_s2 = 2000.0;  // wheel speed changes at most this fast
  // ⚠ After Reset (7) the robot boots for this long: its banner's lines come out over that
  // time, and it takes no command until it has booted.
  double reset_boot_s = 2.5;
  // A drive wheel over a drop hangs there (its drop switch opens), and more than
  // wheel_tip_mm past the edge tips the robot over it (a fall), as its centre does.
  bool wheel_over_edge_falls = true;
  double wheel_tip_mm = 40.0;  // ⚠ about where the body's own edge stops resting on the step
};

}  // namespace behave::sim
