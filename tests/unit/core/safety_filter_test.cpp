// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The safety filter after arbitration: each veto, and what stays allowed.
#include "behave/core/safety_filter.hpp"

#include <gtest/gtest.h>

#include "support/core_fixtures.hpp"

namespace behave::core {
namespace {

using test::at;
using test::frame_at;
using namespace std::chrono_literals;

const DriveCommand forward = DriveCommand::straight(200);
const DriveCommand back = DriveCommand::straight(-100);
const DriveCommand spin_ccw = DriveCommand::spin(100);  // turns left
const DriveCommand spin_cw = DriveCommand::spin(-100);  // turns right

TEST(SafetyFilter, AClearFrameChangesNothing) {
  SafetyFilter filter;
  const auto r = filter.apply(frame_at(at(0ms)), forward, at(0ms));
  EXPECT_EQ(r.drive, forward);
  EXPECT_EQ(r.veto, Veto::none);
}

TEST(SafetyFilter, AWheelDropStopsEverything) {
  SafetyFilter filter;
  auto f = frame_at(at(0ms));
  f.wheel_drop_right = true;
  for (const auto& d : {forward, back, spin_ccw}) {
    const auto r = filter.apply(f, d, at(0ms));
    EXPECT_TRUE(r.drive.is_stop());
    EXPECT_EQ(r.veto, Veto::wheel_drop);
  }
}

TEST(SafetyFilter, ALeftCliffForbidsForwardAndTurningLeftButNotBackingOrTurningRight) {
  SafetyFilter filter;
  auto f = frame_at(at(0ms));
  f.cliff_front_left = true;
  EXPECT_EQ(filter.apply(f, forward, at(0ms)).veto, Veto::cliff);
  EXPECT_EQ(filter.apply(f, spin_ccw, at(0ms)).veto, Veto::cliff);
  EXPECT_EQ(filter.apply(f, back, at(0ms)).drive, back);
  EXPECT_EQ(filter.apply(f, spin_cw, at(0ms)).drive, spin_cw);
}

TEST(SafetyFilter, ARightCliffIsTheMirror) {
  SafetyFilter filter;
  auto f = frame_at(at(0ms));
  f.cliff_right = true;
  EXPECT_EQ(filter.apply(f, spin_cw, at(0ms)).veto, Veto::cliff);
  EXPECT_EQ(filter.apply(f, spin_ccw, at(0ms)).drive, spin_ccw);
}

TEST(SafetyFilter, CliffsOnBothSidesAllowOnlyStraightBack) {
  SafetyFilter filter;
  auto f = frame_at(at(0ms));
  f.cliff_left = f.cliff_right = true;
  EXPECT_EQ(filter.apply(f, spin_cw, at(0ms)).veto, Veto::cliff);
  EXPECT_EQ(filter.apply(f, spin_ccw, at(0ms)).veto, Veto::cliff);
  EXPECT_EQ(filter.apply(f, back, at(0ms)).drive, back);
}

TEST(SafetyFilter, TheCliffHoldsUntilClearForTheHoldTime) {
  SafetyFilter filter({500ms, 100});
  auto f = frame_at(at(0ms));
  f.cliff_left = true;
  filter.apply(f, back, at(0ms));
  const auto clear = frame_at(at(15ms));
  EXPECT_EQ(filter.apply(clear, forward, at(400ms)).veto, Veto::cliff);
  EXPECT_EQ(filter.apply(clear, forward, at(510ms)).veto, Veto::none);
}

TEST(SafetyFilter, ABumpCapsForwardWheelsAtTheCreepSpeedSoDockingCanStillPush) {
  SafetyFilter filter({500ms, 100});
  auto f = frame_at(at(0ms));
  f.bump_left = true;
  const auto fast = filter.apply(f, forward, at(0ms));
  EXPECT_EQ(fast.veto, Veto::bump);
  EXPECT_EQ(fast.drive, DriveCommand::straight(100));
  const auto creep = DriveCommand::straight(60);  // docking's close-in speed
  EXPECT_EQ(filter.apply(f, creep, at(0ms)).drive, creep);
  EXPECT_EQ(filter.apply(f, creep, at(0ms)).veto, Veto::none);
  EXPECT_EQ(filter.apply(f, back, at(0ms)).drive, back);
}

}  // namespace
}  // namespace behave::core
