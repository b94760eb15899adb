// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/drive_command.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace behave {
namespace {

TEST(DriveCommand, StraightRadiusDrivesBothWheelsAtTheVelocity) {
  EXPECT_EQ(DriveCommand::from_velocity_radius(200, radius_straight_mm),
            DriveCommand::straight(200));
  EXPECT_EQ(DriveCommand::from_velocity_radius(-150, radius_straight_alt_mm),
            DriveCommand::straight(-150));
}

TEST(DriveCommand, SpinRadiiTurnInPlaceWithTheRightWheelForwardForCounterClockwise) {
  const auto ccw = DriveCommand::from_velocity_radius(100, radius_spin_ccw_mm);
  EXPECT_DOUBLE_EQ(ccw.right_mm_s, 100);
  EXPECT_DOUBLE_EQ(ccw.left_mm_s, -100);
  const auto cw = DriveCommand::from_velocity_radius(100, radius_spin_cw_mm);
  EXPECT_DOUBLE_EQ(cw.right_mm_s, -100);
  EXPECT_DOUBLE_EQ(cw.left_mm_s, 100);
  EXPECT_GT(ccw.turn_rate_rad_s(), 0);
  EXPECT_LT(cw.turn_rate_rad_s(), 0);
}

TEST(DriveCommand, PositiveRadiusTurnsLeftWithTheOuterWheelFaster) {
  const auto arc = DriveCommand::from_velocity_radius(200, 500);
  EXPECT_NEAR(arc.left_mm_s, 200 * (500 - 117.5) / 500, 1e-9);
  EXPECT_NEAR(arc.right_mm_s, 200 * (500 + 117.5) / 500, 1e-9);
  EXPECT_NEAR(arc.forward_mm_s(), 200, 1e-9);
  // ω = v / R
  EXPECT_NEAR(arc.turn_rate_rad_s(), 200.0 / 500.0, 1e-9);
}

TEST(DriveCommand, RadiusAndVelocityAreClampedAsTheRobotDoes) {
  const auto wide = DriveCommand::from_velocity_radius(900, 50000);
  EXPECT_NEAR(wide.forward_mm_s(), 500, 1e-9);
  EXPECT_NEAR(wide.turn_rate_rad_s(), 500.0 / 2000.0, 1e-9);
  EXPECT_EQ(clamp_radius_mm(-2500), -2000);
  EXPECT_EQ(clamp_radius_mm(radius_spin_cw_mm), radius_spin_cw_mm);
}

TEST(DriveCommand, ClampedLimitsEachWheelAndTurnsNonFiniteIntoStop) {
  EXPECT_EQ((DriveCommand{600, -700}.clamped(300)), (DriveCommand{300, -300}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE((DriveCommand{nan, 10}.is_finite()));
  EXPECT_TRUE((DriveCommand{nan, 10}.clamped(300).is_stop()));
}

}  // namespace
}  // namespace behave
