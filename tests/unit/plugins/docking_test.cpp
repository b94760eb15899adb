// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The docking decision table (the `seed` strategy), one test per row, in order, with
// scripted IR frames.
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

PluginRig seed_table() {
  return PluginRig("docking", {{"strategy", std::string("seed")}});
}

std::string_view action(const std::optional<Proposal>& p) {
  return p ? p.value().action.view() : "no opinion";
}

TEST(Docking, Row1TerminatesInAnyChargingStateEvenWhenBumped) {
  auto rig = seed_table();
  auto f = ir(both, both);
  f.charging_state = ChargingState::trickle;
  f.bump_left = true;
  const auto p = rig.step(f);
  ASSERT_TRUE(p);
  EXPECT_EQ(action(p), "charging");
  EXPECT_TRUE(p.value().drive.is_stop());
}

TEST(Docking, Row2DrivesBackOnABumpWithoutASample) {
  auto rig = seed_table();
  auto f = ir(both, both);
  f.bump_right = true;
  const auto p = rig.step(f);
  EXPECT_EQ(action(p), "drive_back");
  EXPECT_LT(p.value().drive.forward_mm_s(), 0);
}

TEST(Docking, Row2DrivesBackWhenCloseWithTheWrongRotation) {
  auto rig = seed_table();
  EXPECT_EQ(action(rig.step(ir(red | 1, 0))), "drive_back");  // left sees only red, in the field
}

TEST(Docking, Row3DrivesForwardOnRedAndGreenInTheFusedSample) {
  auto rig = seed_table();
  EXPECT_EQ(action(rig.step(ir(green, red))), "no opinion");  // still sampling
  const auto p = decide(rig, ir(green, red), 2);
  EXPECT_EQ(action(p), "drive_forward");
  EXPECT_GT(p.value().drive.forward_mm_s(), 0);
}

TEST(Docking, Row3DrivesForwardAtOnceWhenCloseWithTheCorrectRotation) {
  auto rig = seed_table();
  const auto p = rig.step(ir(green | 1, red | 1));
  EXPECT_EQ(action(p), "drive_forward");
  EXPECT_LT(p.value().drive.forward_mm_s(), 100);  // slower inside the force field
}

TEST(Docking, Row3KeepsDrivingForwardWhenNothingIsDeterminedAfterForward) {
  auto rig = seed_table();
  decide(rig, ir(green, red));
  EXPECT_EQ(action(decide(rig, ir(0, 0, force_field & 0xA0))), "drive_forward");
}

TEST(Docking, Row4RotatesClockwiseWhenOnlyGreenIsSeenOnTheRight) {
  auto rig = seed_table();
  EXPECT_EQ(action(decide(rig, ir(0, green))), "rotate_cw");
}

TEST(Docking, Row5RotatesCounterClockwiseWhenOnlyRedIsSeenOnTheLeft) {
  auto rig = seed_table();
  EXPECT_EQ(action(decide(rig, ir(red, 0))), "rotate_ccw");
}

TEST(Docking, Row6RepeatsThePreviousActionWhenTheCentreWasAlreadyLost) {
  auto rig = seed_table();
  decide(rig, ir(0, green));                                     // row 4: rotate_cw
  EXPECT_EQ(action(decide(rig, ir(0, 0, green))), "rotate_cw");  // omni sees the dock, no centre
}

TEST(Docking, Row7RotatesRandomlyWhenTheCentreWasJustLostAfterAwaiting) {
  auto rig = seed_table();
  EXPECT_EQ(action(decide(rig, ir(0, 0, both))), "no opinion");  // centre on the omni only: await
  const auto p = decide(rig, ir(0, 0, green));                   // the centre is just lost
  ASSERT_TRUE(p);
  EXPECT_TRUE(p.value().action.view() == "rotate_cw" || p.value().action.view() == "rotate_ccw");
}

TEST(Docking, Row8ReversesThePreviousActionWhenTheCentreWasJustLost) {
  auto rig = seed_table();
  EXPECT_EQ(action(decide(rig, ir(0, green, both))), "rotate_cw");  // row 4, centre on the omni
  EXPECT_EQ(action(decide(rig, ir(0, 0, green))), "rotate_ccw");    // just lost: reversed
}

TEST(Docking, Row9HasNoOpinionWhenTheDockIsNotSeen) {
  auto rig = seed_table();
  EXPECT_EQ(action(decide(rig, ir(0, 0))), "no opinion");
  EXPECT_EQ(action(decide(rig, ir(130, 0))), "no opinion");  // a remote's character is no dock
}

TEST(Docking, RefusesAnUnknownStrategy) {
  PluginRig rig("docking", {{"strategy", std::string("teleport")}});
  EXPECT_FALSE(rig.status());
}

}  // namespace
}  // namespace behave
