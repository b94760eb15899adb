// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The simulated sensors: light bumps, cliffs, and the dock's beams at the receivers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "behave/sim/sensors.hpp"
#include "support/sim_host.hpp"

namespace behave::sim {
namespace {

using test::box_world;
using test::SimHost;
using namespace std::chrono_literals;

// Facing north, `gap_mm` from the east wall (6000) on the robot's right.
std::uint16_t right_signal_at(double gap_mm) {
  World w = box_world(false, {Vec2(6000 - robot_radius_mm - gap_mm, 3000), degrees_to_radians(90)});
  std::mt19937_64 rng(1);
  RobotBody body(w, w.starts[0].pose);
  return read_light_bumps(w, body, rng).signal[5];
}

TEST(LightBumps, RightSignalFallsMonotonicallyWithDistanceToTheWall) {
  std::uint16_t previous = 4096;
  for (double gap : {0.0, 10.0, 20.0, 40.0, 60.0, 100.0, 150.0}) {
    const auto signal = right_signal_at(gap);
    EXPECT_LT(signal, previous) << gap;
    previous = signal;
  }
  EXPECT_EQ(right_signal_at(1000), 0);
}

// The simulation keeps a standing robot's geometry from frame to frame (the hold on the dock
// is 40% of a trial): the noise on it must still be drawn every frame, and the rays cast
// again once the robot has turned.
TEST(LightBumps, AStandingRobotGetsFreshNoiseEachFrameAndNewEdgesOnceItTurns) {
  World w = box_world(false, {Vec2(6000 - robot_radius_mm - 20.0, 3000), degrees_to_radians(90)});
  w.noise.light_bump_sd = 8.0;
  SimHost host(w);
  host.start();
  const auto standing = host.run(1s);
  ASSERT_GE(standing.size(), 60U);
  std::set<std::uint16_t> signals;
  double sum = 0.0;
  for (const auto& f : standing) {
    signals.insert(f.light_bump_right_signal);
    sum += f.light_bump_right_signal;
  }
  EXPECT_GT(signals.size(), 10U) << "the same noise every frame";
  EXPECT_NEAR(sum / static_cast<double>(standing.size()), right_signal_at(20.0), 4.0);
  host.send(oi::encode_drive_direct({-100, 100}));  // on the spot, anticlockwise
  host.run(2s);
  host.send(oi::encode_drive_direct({0, 0}));
  for (const auto& f : host.run(500ms))
    EXPECT_EQ(f.light_bump_right_signal, 0) << "the wall the right side no longer faces";
}

TEST(LightBumps, BitIsSetNearAWallOnlyOnThatSide) {
  SimHost host(box_world(false, {Vec2(6000 - robot_radius_mm - 20, 3000), degrees_to_radians(90)}));
  host.start();
  const auto f = host.latest();
  EXPECT_TRUE(f.light_bumper.right);
  EXPECT_FALSE(f.light_bumper.left);
  EXPECT_TRUE(f.wall);
  EXPECT_GT(f.light_bump_right_signal, f.light_bump_front_right_signal);
}

TEST(Signals, CountsAreRoundedAndClampedAsLroundAndClampWould) {
  const auto reference = [](double v) {
    return static_cast<std::uint16_t>(std::clamp(std::lround(v), 0L, 4095L));
  };
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> any(-100.0, 4200.0);
  std::vector<double> values{0.0,  -0.0, 0.5,         1.5,    2.5,    0.49999999999999994,
                             -0.5, -0.6, 4094.5,      4095.0, 4095.4, 4095.6,
                             1e9,  -1e9, std::nan("")};
  for (int i = 0; i < 100000; ++i)
    values.push_back(any(rng));
  for (int n = 0; n < 4096; ++n) {
    values.push_back(n + 0.5);
    values.push_back(std::nextafter(n + 0.5, 0.0));
  }
  for (const double v : values)
    EXPECT_EQ(clamp_signal(v), reference(v)) << v;
}

TEST(Cliffs, SignalDropsOverTheEdge) {
  World w = box_world();
  w.cliffs.push_back({{Vec2(3100, 2000), Vec2(4000, 2000), Vec2(4000, 4000), Vec2(3100, 4000)}});
  std::mt19937_64 rng(1);
  const auto reading = read_cliffs(w, w.starts[0].pose, rng);
  EXPECT_FALSE(reading.cliff[0]);
  EXPECT_TRUE(reading.cliff[1]);
  EXPECT_TRUE(reading.cliff[2]);
  EXPECT_FALSE(reading.cliff[3]);
  EXPECT_LT(reading.signal[1], reading.signal[0]);
}

// A robot `distance_mm` out from the dock at `bearing_deg` (from the dock, CCW = the dock's
// left looking out), facing the dock.
IrReading ir_at(double distance_mm, double bearing_deg, World w = box_world(true)) {
  const Vec2 emitter = w.dock.pose.position_mm + w.dock.pose.forward() * w.dock.body_depth_mm;
  const double bearing = w.dock.pose.heading_rad + degrees_to_radians(bearing_deg);
  const Vec2 at = emitter + unit_vector(bearing) * distance_mm;
  const Pose pose{at, wrap_angle(bearing + std::numbers::pi)};
  RobotBody body(w, pose);
  std::mt19937_64 rng(1);
  return read_ir(w, body, dock_optics(w), rng);
}

TEST(DockBeams, OnTheCentreLineTheOmniSeesRedAndGreen) {
  const auto ir = ir_at(1200, 0);
  EXPECT_TRUE(ir.omni.dock().red_buoy);
  EXPECT_TRUE(ir.omni.dock().green_buoy);
  EXPECT_FALSE(ir.omni.dock().force_field);
}

TEST(DockBeams, FacingTheDockGreenIsOnTheRobotsLeftAndRedOnItsRight) {
  // The dock's right looking out is the left of a robot facing it.
  const auto on_robots_left = ir_at(1200, -15);
  EXPECT_TRUE(on_robots_left.omni.dock().green_buoy);
  EXPECT_FALSE(on_robots_left.omni.dock().red_buoy);
  const auto on_robots_right = ir_at(1200, 15);
  EXPECT_TRUE(on_robots_right.omni.dock().red_buoy);
  EXPECT_FALSE(on_robots_right.omni.dock().green_buoy);
}

TEST(DockBeams, NothingOutsideTheLobesOrBeyondTheirRange) {
  EXPECT_FALSE(ir_at(1200, 40).omni.dock().any());
  EXPECT_FALSE(ir_at(2500, 0).omni.dock().any());
}

TEST(DockBeams, ForceFieldReachesItsRadius) {
  World w = box_world(true);
  EXPECT_TRUE(ir_at(w.dock.force_field_radius_mm - 200, 60, w).omni.dock().force_field);
  EXPECT_FALSE(ir_at(w.dock.force_field_radius_mm + 200, 60, w).omni.dock().force_field);
}

TEST(DockBeams, SideReceiversSeeOnlyWithinTheirFieldOfView) {
  World w = box_world(true);
  const auto facing = ir_at(1200, 0, w);
  EXPECT_TRUE(facing.left.dock().any());
  EXPECT_TRUE(facing.right.dock().any());
  // Facing away from the dock, the side receivers see nothing.
  const Vec2 emitter = w.dock.pose.position_mm + w.dock.pose.forward() * w.dock.body_depth_mm;
  RobotBody away(w, {emitter + Vec2(0, 1200), degrees_to_radians(90)});
  std::mt19937_64 rng(1);
  const auto ir = read_ir(w, away, dock_optics(w), rng);
  EXPECT_FALSE(ir.left.dock().any());
  EXPECT_FALSE(ir.right.dock().any());
  EXPECT_TRUE(ir.omni.dock().any());  // the omni sees all round by default
}

TEST(DockBeams, AnObstacleHidesTheDock) {
  World w = box_world(true);
  w.obstacles.push_back(
      Obstacle{{{Vec2(2800, 500), Vec2(3200, 500), Vec2(3200, 600), Vec2(2800, 600)}}});
  EXPECT_FALSE(ir_at(1200, 0, w).omni.dock().any());
}

// A wardrobe's side 150 mm to the dock's right bounces the green beam back across the
// dock's front. Where an obstacle hides the dock itself, the bounced green is all there
// is to see, and only with reflections on.
TEST(DockBeams, AWallBesideTheDockReflectsABeamWithItsColour) {
  World w = box_world(true);
  w.dock.beam_flicker = 0;
  w.obstacles.push_back(
      Obstacle{{{Vec2(3150, 100), Vec2(3170, 100), Vec2(3170, 2000), Vec2(3150, 2000)}}});
  const Vec2 emitter = w.dock.pose.position_mm + w.dock.pose.forward() * (w.dock.body_depth_mm + 1);
  const double theta = degrees_to_radians(20);  // in the green lobe, on the dock's right
  const Vec2 bounce = emitter + Vec2(std::sin(theta), std::cos(theta)) * (150 / std::sin(theta));
  const Vec2 seen_at = bounce + Vec2(-std::sin(theta), std::cos(theta)) * 500;
  // A small box on the direct line, clear of the bounced path.
  const Vec2 on_direct = emitter + (seen_at - emitter) * 0.7;
  w.obstacles.push_back(Obstacle{{{on_direct + Vec2(-25, -20), on_direct + Vec2(25, -20),
                                   on_direct + Vec2(25, 20), on_direct + Vec2(-25, 20)}}});
  const auto optics = dock_optics(w);
  const double omni = 2 * std::numbers::pi + 1;
  const auto beams = beams_at(w, optics, seen_at, 0.0, omni, 1.0);
  EXPECT_TRUE(beams.green_buoy);
  EXPECT_FALSE(beams.red_buoy);
  w.dock.reflection_range_scale = 0;
  EXPECT_FALSE(beams_at(w, optics, seen_at, 0.0, omni, 1.0).any());
}

// A flickering beam is missed by every receiver in the same frame, at its rate.
TEST(DockBeams, AFlickeringBeamIsMissedByEveryReceiverAtOnce) {
  World w = box_world(true);
  w.dock.beam_flicker = 1.0;
  EXPECT_FALSE(ir_at(1200, 0, w).omni.dock().any());
  w.dock.beam_flicker = 0.3;
  const Vec2 emitter = w.dock.pose.position_mm + w.dock.pose.forward() * w.dock.body_depth_mm;
  RobotBody body(w, {emitter + Vec2(0, 1200), degrees_to_radians(-90)});
  const auto optics = dock_optics(w);
  std::mt19937_64 rng(7);
  int red_seen = 0;
  constexpr int reads = 4000;
  for (int i = 0; i < reads; ++i) {
    const auto ir = read_ir(w, body, optics, rng);
    red_seen += ir.omni.dock().red_buoy;
    if (!ir.omni.dock().red_buoy) {  // on the centre line only a flicker hides it
      EXPECT_FALSE(ir.left.dock().red_buoy);
      EXPECT_FALSE(ir.right.dock().red_buoy);
    }
  }
  EXPECT_NEAR(static_cast<double>(red_seen) / reads, 0.7, 0.03);
}

TEST(DockContacts, TouchOnlyWhenLinedUpOnTheDock) {
  World w = box_world(true);
  const Pose docked = docked_pose(w.dock);
  EXPECT_TRUE(read_dock_contact(w, docked).touching);
  Pose skewed = docked;
  skewed.heading_rad += degrees_to_radians(40);
  EXPECT_FALSE(read_dock_contact(w, skewed).touching);
  Pose off_centre = docked;
  off_centre.position_mm.x() += 80;
  EXPECT_FALSE(read_dock_contact(w, off_centre).touching);
  Pose short_of_it = docked;
  short_of_it.position_mm.y() += 60;
  EXPECT_FALSE(read_dock_contact(w, short_of_it).touching);
}

}  // namespace
}  // namespace behave::sim
