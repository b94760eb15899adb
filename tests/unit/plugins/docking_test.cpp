// The docking decision table, one test per row, in order, with scripted IR frames.
#include <gtest/gtest.h>

#include "support/plugin_rig.hpp"

namespace behave {
namespace {

using test::PluginRig;

constexpr std::uint8_t green = 164, red = 168, both = 172, force_field = 161;

SensorFrame ir(std::uint8_t left, std::uint8_t right, std::uint8_t omni = 0) {
  auto f = test::frame_at(TimePoint{});
  f.ir_left = {left};
  f.ir_right = {right};
  f.ir_omni = {omni};
  return f;
}

// Steps `samples` frames (one decision) and returns the last proposal.
std::optional<Proposal> decide(PluginRig& rig, const SensorFrame& f, int samples = 3) {
  std::optional<Proposal> p;
  for (int i = 0; i < samples; ++i)
    p = rig.step(f);
  return p;
}

std::string_view action(const std::optional<Proposal>& p) {
  return p ? p->action.view() : "no opinion";
}

TEST(Docking, Row1TerminatesInAnyChargingStateEvenWhenBumped) {
  PluginRig rig("docking");
  auto f = ir(both, both);
  f.charging_state = ChargingState::trickle;
  f.bump_left = true;
  const auto p = rig.step(f);
  EXPECT_EQ(action(p), "charging");
  EXPECT_TRUE(p->drive.is_stop());
}

TEST(Docking, Row2DrivesBackOnABumpWithoutASample) {
  PluginRig rig("docking");
  auto f = ir(both, both);
  f.bump_right = true;
  const auto p = rig.step(f);
  EXPECT_EQ(action(p), "drive_back");
  EXPECT_LT(p->drive.forward_mm_s(), 0);
}

TEST(Docking, Row2DrivesBackWhenCloseWithTheWrongRotation) {
  PluginRig rig("docking");
  EXPECT_EQ(action(rig.step(ir(red | 1, 0))), "drive_back");  // left sees only red, in the field
}

TEST(Docking, Row3DrivesForwardOnRedAndGreenInTheFusedSample) {
  PluginRig rig("docking");
  EXPECT_EQ(action(rig.step(ir(green, red))), "no opinion");  // still sampling
  const auto p = decide(rig, ir(green, red), 2);
  EXPECT_EQ(action(p), "drive_forward");
  EXPECT_GT(p->drive.forward_mm_s(), 0);
}

TEST(Docking, Row3DrivesForwardAtOnceWhenCloseWithTheCorrectRotation) {
  PluginRig rig("docking");
  const auto p = rig.step(ir(green | 1, red | 1));
  EXPECT_EQ(action(p), "drive_forward");
  EXPECT_LT(p->drive.forward_mm_s(), 100);  // slower inside the force field
}

TEST(Docking, Row3KeepsDrivingForwardWhenNothingIsDeterminedAfterForward) {
  PluginRig rig("docking");
  decide(rig, ir(green, red));
  EXPECT_EQ(action(decide(rig, ir(0, 0, force_field & 0xA0))), "drive_forward");
}

TEST(Docking, Row4RotatesClockwiseWhenOnlyGreenIsSeenOnTheRight) {
  PluginRig rig("docking");
  EXPECT_EQ(action(decide(rig, ir(0, green))), "rotate_cw");
}

TEST(Docking, Row5RotatesCounterClockwiseWhenOnlyRedIsSeenOnTheLeft) {
  PluginRig rig("docking");
  EXPECT_EQ(action(decide(rig, ir(red, 0))), "rotate_ccw");
}

TEST(Docking, Row6RepeatsThePreviousActionWhenTheCentreWasAlreadyLost) {
  PluginRig rig("docking");
  decide(rig, ir(0, green));                                     // row 4: rotate_cw
  EXPECT_EQ(action(decide(rig, ir(0, 0, green))), "rotate_cw");  // omni sees the dock, no centre
}

TEST(Docking, Row7RotatesRandomlyWhenTheCentreWasJustLostAfterAwaiting) {
  PluginRig rig("docking");
  EXPECT_EQ(action(decide(rig, ir(0, 0, both))), "no opinion");  // centre on the omni only: await
  const auto p = decide(rig, ir(0, 0, green));                   // the centre is just lost
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->action.view() == "rotate_cw" || p->action.view() == "rotate_ccw");
}

TEST(Docking, Row8ReversesThePreviousActionWhenTheCentreWasJustLost) {
  PluginRig rig("docking");
  EXPECT_EQ(action(decide(rig, ir(0, green, both))), "rotate_cw");  // row 4, centre on the omni
  EXPECT_EQ(action(decide(rig, ir(0, 0, green))), "rotate_ccw");    // just lost: reversed
}

TEST(Docking, Row9HasNoOpinionWhenTheDockIsNotSeen) {
  PluginRig rig("docking");
  EXPECT_EQ(action(decide(rig, ir(0, 0))), "no opinion");
  EXPECT_EQ(action(decide(rig, ir(130, 0))), "no opinion");  // a remote's character is no dock
}

TEST(Docking, RefusesAnUnknownStrategy) {
  PluginRig rig("docking", {{"strategy", std::string("teleport")}});
  EXPECT_FALSE(rig.status());
}

}  // namespace
}  // namespace behave

