// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "behave/geometry.hpp"
#include "support/plugin_rig.hpp"

namespace behave {
namespace {

using test::PluginRig;
using namespace std::chrono_literals;

SensorFrame calm() {
  return test::frame_at(TimePoint{});
}
SensorFrame with(void (*set)(SensorFrame&)) {
  auto f = calm();
  set(f);
  return f;
}

double seconds(std::chrono::nanoseconds d) {
  return std::chrono::duration<double>(d).count();
}

TEST(ObstacleAvoidance, HasNoOpinionWithoutAHazard) {
  PluginRig rig("obstacle_avoidance");
  ASSERT_TRUE(rig.status());
  EXPECT_FALSE(rig.step(calm()));
}

TEST(ObstacleAvoidance, ABumpOnTheLeftBacksOffThenTurnsClockwiseForAKinematicTime) {
  PluginRig rig("obstacle_avoidance",
                {{"min_turn_deg", 60.0}, {"max_turn_deg", 120.0}, {"spin_speed_mm_s", 150.0}});
  const auto first = rig.step(with([](SensorFrame& f) { f.bump_left = true; }));
  ASSERT_TRUE(first);
  EXPECT_EQ(first.value().action.view(), "back_off");
  EXPECT_LT(first.value().drive.forward_mm_s(), 0);
  EXPECT_NEAR(seconds(rig.run_while(calm(), "back_off")), 0.4, 0.03);  // 40 mm at 100 mm/s
  const auto turning = rig.step(calm());
  ASSERT_TRUE(turning);
  EXPECT_EQ(turning.value().action.view(), "rotate_cw");
  EXPECT_LT(turning.value().drive.turn_rate_rad_s(), 0);
  // θ / ω with ω = 2v/b: between 60° and 120° at 150 mm/s per wheel.
  const double omega = create2::spin_rate_rad_s(150);
  const double t = seconds(rig.run_while(calm(), "rotate_cw")) + 0.015;
  EXPECT_GE(t, std::numbers::pi / 3 / omega - 0.03);
  EXPECT_LE(t, 2 * std::numbers::pi / 3 / omega + 0.03);
  EXPECT_FALSE(rig.step(calm()));
}

TEST(ObstacleAvoidance, ABumpOnTheRightTurnsCounterClockwise) {
  PluginRig rig("obstacle_avoidance");
  rig.step(with([](SensorFrame& f) { f.bump_right = true; }));
  rig.run_while(calm(), "back_off");
  EXPECT_EQ(rig.step(calm()).value().action.view(), "rotate_ccw");
}

TEST(ObstacleAvoidance, ACliffAheadLeftTurnsClockwise) {
  PluginRig rig("obstacle_avoidance");
  rig.step(with([](SensorFrame& f) { f.cliff_front_left = true; }));
  rig.run_while(calm(), "back_off");
  EXPECT_EQ(rig.step(calm()).value().action.view(), "rotate_cw");
}

TEST(ObstacleAvoidance, AWheelDropHoldsTheRobotStillUntilTheWheelIsDown) {
  PluginRig rig("obstacle_avoidance");
  const auto dropped = with([](SensorFrame& f) { f.wheel_drop_right = true; });
  for (int i = 0; i < 20; ++i) {
    const auto p = rig.step(dropped);
    ASSERT_TRUE(p);
    EXPECT_EQ(p.value().action.view(), "hold_wheel_drop");
    EXPECT_TRUE(p.value().drive.is_stop());
  }
  EXPECT_FALSE(rig.step(calm()));
}

TEST(ObstacleAvoidance, RepeatedHitsKeepTheDirectionAndWidenTheTurn) {
  PluginRig rig("obstacle_avoidance",
                {{"min_turn_deg", 60.0}, {"max_turn_deg", 60.0}, {"widen_deg", 45.0}});
  rig.step(with([](SensorFrame& f) { f.bump_left = true; }));
  rig.run_while(calm(), "back_off");
  const auto first_turn = rig.run_while(calm(), "rotate_cw");
  // Straight away the other side is hit (an acute corner): still clockwise, and wider.
  rig.step(with([](SensorFrame& f) { f.bump_right = true; }));
  rig.run_while(calm(), "back_off");
  EXPECT_EQ(rig.step(calm()).value().action.view(), "rotate_cw");
  const auto second_turn = rig.run_while(calm(), "rotate_cw") + 15ms;
  EXPECT_NEAR(seconds(second_turn) / seconds(first_turn + 15ms), 105.0 / 60.0, 0.15);
}

TEST(ObstacleAvoidance, AHitLongAfterTheLastChoosesItsOwnDirection) {
  PluginRig rig("obstacle_avoidance");
  rig.step(with([](SensorFrame& f) { f.bump_left = true; }));
  rig.run_while(calm(), "back_off");
  rig.run_while(calm(), "rotate_cw");
  rig.advance(10s);
  rig.step(with([](SensorFrame& f) { f.bump_right = true; }));
  rig.run_while(calm(), "back_off");
  EXPECT_EQ(rig.step(calm()).value().action.view(), "rotate_ccw");
}

TEST(ObstacleAvoidance, APreemptedManoeuvreIsAbandoned) {
  PluginRig rig("obstacle_avoidance");
  rig.step(with([](SensorFrame& f) { f.bump_left = true; }));
  EXPECT_FALSE(rig.step(calm(), true));  // it lost the last tick: docking took over
}

TEST(ObstacleAvoidance, ABumperStillPressedAfterBackingOffPushesOutForwardsNextTime) {
  PluginRig rig("obstacle_avoidance");
  const auto pinched = with([](SensorFrame& f) { f.bump_left = f.bump_right = true; });
  std::vector<std::string> actions;
  for (int i = 0; i < 600; ++i) {
    const auto p = rig.step(pinched);
    ASSERT_TRUE(p) << "no opinion at tick " << i << " with the bumper pressed";
    const std::string a(p.value().action.view());
    if (actions.empty() || actions.back() != a) actions.push_back(a);
  }
  // Backing off, then the whole turn (not restarted by the bumper still pressed), then
  // forwards: the way out of a wedge that pinches from behind.
  ASSERT_GE(actions.size(), 3u);
  EXPECT_EQ(actions[0], "back_off");
  EXPECT_THAT(actions[1], ::testing::StartsWith("rotate_"));
  EXPECT_EQ(actions[2], "push_out");
}

// A robot whose pose and encoders follow the wheel commands exactly.
struct Robot {
  double x_mm = 0, y_mm = 0, heading_rad = 0, left_mm = 0, right_mm = 0;
  SensorFrame frame(bool bump = false) const {
    auto f = calm();
    f.left_encoder_counts = test::encoder_counts(left_mm);
    f.right_encoder_counts = test::encoder_counts(right_mm);
    f.bump_left = f.bump_right = bump;
    return f;
  }
  void drive(const DriveCommand& d, double dt_s = 0.015) {
    const double mid = heading_rad + d.turn_rate_rad_s() * dt_s / 2.0;
    x_mm += d.forward_mm_s() * dt_s * std::cos(mid);
    y_mm += d.forward_mm_s() * dt_s * std::sin(mid);
    heading_rad += d.turn_rate_rad_s() * dt_s;
    left_mm += d.left_mm_s * dt_s;
    right_mm += d.right_mm_s * dt_s;
  }
};

// Hit after hit in one spot (a pocket whose every back-off and turn meets the other side)
// is being pinned: it turns round and retraces the path it came in by, out of the pocket,
// until it is retrace_mm (800) from where it was pinned, then leaves the robot to the rest.
TEST(ObstacleAvoidance, PinnedInAPocketItRetracesTheWayItCameIn) {
  PluginRig rig("obstacle_avoidance");
  Robot robot;
  for (int i = 0; i < 400; ++i) {  // driven (by another behaviour) 1.2 m east, then north
    EXPECT_FALSE(rig.step(robot.frame()));
    robot.drive(i < 200 ? DriveCommand::straight(400) : DriveCommand{420, 380});
  }
  std::optional<Proposal> p;
  for (int hit = 0; hit < 4; ++hit) {
    p = rig.step(robot.frame(true));
    for (int i = 0; i < 400 && p && p.value().action.view() != "retrace"; ++i)
      p = rig.step(robot.frame());  // the pocket: the manoeuvre moves it nowhere
    if (p && p.value().action.view() == "retrace") break;
    ASSERT_LT(hit, 3) << "no retrace after four hits in one place";
  }
  ASSERT_EQ(p.value().action.view(), "retrace");
  const double pinned_x = robot.x_mm, pinned_y = robot.y_mm;
  double furthest = 0;
  for (int i = 0; i < 2000 && p; ++i) {
    robot.drive(p.value().drive);
    furthest = std::max(furthest, std::hypot(robot.x_mm - pinned_x, robot.y_mm - pinned_y));
    p = rig.step(robot.frame());
  }
  EXPECT_FALSE(p);  // done: no opinion
  EXPECT_GT(furthest, 700.0);
  EXPECT_LT(furthest, 1000.0);
  EXPECT_LT(std::abs(robot.y_mm), 150.0);  // back along the way in, which ran along y = 0
}

// Hits far apart are no pocket: no retrace.
TEST(ObstacleAvoidance, HitsInDifferentPlacesAreNoPocket) {
  PluginRig rig("obstacle_avoidance");
  Robot robot;
  for (int hit = 0; hit < 6; ++hit) {
    auto p = rig.step(robot.frame(true));
    for (int i = 0; i < 400 && p; ++i) {
      EXPECT_NE(p.value().action.view(), "retrace");
      p = rig.step(robot.frame());
    }
    for (int i = 0; i < 100; ++i) {  // 600 mm on to the next hit
      robot.drive(DriveCommand::straight(400));
      rig.step(robot.frame());
    }
  }
}

// The cliff sensors are all in front. A drop met, then turned away from, lies behind: a
// bump then turns on the spot instead of reversing a wheel over the edge unseen (split-level
// and the Full-mode stairs: the robot was left hanging by a wheel for the rest of the trial).
TEST(ObstacleAvoidance, ABumpWithADropJustBehindTurnsWithoutBackingOff) {
  PluginRig rig("obstacle_avoidance");
  Robot robot;
  auto drop_ahead = robot.frame();
  drop_ahead.cliff_front_left = drop_ahead.cliff_front_right = true;
  ASSERT_EQ(rig.step(drop_ahead).value().action.view(), "back_off");
  for (auto p = rig.step(robot.frame()); p; p = rig.step(robot.frame()))
    robot.drive(p.value().drive);
  const double drop_x_mm = robot.x_mm + 150.0 * std::cos(robot.heading_rad);
  while (std::abs(std::remainder(robot.heading_rad, 2 * std::numbers::pi)) < 3.0) {
    robot.drive(DriveCommand::spin(100));  // turned round by another behaviour
    EXPECT_FALSE(rig.step(robot.frame()));
  }
  ASSERT_LT(std::abs(robot.x_mm - drop_x_mm), 250.0);  // the drop is just behind now
  const auto bumped = rig.step(robot.frame(true));
  ASSERT_TRUE(bumped);
  EXPECT_THAT(std::string(bumped.value().action.view()), ::testing::StartsWith("rotate_"));
  EXPECT_DOUBLE_EQ(bumped.value().drive.forward_mm_s(), 0.0);
}

// Away from any drop a bump backs off as ever, also long after a drop elsewhere.
TEST(ObstacleAvoidance, ABumpWithTheDropAheadOrFarAwayStillBacksOff) {
  PluginRig rig("obstacle_avoidance");
  Robot robot;
  auto drop_ahead = robot.frame();
  drop_ahead.cliff_front_left = true;
  rig.step(drop_ahead);
  for (auto p = rig.step(robot.frame()); p; p = rig.step(robot.frame()))
    robot.drive(p.value().drive);
  EXPECT_EQ(rig.step(robot.frame(true)).value().action.view(), "back_off");  // drop ahead
  for (auto p = rig.step(robot.frame()); p; p = rig.step(robot.frame()))
    robot.drive(p.value().drive);
  while (std::abs(std::remainder(robot.heading_rad, 2 * std::numbers::pi)) < 3.0) {
    robot.drive(DriveCommand::spin(100));
    rig.step(robot.frame());
  }
  for (int i = 0; i < 100; ++i) {  // 600 mm away from it
    robot.drive(DriveCommand::straight(400));
    rig.step(robot.frame());
  }
  EXPECT_EQ(rig.step(robot.frame(true)).value().action.view(), "back_off");
}

// An edge met at a glancing angle is still under a cliff sensor after the 40 mm back-off.
// In Safe mode a turn on the spot with a cliff seen trips the robot to Passive, and it
// stays there (nursery: 180 s between a toy and a dark rug): it backs on, straight, the way
// it came, until the sensors are clear, and only then turns away.
TEST(ObstacleAvoidance, ACliffStillSeenAfterTheBackOffIsBackedAwayFromStraightBeforeTurning) {
  PluginRig rig("obstacle_avoidance");
  Robot robot;
  const double edge_cleared_at_mm = -150.0;  // the right cliff sensor clears 150 mm back
  const auto frame = [&] {
    auto f = robot.frame();
    f.cliff_right = robot.x_mm > edge_cleared_at_mm;
    return f;
  };
  auto p = rig.step(frame());
  ASSERT_EQ(p.value().action.view(), "back_off");
  for (int i = 0; i < 400 && robot.x_mm > edge_cleared_at_mm; ++i) {
    robot.drive(p.value().drive);
    const auto f = frame();
    p = rig.step(f);
    ASSERT_TRUE(p);
    if (!f.cliff_right) break;
    if (robot.x_mm < -45.0) {
      EXPECT_EQ(p.value().action.view(), "back_from_cliff");
    }
    EXPECT_LT(p.value().drive.forward_mm_s(), 0.0);
    EXPECT_DOUBLE_EQ(p.value().drive.turn_rate_rad_s(), 0.0);  // straight: Safe mode allows it
  }
  ASSERT_LE(robot.x_mm, edge_cleared_at_mm);
  EXPECT_EQ(p.value().action.view(), "rotate_ccw");  // clear: away from the right
}

// Backing from a cliff that never clears (its edge runs on behind) stops after 400 mm.
TEST(ObstacleAvoidance, BackingFromACliffThatStaysSeenEndsAfterFourHundredMillimetres) {
  PluginRig rig("obstacle_avoidance");
  Robot robot;
  const auto frame = [&] {
    auto f = robot.frame();
    f.cliff_front_left = true;
    return f;
  };
  auto p = rig.step(frame());
  for (int i = 0; i < 1000 && p && p.value().action.view() != "rotate_cw"; ++i) {
    robot.drive(p.value().drive);
    p = rig.step(frame());
  }
  ASSERT_TRUE(p);
  EXPECT_EQ(p.value().action.view(), "rotate_cw");
  EXPECT_NEAR(robot.x_mm, -440.0, 10.0);  // the 40 mm back-off, then 400 mm more
}

TEST(ObstacleAvoidance, RefusesImpossibleTurnBounds) {
  PluginRig rig("obstacle_avoidance", {{"min_turn_deg", 90.0}, {"max_turn_deg", 30.0}});
  EXPECT_FALSE(rig.status());
}

}  // namespace
}  // namespace behave
