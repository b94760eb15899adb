// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The docking plugin's reversal guard against wheels as the Create 2's are: speed changes
// limited by an acceleration, encoders that count in the commanded direction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "docking/reversal_guard.hpp"
#include "support/core_fixtures.hpp"

namespace behave::plugins {
namespace {

constexpr double tick_s = 0.015, accel_mm_s2 = 2000.0;

struct Wheel {
  double speed_mm_s = 0.0, travel_mm = 0.0, counted_mm = 0.0;
  void run(double commanded_mm_s) {
    const double change =
        std::clamp(commanded_mm_s - speed_mm_s, -accel_mm_s2 * tick_s, accel_mm_s2 * tick_s);
    speed_mm_s += change;
    const double moved = speed_mm_s * tick_s;
    travel_mm += moved;
    counted_mm += (commanded_mm_s < 0 ? -1.0 : 1.0) * std::abs(moved);  // not quadrature
  }
};

struct Robot {
  Wheel left, right;
  DriveCommand last;
  SensorFrame frame() const {
    auto f = test::frame_at(TimePoint{});
    f.requested_left_velocity_mm_s = static_cast<std::int16_t>(last.left_mm_s);
    f.requested_right_velocity_mm_s = static_cast<std::int16_t>(last.right_mm_s);
    f.left_encoder_counts = test::encoder_counts(left.counted_mm);
    f.right_encoder_counts = test::encoder_counts(right.counted_mm);
    return f;
  }
  void drive(const DriveCommand& d) {
    last = d;
    left.run(d.left_mm_s);
    right.run(d.right_mm_s);
  }
  // Heading the encoders report minus the heading turned, in degrees.
  double encoder_error_deg() const {
    const double counted = right.counted_mm - left.counted_mm;
    const double turned = right.travel_mm - left.travel_mm;
    return (counted - turned) / create2::wheelbase_mm * 180.0 / std::numbers::pi;
  }
};

// Spins one way for a second, then asks for the other way for a second; the encoder
// heading's error at the end, with the guard between the asking and the wheels or not.
double reversal_error_deg(bool guarded, double first_left, double first_right) {
  Robot robot;
  ReversalGuard guard;
  for (int tick = 0; tick < 134; ++tick) {
    const bool second = tick >= 67;
    const DriveCommand wanted =
        second ? DriveCommand::spin(-100) : DriveCommand{first_left, first_right};
    std::optional<Proposal> p = Proposal{wanted, "turn"};
    if (guarded) p = guard.apply(p, robot.frame());
    robot.drive(p->drive);
  }
  return robot.encoder_error_deg();
}

TEST(ReversalGuard, ASpinReversedAtOnceLeavesTheEncoderHeadingDegreesOff) {
  EXPECT_GT(std::abs(reversal_error_deg(false, -120, 120)), 2.0);
}

TEST(ReversalGuard, HeldUntilTheWheelsStopTheEncoderHeadingStaysTrue) {
  EXPECT_LT(std::abs(reversal_error_deg(true, -120, 120)), 0.2);
  // From driving forward into a spin: one wheel reverses.
  EXPECT_GT(std::abs(reversal_error_deg(false, 300, 300)), 5.0);
  EXPECT_LT(std::abs(reversal_error_deg(true, 300, 300)), 0.2);
}

TEST(ReversalGuard, NoReversalOrNoRequestedVelocitiesPassTheProposalThrough) {
  ReversalGuard guard;
  auto f = test::frame_at(TimePoint{});
  f.requested_left_velocity_mm_s = -100;
  f.requested_right_velocity_mm_s = 100;
  guard.apply(std::nullopt, f);
  f.left_encoder_counts = static_cast<std::uint16_t>(f.left_encoder_counts - 5);
  f.right_encoder_counts = static_cast<std::uint16_t>(f.right_encoder_counts + 5);
  const auto same_way = guard.apply(Proposal{DriveCommand::spin(60), "turn"}, f);
  EXPECT_EQ(same_way->drive.left_mm_s, -60);
  f.present = {};  // a stream without packets 41 and 42
  const auto unknown = guard.apply(Proposal{DriveCommand::spin(-60), "turn"}, f);
  EXPECT_EQ(unknown->drive.left_mm_s, 60);
}

TEST(ReversalGuard, AWheelThatWillNotStopIsLetGoAfterAFewTicks) {
  ReversalGuard guard;
  auto f = test::frame_at(TimePoint{});
  f.requested_left_velocity_mm_s = -100;
  f.requested_right_velocity_mm_s = 100;
  int held = 0;
  for (int tick = 0; tick < 40; ++tick) {
    f.left_encoder_counts = static_cast<std::uint16_t>(f.left_encoder_counts - 5);    // still
    f.right_encoder_counts = static_cast<std::uint16_t>(f.right_encoder_counts + 5);  // turning
    const auto p = guard.apply(Proposal{DriveCommand::spin(-60), "turn"}, f);
    if (tick > 0 && p->drive.left_mm_s != 60) ++held;
  }
  EXPECT_GT(held, 0);
  EXPECT_LE(held, 20);
}

}  // namespace
}  // namespace behave::plugins
