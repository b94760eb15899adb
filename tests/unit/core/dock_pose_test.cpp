// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// STATUS's pose: dead reckoning from the wheel encoders, with the dock as its origin.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "behave/core/dock_pose.hpp"
#include "behave/geometry.hpp"

namespace behave::core {
namespace {

using namespace std::chrono_literals;

// Frames 15 ms apart, as the robot streams them, with the encoders moved by whole millimetres.
class Wheels {
 public:
  SensorFrame roll(double left_mm, double right_mm, std::chrono::nanoseconds after = 15ms) {
    left_mm_ += left_mm;
    right_mm_ += right_mm;
    at_ += after;
    SensorFrame f;
    f.stamp = at_;
    f.left_encoder_counts = counts(left_mm_);
    f.right_encoder_counts = counts(right_mm_);
    return f;
  }

 private:
  static std::uint16_t counts(double mm) {
    const auto c = static_cast<std::int64_t>(std::lround(mm / create2::mm_per_encoder_count));
    return static_cast<std::uint16_t>(c & 0xffff);  // the robot's counters wrap
  }
  double left_mm_ = 0.0, right_mm_ = 0.0;
  TimePoint at_ = TimePoint{} + 1s;
};

// The wheel travel that turns the robot by `deg` in place, on each wheel.
double spin_mm(double deg) {
  return deg * std::numbers::pi / 180.0 * create2::wheelbase_mm / 2.0;
}

TEST(DockPose, DrivingStraightMovesItAheadOnTheHeadingItStartedOn) {
  Wheels wheels;
  DockPose pose;
  pose.update(wheels.roll(0, 0), DaemonMode::automatic);
  for (int i = 0; i < 100; ++i)
    pose.update(wheels.roll(5, 5), DaemonMode::automatic);
  const auto p = pose.pose();
  EXPECT_NEAR(p.x_mm, 500.0, 1.0);
  EXPECT_NEAR(p.y_mm, 0.0, 0.5);
  EXPECT_NEAR(p.heading_deg, 0.0, 0.2);
  EXPECT_FALSE(p.from_dock);  // it has not docked: the origin is where the daemon started
}

TEST(DockPose, AQuarterTurnLeftThenAMetreEndsAMetreToTheLeft) {
  Wheels wheels;
  DockPose pose;
  pose.update(wheels.roll(0, 0), DaemonMode::automatic);
  for (int i = 0; i < 10; ++i)
    pose.update(wheels.roll(-spin_mm(9), spin_mm(9)), DaemonMode::automatic);
  EXPECT_NEAR(pose.pose().heading_deg, 90.0, 0.5);
  for (int i = 0; i < 100; ++i)
    pose.update(wheels.roll(10, 10), DaemonMode::automatic);
  EXPECT_NEAR(pose.pose().x_mm, 0.0, 10.0);
  EXPECT_NEAR(pose.pose().y_mm, 1000.0, 2.0);
}

TEST(DockPose, TheHeadingIsWrappedToPlusOrMinusHalfATurn) {
  Wheels wheels;
  DockPose pose;
  pose.update(wheels.roll(0, 0), DaemonMode::automatic);
  for (int i = 0; i < 30; ++i)  // 270 degrees anticlockwise: -90
    pose.update(wheels.roll(-spin_mm(9), spin_mm(9)), DaemonMode::automatic);
  EXPECT_NEAR(pose.pose().heading_deg, -90.0, 1.0);
  for (int i = 0; i < 50; ++i)  // 450 clockwise from there: half a turn, not -540
    pose.update(wheels.roll(spin_mm(9), -spin_mm(9)), DaemonMode::automatic);
  EXPECT_NEAR(std::abs(pose.pose().heading_deg), 180.0, 1.0);
  EXPECT_LE(std::abs(pose.pose().heading_deg), 180.0);
}

TEST(DockPose, OnTheDockThePoseIsResetAndTheDockIsTheOrigin) {
  Wheels wheels;
  DockPose pose;
  pose.update(wheels.roll(0, 0), DaemonMode::automatic);
  for (int i = 0; i < 100; ++i)
    pose.update(wheels.roll(7, 5), DaemonMode::automatic);
  ASSERT_GT(pose.pose().x_mm, 100.0);
  pose.update(wheels.roll(1, 1), DaemonMode::docked);
  EXPECT_EQ(pose.pose().x_mm, 0.0);
  EXPECT_EQ(pose.pose().y_mm, 0.0);
  EXPECT_EQ(pose.pose().heading_deg, 0.0);
  EXPECT_TRUE(pose.pose().from_dock);
  for (int i = 0; i < 20; ++i)  // undocking backs straight off: behind the dock's origin
    pose.update(wheels.roll(-10, -10), DaemonMode::undocking);
  EXPECT_NEAR(pose.pose().x_mm, -200.0, 1.0);
  EXPECT_NEAR(pose.pose().y_mm, 0.0, 0.5);
  EXPECT_TRUE(pose.pose().from_dock);
}

TEST(DockPose, AFrameAlreadyCountedIsNotCountedAgain) {
  Wheels wheels;
  DockPose pose;
  pose.update(wheels.roll(0, 0), DaemonMode::automatic);
  const auto frame = wheels.roll(100, 100);
  for (int tick = 0; tick < 5; ++tick)  // ticks without a new frame see the same one
    pose.update(frame, DaemonMode::automatic);
  EXPECT_NEAR(pose.pose().x_mm, 100.0, 1.0);
}

TEST(DockPose, AfterAGapInTheFramesThePoseHoldsInsteadOfJumping) {
  Wheels wheels;
  DockPose pose;
  pose.update(wheels.roll(0, 0), DaemonMode::automatic);
  pose.update(wheels.roll(100, 100), DaemonMode::automatic);
  // The link was down for 2 s; the robot was power-cycled and its counts are anywhere.
  pose.update(wheels.roll(5000, -3000, 2s), DaemonMode::automatic);
  EXPECT_NEAR(pose.pose().x_mm, 100.0, 1.0);
  EXPECT_NEAR(pose.pose().heading_deg, 0.0, 0.2);
  pose.update(wheels.roll(50, 50), DaemonMode::automatic);  // and counts again from there
  EXPECT_NEAR(pose.pose().x_mm, 150.0, 1.0);
}

TEST(DockPose, NoFrameYetIsTheOrigin) {
  DockPose pose;
  pose.update(SensorFrame{}, DaemonMode::idle);  // unstamped: no frame has arrived
  EXPECT_EQ(pose.pose().x_mm, 0.0);
  EXPECT_EQ(pose.pose().heading_deg, 0.0);
}

}  // namespace
}  // namespace behave::core
