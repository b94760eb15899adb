// Kinematics, collisions and encoders of the simulated Create 2.
#include <gtest/gtest.h>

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
