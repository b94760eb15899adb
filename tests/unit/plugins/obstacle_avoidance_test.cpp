#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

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

TEST(ObstacleAvoidance, RefusesImpossibleTurnBounds) {
  PluginRig rig("obstacle_avoidance", {{"min_turn_deg", 90.0}, {"max_turn_deg", 30.0}});
  EXPECT_FALSE(rig.status());
}

}  // namespace
}  // namespace behave