namespace behave {
namespace {

PluginRig homing() {
  return PluginRig("docking", {{"strategy", std::string("homing")}});
}

TEST(DockingHoming, FacesTheEmitterOnTheSpotWhenOneSideReceiverSeesItFarOut) {
  auto rig = homing();
  const auto p = rig.step(ir(green, 0, green));
  EXPECT_EQ(action(p), "face_dock_ccw");
  EXPECT_GT(p->drive.turn_rate_rad_s(), 0);
  EXPECT_EQ(p->drive.forward_mm_s(), 0);
}

TEST(DockingHoming, DrivesAtTheDockAndArcsTowardsTheCentreStrip) {
  auto rig = homing();
  const auto on_red_side = rig.step(ir(both, both, red));  // omni: only red, the dock's left
  EXPECT_EQ(action(on_red_side), "home_to_centre");
  EXPECT_GT(on_red_side->drive.forward_mm_s(), 0);
  EXPECT_GT(on_red_side->drive.turn_rate_rad_s(), 0);  // to the robot's left
  const auto centred = rig.step(ir(both, both, both));
  EXPECT_EQ(action(centred), "home_on_centre");
  EXPECT_EQ(centred->drive.turn_rate_rad_s(), 0);
}

TEST(DockingHoming, CloseInItKeepsRollingWhenOnlyOneSideReceiverSeesTheEmitter) {
  auto rig = homing();
  const auto p = rig.step(ir(0, red | 1, both | 1));
  EXPECT_GT(p->drive.forward_mm_s(), 0);
  EXPECT_LT(p->drive.turn_rate_rad_s(), 0);  // towards the right receiver's side
}

TEST(DockingHoming, ABumpBacksOffForItsTime) {
  auto rig = homing();
  auto bumped = ir(both, both, both);
  bumped.bump_left = true;
  EXPECT_EQ(action(rig.step(bumped)), "drive_back");
  EXPECT_EQ(action(rig.step(ir(both, both, both))), "drive_back");  // still backing off
}

TEST(DockingHoming, LosingTheDockEndsTheAttemptAfterAGrace) {
  auto rig = homing();
  rig.step(ir(both, both, both));
  EXPECT_EQ(action(rig.step(ir(0, 0))), "home_on_centre");  // a dropped character
  for (int i = 0; i < 80; ++i)
    rig.step(ir(0, 0));
  EXPECT_EQ(action(rig.step(ir(0, 0))), "no opinion");
}

TEST(DockingHoming, TerminatesWhenCharging) {
  auto rig = homing();
  auto f = ir(both, both, both);
  f.charging_state = ChargingState::full_charging;
  EXPECT_EQ(action(rig.step(f)), "charging");
}

}  // namespace
}  // namespace behave
