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

// On a loaded host the I/O thread reads a frame late and the next on time. Against the
// schedule each is one frame on: the old stamp-to-stamp count made them two and then one,
// and the wall follower's derivative took half its value for a frame (a replay into behaved
// differed from the lockstep run by 43 mm/s in one frame with no frame passed over).
TEST(FrameInterval, AFrameReadLateByMostOfAFrameIsStillTheNextOne) {
  FrameInterval interval;
  interval.seconds_since_last(stamped(100s), 15ms);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 15ms), 15ms), 0.015);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 30ms + 13ms), 28ms), 0.015);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 45ms), 2ms), 0.015);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 60ms + 200us), 15ms), 0.015);
  // A frame that never came counts, even when the next one is read late or early.
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 90ms + 5ms), 35ms), 0.030);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 135ms - 1ms), 39ms), 0.045);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(stamped(100s + 150ms), 16ms), 0.015);
}

// The robot's clock and the host's differ by up to a few hundred ppm: over an hour of frames,
// each is still one frame after the one before, whichever clock runs fast.
TEST(FrameInterval, TheScheduleFollowsARobotClockFastOrSlow) {
  for (const auto period : {15ms - 6us, 15ms + 6us}) {
    FrameInterval interval;
    interval.seconds_since_last(stamped(100s), period);
    int not_one = 0;
    for (int i = 1; i <= 240'000; ++i)
      not_one += interval.seconds_since_last(stamped(100s + i * period), period) != 0.015;
    EXPECT_EQ(not_one, 0) << "frames " << period.count() << " ns apart";
  }
}

TEST(FrameInterval, FramesWithoutStampsFallBackOnTheTicksPeriod) {
  FrameInterval interval;
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(SensorFrame{}, 16ms), 0.015);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(SensorFrame{}, 31ms), 0.030);
  EXPECT_DOUBLE_EQ(interval.seconds_since_last(SensorFrame{}, 0ns), 0.0);
}

}  // namespace
}  // namespace behave
