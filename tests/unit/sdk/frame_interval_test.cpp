// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/frame_interval.hpp"

#include <gtest/gtest.h>

namespace behave {
namespace {

using namespace std::chrono_literals;

SensorFrame stamped(std::chrono::nanoseconds at) {
  SensorFrame f;
  f.stamp = TimePoint(at);
  return f;
}

TEST(FrameInterval, WholeFramesAreTheIntervalRoundedToTheStreamsFramesAtLeastOne) {
  EXPECT_EQ(whole_frames(15ms), 1);
  EXPECT_EQ(whole_frames(14'400us), 1);
  EXPECT_EQ(whole_frames(22'400us), 1);  // late by under half a frame: still the next one
  EXPECT_EQ(whole_frames(22'600us), 2);
  EXPECT_EQ(whole_frames(1ms), 1);  // two frames that one read completed
  EXPECT_EQ(whole_frames(30'600us), 2);
  EXPECT_EQ(whole_frames(0ns), 0);
  EXPECT_EQ(whole_frames(-5ms), 0);
}

TEST(FrameInterval, TheRobotsFramesSetTheIntervalWhateverTheTicksPeriod) {
  FrameInterval interval;
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s), 15ms), 0.0);  // the first
  // The tick woke 9 ms late and the next 6 ms after it: the frames were 15 ms apart.
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 15ms), 24ms), 0.015);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 30ms + 200us), 6ms), 0.015);
  // A frame passed over counts; the same frame again is no time at all.
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 60ms), 30ms), 0.030);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 60ms), 15ms), 0.0);
  interval.reset();
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 75ms), 15ms), 0.0);
}

TEST(FrameInterval, FramesWithoutStampsFallBackOnTheTicksPeriod) {
  FrameInterval interval;
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(SensorFrame{}, 16ms), 0.015);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(SensorFrame{}, 31ms), 0.030);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(SensorFrame{}, 0ns), 0.0);
}

}  // namespace
}  // namespace behave
