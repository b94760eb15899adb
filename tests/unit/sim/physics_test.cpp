// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Kinematics, collisions and encoders of the simulated Create 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "behave/geometry.hpp"
#include "support/sim_host.hpp"

namespace behave::sim {
namespace {

using test::box_world;
using test::SimHost;
using namespace std::chrono_literals;

// Infinite acceleration so the kinematics are exact.
World instant_world(Pose start = {Vec2(3000, 3000), 0.0}) {
  World w = box_world(false, start);
  w.max_acceleration_mm_s2 = 1e9;
  return w;
}

TEST(Physics, StraightLineCoversVelocityTimesTime) {
  SimHost host(instant_world());
  host.start();
  host.send(oi::encode_drive_direct({200, 200}));
  host.run(2s);
  EXPECT_NEAR(host.sim.body().pose().position_mm.x(), 3400, 0.5);
  EXPECT_NEAR(host.sim.body().pose().position_mm.y(), 3000, 1e-6);
}

TEST(Physics, InPlaceRotationTurnsAtTwiceTheWheelSpeedOverTheWheelbase) {
  SimHost host(instant_world());
  host.start();
  host.send(oi::encode_drive_direct(DriveCommand::spin(235)));  // ω = 2 rad/s
  host.run(500ms);
  EXPECT_NEAR(host.sim.body().pose().heading_rad, 1.0, 1e-3);
  EXPECT_NEAR(host.sim.body().pose().position_mm.x(), 3000, 1e-6);
}

TEST(Physics, ArcFollowsTheDriveRadius) {
  SimHost host(instant_world());
  host.start();
  host.send(oi::encode_drive(200, 500));  // ω = 0.4 rad/s about a centre 500 mm to the left
  host.run(std::chrono::milliseconds(static_cast<int>(std::numbers::pi / 0.4 * 1000)));
  EXPECT_NEAR(host.sim.body().pose().position_mm.y(), 4000, 2.0);  // half a circle
  EXPECT_NEAR(host.sim.body().pose().position_mm.x(), 3000, 2.0);
}

TEST(Physics, WheelsReachTheirSpeedAtTheAccelerationLimit) {
  World w = box_world();
  w.max_acceleration_mm_s2 = 1000;
  SimHost host(std::move(w));
  host.start();
  host.send(oi::encode_drive_direct({300, 300}));
  host.run(100ms);
  EXPECT_NEAR(host.sim.body().left_mm_s(), 100, 1e-6);
  host.run(300ms);
  EXPECT_NEAR(host.sim.body().left_mm_s(), 300, 1e-6);
}

TEST(Physics, AWallStopsTheRobotAndPressesBothBumpersHeadOn) {
  SimHost host(instant_world({Vec2(5500, 3000), 0.0}));
  host.start();
  host.send(oi::encode_drive_direct({200, 200}));
  host.run(3s);
  EXPECT_NEAR(host.sim.body().pose().position_mm.x(), 6000 - robot_radius_mm, 1.0);
  const auto frame = host.latest();
  EXPECT_TRUE(frame.bump_left);
  EXPECT_TRUE(frame.bump_right);
}

TEST(Physics, AContactOnTheLeftPressesOnlyTheLeftBumper) {
  // Facing east with the north wall 60° to the left.
  SimHost host(instant_world({Vec2(3000, 6000 - 250), degrees_to_radians(30)}));
  host.start();
  host.send(oi::encode_drive_direct({100, 100}));
  const auto frame = host.latest(2s);
  EXPECT_TRUE(frame.bump_left);
  EXPECT_FALSE(frame.bump_right);
}

TEST(Physics, TheRobotCanBackAwayFromAWall) {
  SimHost host(instant_world({Vec2(5500, 3000), 0.0}));
  host.start();
  host.send(oi::encode_drive_direct({200, 200}));
  host.run(3s);
  host.send(oi::encode_drive_direct({-200, -200}));
  host.run(1s);
  EXPECT_NEAR(host.sim.body().pose().position_mm.x(), 6000 - robot_radius_mm - 200, 1.5);
  EXPECT_FALSE(host.latest().any_bump());
}

// The bumper is a switch behind a sprung shell: a wall touched while spinning on the spot
// (the touching point moves along it) presses nothing; turning into it does.
TEST(Bumper, AWallGrazedWhileSpinningOnTheSpotPressesNothingButTurningIntoItDoes) {
  // Facing east, the north wall just touching the bumper's left side.
  SimHost host(instant_world({Vec2(3000, 6000 - robot_radius_mm - 0.5), 0.0}));
  host.start();
  host.send(oi::encode_drive_direct(DriveCommand::spin(100)));
  bool pressed = false;
  for (const auto& f : host.run(1s))
    pressed = pressed || f.any_bump();
  EXPECT_FALSE(pressed);
  EXPECT_NE(host.sim.body().pose().heading_rad, 0.0);  // it did turn
  host.send(oi::encode_drive_direct({100, 200}));      // forward, curving left into the wall
  bool left = false;
  for (const auto& f : host.run(1s))
    left = left || f.bump_left;
  EXPECT_TRUE(left);
}

// Parked against a wall with the wheels still, the shell springs back: no bump.
TEST(Bumper, ReleasesWhenTheRobotStopsPushing) {
  SimHost host(instant_world({Vec2(5500, 3000), 0.0}));
  host.start();
  host.send(oi::encode_drive_direct({200, 200}));
  host.run(3s);
  ASSERT_TRUE(host.latest().any_bump());
  host.send(oi::encode_drive_direct({0, 0}));
  host.run(100ms);
  EXPECT_FALSE(host.latest().any_bump());
  EXPECT_NEAR(host.sim.body().pose().position_mm.x(), 6000 - robot_radius_mm, 1.0);
}

// The back has no bumper: reversing straight into a wall stops the robot there (its wheels
// slip), with no bump; at a slant it drags along the wall, slower than the bumper's
// frictionless slide would take it.
TEST(Physics, ReversingIntoAWallDragsAlongItWithoutABump) {
  SimHost square(instant_world({Vec2(400, 3000), 0.0}));  // backing west, square to the wall
  square.start();
  square.send(oi::encode_drive_direct({-200, -200}));
  bool bumped = false;
  for (const auto& f : square.run(3s))
    bumped = bumped || f.any_bump();
  EXPECT_FALSE(bumped);
  EXPECT_NEAR(square.sim.body().pose().position_mm.x(), robot_radius_mm, 2.0);
  EXPECT_NEAR(square.sim.body().pose().position_mm.y(), 3000.0, 1.0);
  EXPECT_FALSE(square.latest().stasis.forward_progress);

  // Facing north-east, backing towards the west wall at 45°: once at the wall, 2 s at
  // 200 mm/s slide it 141 mm south (200·cos 45° less 0.5 of 200·sin 45°), not 283.
  SimHost slant(instant_world({Vec2(400, 3000), degrees_to_radians(45)}));
  slant.start();
  slant.send(oi::encode_drive_direct({-200, -200}));
  slant.run(1700ms);  // 226 mm back along the diagonal to the wall
  ASSERT_NEAR(slant.sim.body().pose().position_mm.x(), robot_radius_mm, 2.0);
  const double at_wall_y = slant.sim.body().pose().position_mm.y();
  slant.run(2s);
  EXPECT_NEAR(at_wall_y - slant.sim.body().pose().position_mm.y(), 141.4, 8.0);
  EXPECT_FALSE(slant.latest().any_bump());
}

// A wheel is at the robot's side, behind the cliff sensors: driving along a drop with one
// wheel well over it tips the robot over the edge, though its centre is on the floor; one
// just over the edge hangs there, its drop switch open.
TEST(Physics, AWheelOverADropHangsAndWellOverItTipsTheRobot) {
  const auto drop_to = [](double edge_y) {  // the drop south of this line, under the right wheel
    World w = instant_world({Vec2(3000, 3000), 0.0});
    w.cliffs.push_back(
        {{Vec2(2000, 2000), Vec2(4000, 2000), Vec2(4000, edge_y), Vec2(2000, edge_y)}});
    return w;
  };
  SimHost tipped(drop_to(2940));  // the right wheel (117.5 mm out) 57.5 mm past the edge
  tipped.start(oi::encode_full());
  tipped.send(oi::encode_drive_direct({100, 100}));
  tipped.run(200ms);
  EXPECT_TRUE(tipped.sim.body().fell());
  EXPECT_TRUE(tipped.latest().wheel_drop_right);
  SimHost hanging(drop_to(2900));  // 17.5 mm past it
  hanging.start(oi::encode_full());
  hanging.run(200ms);
  EXPECT_FALSE(hanging.sim.body().fell());
  EXPECT_TRUE(hanging.latest().wheel_drop_right);
  EXPECT_FALSE(hanging.latest().wheel_drop_left);
  // Driven on over the edge from hanging, it tips: that is a fall, recorded as one.
  hanging.send(oi::encode_drive_direct({100, 60}));  // veering right, over the drop
  hanging.run(4s);
  EXPECT_TRUE(hanging.sim.body().fell());
  const auto& events = hanging.sim.events();
  EXPECT_TRUE(std::any_of(events.begin(), events.end(),
                          [](const SimEvent& e) { return e.kind == EventKind::fell; }));
  World no_tip = drop_to(2940);
  no_tip.wheel_over_edge_falls = false;
  SimHost old(std::move(no_tip));
  old.start(oi::encode_full());
  old.run(200ms);
  EXPECT_FALSE(old.sim.body().fell());
  EXPECT_FALSE(old.latest().wheel_drop_right);
}

TEST(Floor, OnARugTheRobotCoversLessGroundThanItsWheelsTurn) {
  World w = instant_world();
  w.floor_patches.push_back(
      FloorPatch{{{Vec2(2000, 2000), Vec2(5000, 2000), Vec2(5000, 4000), Vec2(2000, 4000)}}, 0.8});
  SimHost host(std::move(w));
  host.start();
  host.send(oi::encode_drive_direct({200, 200}));
  host.run(2s);
  EXPECT_NEAR(host.sim.body().pose().position_mm.x(), 3000 + 0.8 * 400, 1.0);
}

// A threshold strip under the left wheel only slows that wheel: the robot veers left.
TEST(Floor, AThresholdUnderOneWheelTurnsTheRobotTowardsIt) {
  World w = instant_world();
  w.floor_patches.push_back(
      FloorPatch{{{Vec2(2000, 3050), Vec2(5000, 3050), Vec2(5000, 3300), Vec2(2000, 3300)}}, 0.5});
  SimHost host(std::move(w));
  host.start();
  host.send(oi::encode_drive_direct({200, 200}));
  host.run(500ms);
  EXPECT_GT(host.sim.body().pose().heading_rad, 0.05);
}

// Dark carpet reads as a cliff to the cliff sensors (and trips Safe mode going forward),
// though the robot does not fall.
TEST(Floor, DarkCarpetReadsAsACliffButNothingFalls) {
  World w = instant_world();
  w.dark_floors.push_back(
      {{Vec2(3100, 2000), Vec2(4000, 2000), Vec2(4000, 4000), Vec2(3100, 4000)}});
  SimHost host(std::move(w));
  host.start();
  host.send(oi::encode_drive_direct({100, 100}));
  host.run(1s);
  const auto frame = host.latest();
  EXPECT_TRUE(frame.cliff_front_left && frame.cliff_front_right);
  EXPECT_NEAR(frame.cliff_front_left_signal, 60, 1);
  EXPECT_EQ(host.sim.oi().mode(), OiMode::passive);  // Safe tripped
  EXPECT_FALSE(host.sim.body().fell());
  EXPECT_FALSE(frame.wheel_drop_left || frame.wheel_drop_right);
}

// A table top's edge, high enough for the beams to pass under, still stops the robot; a
// curtain to the floor hides the beams, but the robot pushes through it.
TEST(Obstacles, APartHeightObstacleStopsTheBodyOrHidesTheBeamsAsItsHeightSays) {
  World w = instant_world({Vec2(5000, 3000), 0.0});
  Obstacle shelf{{{Vec2(5400, 2500), Vec2(5500, 2500), Vec2(5500, 3500), Vec2(5400, 3500)}}};
  shelf.blocks_ir = false;
  w.obstacles.push_back(shelf);
  SimHost host(w);
  host.start();
  host.send(oi::encode_drive_direct({200, 200}));
  host.run(3s);
  EXPECT_NEAR(host.sim.body().pose().position_mm.x(), 5400 - robot_radius_mm, 1.0);
  // Its four edges stop the body but do not hide the beams.
  EXPECT_EQ(wall_and_obstacle_segments(w).size() + 4, solid_segments(w).size());

  w.obstacles[0].blocks_ir = true;
  w.obstacles[0].blocks_body = false;
  SimHost curtain(w);
  curtain.start();
  curtain.send(oi::encode_drive_direct({200, 200}));
  curtain.run(5s);  // through it, to the box's east wall
  EXPECT_NEAR(curtain.sim.body().pose().position_mm.x(), 6000 - robot_radius_mm, 1.0);
}

TEST(Encoders, CountAboutTwoPointTwoFivePerMillimetre) {
  SimHost host(instant_world());
  host.start(oi::encode_safe(), {43, 44});
  const auto before = host.latest();
  host.send(oi::encode_drive_direct({250, 250}));
  host.run(2s);
  host.send(oi::encode_drive_direct({0, 0}));
  const auto after = host.latest();
  const double travelled_mm = host.sim.body().pose().position_mm.x() - 3000;
  const int counts = create2::encoder_delta(before.left_encoder_counts, after.left_encoder_counts);
  EXPECT_NEAR(counts, travelled_mm / create2::mm_per_encoder_count, 3);
  EXPECT_NEAR(counts, 1124, 4);  // 500 mm at 0.4446 mm/count
}

TEST(Encoders, WrapAtSixteenBits) {
  // Spinning counter-clockwise, the left wheel counts down from 0 and wraps at once.
  SimHost host(instant_world());
  host.start(oi::encode_safe(), {43});
  std::uint16_t previous = host.latest().left_encoder_counts;
  host.send(oi::encode_drive_direct(DriveCommand::spin(250)));
  long total = 0;
  bool wrapped = false;
  for (const auto& f : host.run(2s)) {
    wrapped |= f.left_encoder_counts > previous;
    total += create2::encoder_delta(previous, f.left_encoder_counts);
    previous = f.left_encoder_counts;
  }
  EXPECT_TRUE(wrapped);
  EXPECT_NEAR(total, -500 / create2::mm_per_encoder_count, 3);
}

TEST(Encoders, CountInTheCommandedDirectionNotTheTurnedOne) {
  // Pushed against a wall, the wheels spin forward while the body stays: counts still rise.
  SimHost host(instant_world({Vec2(6000 - robot_radius_mm - 1, 3000), 0.0}));
  host.start(oi::encode_safe(), {43, 44});
  const auto before = host.latest();
  host.send(oi::encode_drive_direct({100, 100}));
  const auto after = host.latest(1s);
  EXPECT_GT(create2::encoder_delta(before.left_encoder_counts, after.left_encoder_counts), 200);
}

TEST(Odometry, DistanceAndAnglePacketsResetWhenReported) {
  SimHost host(instant_world());
  host.start(oi::encode_safe(), {19, 20});
  host.send(oi::encode_drive_direct({200, 200}));
  long distance = 0;
  for (const auto& f : host.run(1500ms))
    distance += f.distance_mm;
  EXPECT_NEAR(distance, 300, 3);
  host.send(oi::encode_drive_direct(DriveCommand::spin(235)));  // ω = 2 rad/s
  long angle = 0;
  for (const auto& f : host.run(std::chrono::milliseconds(785)))
    angle += f.angle_deg;
  EXPECT_NEAR(angle, 90, 3);
}

}  // namespace
}  // namespace behave::sim
