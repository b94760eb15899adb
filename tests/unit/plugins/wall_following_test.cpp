#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../../plugins/wall_following/pid.hpp"
#include "support/plugin_rig.hpp"

namespace behave {
namespace {

using test::PluginRig;
using namespace std::chrono_literals;

SensorFrame side_signal(std::uint16_t right, std::uint16_t left = 0) {
  auto f = test::frame_at(TimePoint{});
  f.light_bump_right_signal = right;
  f.light_bump_left_signal = left;
  return f;
}

TEST(Pid, ProportionalIntegralAndDerivativeOnTheMeasurement) {
  plugins::Pid pid({2.0, 1.0, 0.5, 10.0, 100.0});
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0, 0.1), 2.0 + 0.1);  // no derivative on the first call
  // The setpoint jumps: no derivative kick, only P and I change.
  const double out = pid.update(5.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(out, 2.0 * 5.0 + 1.0 * (0.1 + 0.5));
  // The measurement moves by +1 in 0.1 s: the derivative opposes it by kd * 10.
  EXPECT_DOUBLE_EQ(pid.update(5.0, 1.0, 0.1), 2.0 * 4.0 + 1.0 * (0.6 + 0.4) - 0.5 * 10.0);
}

TEST(Pid, OutputAndIntegralAreClampedAndResetClearsThem) {
  plugins::Pid pid({1.0, 1.0, 0.0, 0.5, 2.0});
  for (int i = 0; i < 100; ++i)
    pid.update(100.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.5);
  EXPECT_DOUBLE_EQ(pid.update(100.0, 0.0, 0.1), 2.0);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
}

TEST(Pid, ClosedLoopOnAToyPlantSettlesAtTheSetpoint) {
  plugins::Pid pid({2.0, 1.0, 0.1, 5.0, 10.0});
  double y = 0.0;  // a first-order plant: dy/dt = u - y
  for (int i = 0; i < 2000; ++i)
    y += (pid.update(1.0, y, 0.01) - y) * 0.01;
  EXPECT_NEAR(y, 1.0, 0.01);
}

TEST(WallFollowing, TurnsTowardsAFarWallAndAwayFromANearOneOnTheRight) {
  PluginRig far_rig("wall_following");
  const auto toward = far_rig.step(side_signal(200));
  ASSERT_TRUE(toward);
  EXPECT_EQ(toward->action.view(), "follow_wall");
  EXPECT_LT(toward->drive.turn_rate_rad_s(), 0);  // clockwise, to the right wall
  PluginRig near_rig("wall_following");
  EXPECT_GT(near_rig.step(side_signal(2000))->drive.turn_rate_rad_s(), 0);
}

TEST(WallFollowing, TheLeftSideMirrorsTheRight) {
  PluginRig rig("wall_following", {{"side", std::string("left")}});
  EXPECT_GT(rig.step(side_signal(0, 200))->drive.turn_rate_rad_s(), 0);  // counter-clockwise
}

TEST(WallFollowing, AWallAheadTurnsAwayFromTheFollowedSide) {
  PluginRig rig("wall_following");
  auto f = side_signal(700);
  f.light_bump_centre_left_signal = 1500;
  const auto p = rig.step(f);
  EXPECT_EQ(p->action.view(), "turn_from_wall");
  EXPECT_GT(p->drive.turn_rate_rad_s(), 0);
}

TEST(WallFollowing, SeeksStraightAheadWhenNoWallIsSeenForLong) {
  PluginRig rig("wall_following", {{"seek_after_s", 2.0}});
  rig.step(side_signal(700));
  std::optional<Proposal> p;
  for (int i = 0; i < 100; ++i)
    p = rig.step(side_signal(0));  // 1.5 s without a wall
  EXPECT_EQ(p->action.view(), "follow_wall");
  for (int i = 0; i < 40; ++i)
    p = rig.step(side_signal(0));
  EXPECT_EQ(p->action.view(), "seek_wall");
  EXPECT_TRUE(p->drive.left_mm_s == p->drive.right_mm_s && p->drive.left_mm_s > 0);
}

TEST(WallFollowing, TurningBackAndForthIsBrokenByAnEscapeTurn) {
  PluginRig rig("wall_following");
  std::optional<Proposal> p;
  bool escaped = false;
  for (int i = 0; i < 200 && !escaped; ++i) {
    p = rig.step(side_signal(i % 6 < 3 ? 3000 : 0));  // too near, too far, near, far ...
    escaped = p->action.view() == "escape_corner";
  }
  EXPECT_TRUE(escaped);
  EXPECT_GT(p->drive.turn_rate_rad_s(), 0);  // away from the right wall
}

TEST(WallFollowing, RefusesAnUnknownSide) {
  PluginRig rig("wall_following", {{"side", std::string("up")}});
  EXPECT_FALSE(rig.status());
}

}  // namespace
}  // namespace behave
