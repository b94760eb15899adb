// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The control thread, really threaded: what it hands over is counted when nobody takes it.
#include "behave/io/control_loop.hpp"

#include <gtest/gtest.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace behave::io {
namespace {

using namespace std::chrono_literals;

std::chrono::nanoseconds steady_now() {
  return Clock::now().time_since_epoch();
}

// Waits (bounded) for a status snapshot that satisfies `done`.
template <class Done>
bool wait_for_status(LoopChannels& channels, StatusSnapshot& status, Done done) {
  const auto deadline = Clock::now() + 20s;
  while (Clock::now() < deadline) {
    if (channels.status.take(status) && done(status)) return true;
    std::uint64_t wakes = 0;
    [[maybe_unused]] const auto n = ::read(channels.wake_io_fd, &wakes, sizeof wakes);
  }
  return false;
}

// A running loop with no behaviours. Its wake eventfd blocks, so the waits need no sleeps.
struct LoopRig {
  explicit LoopRig(std::chrono::nanoseconds period) : loop(controller, period, channels) {
    channels.wake_io_fd = ::eventfd(0, EFD_CLOEXEC);
    EXPECT_TRUE(loop.start(0, false).empty());
  }
  ~LoopRig() {
    loop.stop();
    ::close(channels.wake_io_fd);
  }
  core::Controller controller{{}, {}, steady_now};
  LoopChannels channels;
  ControlLoop loop;
};

TEST(ControlLoop, AFullOutputQueueIsCountedNotSilentlyDropped) {
  LoopRig rig(1ms);
  auto& channels = rig.channels;
  // Nobody pops the outputs: after 64 ticks the queue is full and each further tick counts.
  StatusSnapshot status;
  EXPECT_TRUE(wait_for_status(
      channels, status, [](const StatusSnapshot& s) { return s.stats.outputs_dropped >= 10; }))
      << "ticks " << status.stats.ticks;
  EXPECT_GE(status.stats.ticks, 64U + status.stats.outputs_dropped);
}

TEST(ControlLoop, RequestsAreAnsweredInTheOutputOfTheTickThatTookThem) {
  LoopRig rig(1ms);
  auto& channels = rig.channels;
  core::ControlRequest idle;
  idle.mode = core::ModeRequest::idle;
  idle.ticket = 42;
  ASSERT_TRUE(channels.requests.push(idle));
  TickOutput out;
  bool answered = false;
  const auto deadline = Clock::now() + 20s;
  while (!answered && Clock::now() < deadline) {
    while (channels.outputs.pop(out)) {
      for (const auto& reply : out.replies) {
        answered = reply.ticket == 42;
        EXPECT_EQ(reply.mode, core::DaemonMode::idle);
      }
    }
    std::uint64_t wakes = 0;
    [[maybe_unused]] const auto n = ::read(channels.wake_io_fd, &wakes, sizeof wakes);
  }
  EXPECT_TRUE(answered);
}

// A frame as the I/O thread hands one over: published, then signalled.
void land(LoopChannels& channels, TimePoint stamp) {
  SensorFrame frame;
  frame.stamp = stamp;
  frame.present.bits = 1;
  channels.frames.publish(frame);
  channels.frame_landed.notify();
}

// The period is long (2 s, so the earliest tick after another is 1 s and the deadline
// 2.004 s): each frame is ticked on as it lands, not on the deadline, and nothing else ticks.
TEST(ControlLoop, ATickFollowsEachFrameAsItLands) {
  LoopRig rig(2s);
  auto& channels = rig.channels;
  StatusSnapshot status;
  for (int frame = 1; frame <= 3; ++frame) {
    const TimePoint stamp = Clock::now();
    land(channels, stamp);
    ASSERT_TRUE(wait_for_status(channels, status,
                                [&](const StatusSnapshot& s) { return s.frame.stamp == stamp; }))
        << "frame " << frame;
    EXPECT_EQ(status.stats.frame_wakes, static_cast<std::uint64_t>(frame));
    EXPECT_EQ(status.stats.deadline_wakes, 0U);
    EXPECT_EQ(status.stats.ticks, static_cast<std::uint64_t>(frame));
  }
}

TEST(ControlLoop, WithNoFrameItTicksOnTheFixedRateDeadline) {
  LoopRig rig(1ms);
  auto& channels = rig.channels;
  StatusSnapshot status;
  EXPECT_TRUE(wait_for_status(
      channels, status, [](const StatusSnapshot& s) { return s.stats.deadline_wakes >= 20; }));
  EXPECT_EQ(status.stats.frame_wakes, 0U);
  EXPECT_EQ(status.stats.ticks, status.stats.deadline_wakes);
}

// Frames as fast as they can be made: the loop still ticks at most once per half period,
// and the frames it had no tick for are counted.
TEST(ControlLoop, AFloodOfFramesCannotSpeedTheLoopUp) {
  const auto period = 20ms;
  LoopRig rig(period);
  auto& channels = rig.channels;
  std::atomic<bool> flooding{true};
  std::thread flood([&] {
    while (flooding)
      land(channels, Clock::now());
  });
  StatusSnapshot first, last;
  EXPECT_TRUE(wait_for_status(channels, first,
                              [](const StatusSnapshot& s) { return s.stats.frame_wakes >= 1; }));
  EXPECT_TRUE(wait_for_status(channels, last, [&](const StatusSnapshot& s) {
    return s.stats.ticks >= first.stats.ticks + 10;
  }));
  flooding = false;
  flood.join();
  const auto ticks = static_cast<std::int64_t>(last.stats.ticks - first.stats.ticks);
  EXPECT_GE(last.at - first.at, ticks * (period / 2));
  EXPECT_GT(last.stats.frames_passed_over, 0U);
}

}  // namespace
}  // namespace behave::io
