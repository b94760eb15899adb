// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The control thread: wakes as each proven frame lands (a fixed-rate deadline stands in for a
// frame that is late or missing), takes the newest frame and requests without blocking,
// steps the Controller, and hands the result to the I/O thread. It never allocates, locks,
// logs or throws in steady state.
#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <vector>

#include "behave/core/controller.hpp"
#include "behave/core/dock_pose.hpp"
#include "behave/core/histogram.hpp"
#include "behave/io/frame_signal.hpp"
#include "behave/io/mailbox.hpp"
#include "behave/io/robot_wire.hpp"
#include "behave/io/thread.hpp"

namespace behave::io {

inline constexpr std::size_t max_reported_behaviours = 16;
// The control thread's stack: the controller and the shipped behaviours use a few KiB; a
// plugin gets the rest. Explicit, because mlockall locks all of it.
inline constexpr std::size_t control_stack_bytes = 1 << 20;
// Of which this much is made resident before the first tick (memory is locked as it is
// touched): many times what the shipped behaviours use.
inline constexpr std::size_t prefault_stack_bytes = 128 << 10;
// What mlockall must leave unlocked-but-lockable for the mappings that follow it (thread
// stacks, the API's buffers, a reload's plugins).
inline constexpr std::size_t lock_headroom_bytes = 32 << 20;

struct BehaviourStatus {
  bool enabled = false;
  bool quarantined = false;
  bool won = false;
  bool proposed = false;
  Label action;
  std::array<char, 128> quarantine_reason{};
  std::uint64_t steps = 0;
  std::chrono::nanoseconds last_step{0};
  std::chrono::nanoseconds max_step{0};
  std::chrono::nanoseconds mean_step{0};
  std::int64_t held_bytes = 0;  // what its steps kept on the heap, in all
};

struct LoopStats {
  std::uint64_t ticks = 0;
  std::uint64_t missed_cycles = 0;
  std::uint64_t frame_wakes = 0;         // ticks woken by a frame as it landed
  std::uint64_t deadline_wakes = 0;      // ticks with no frame in time: the fixed-rate fallback
  std::uint64_t written_on_wire = 0;     // ticks whose commands the control thread wrote itself
  std::uint64_t handed_over = 0;         // ticks whose commands it left to the I/O thread
  std::uint64_t frames_passed_over = 0;  // landed, then replaced by a newer before any tick
  std::uint64_t outputs_dropped = 0;     // the I/O thread fell 64 ticks behind (never expected)
  std::array<std::uint64_t, core::veto_kinds> vetoes{};  // ticks the safety filter changed, by kind
  core::Histogram wake_lateness;  // each wake against what woke it: the frame or the deadline
  core::Histogram tick_time;      // Controller::step
  core::Histogram sensor_age;     // frame age when the decision was taken
};

// What the API and the notify STATUS line show; values, no strings.
struct StatusSnapshot {
  TimePoint at{};
  std::chrono::system_clock::time_point wall_at{};  // the same instant, for STATUS's "time"
  core::Pose pose;                                  // from the encoders, the dock its origin
  core::ControlOutput output;
  SensorFrame frame;
  std::size_t behaviour_count = 0;
  std::array<BehaviourStatus, max_reported_behaviours> behaviours{};
  LoopStats stats;
};

using BehaviourSet = std::vector<core::GuardedBehaviour>;

// A tick's output as it reaches the I/O thread: its commands already on the wire, written by
// the control thread, or left for the I/O thread to write.
struct TickOutput : core::ControlOutput {
  bool on_wire = false;
  TimePoint written_at{};
};

struct LoopChannels {
  LatestValue<SensorFrame> frames;                          // I/O → control
  FrameSignal frame_landed;                                 // I/O → control, after each frame
  SpscQueue<core::ControlRequest, 64> requests;             // I/O → control
  SpscQueue<TickOutput, 64> outputs;                        // control → I/O
  RobotWire wire;                                           // both: the serial descriptor
  LatestValue<StatusSnapshot> status;                       // control → I/O
  SpscQueue<std::unique_ptr<BehaviourSet>, 2> next_set;     // I/O → control: a reload
  SpscQueue<std::unique_ptr<BehaviourSet>, 2> retired_set;  // control → I/O: to destroy there
  int wake_io_fd = -1;  // eventfd the control thread writes after pushing outputs
};

class ControlLoop {
 public:
  // A tick follows each frame as it lands, but never sooner than half a period after the
  // last (a flood of frames cannot speed the loop up). With no frame by a period and
  // `frame_grace` after the last tick it ticks anyway, and then every period until frames
  // come again: the loop stays phase-locked to the robot's stream and fixed-rate without it.
  ControlLoop(core::Controller& controller, std::chrono::nanoseconds period, LoopChannels& channels,
              std::chrono::nanoseconds frame_grace = std::chrono::milliseconds(4));
  ~ControlLoop();

  // Starts the thread; asks for SCHED_FIFO at `priority` (0: don't) and mlockall (where
  // RLIMIT_MEMLOCK allows it). What it could not get is returned as warnings: the loop runs
  // anyway. Throws only if no thread can be started at all.
  std::vector<std::string> start(int priority, bool lock_memory);
  void stop();
  // Asks the thread to end and waits at most `timeout` for it; false if it did not (a
  // behaviour that never returns): the thread is then left to the process's exit.
  bool stop_within(std::chrono::milliseconds timeout);

  // Monotonic time of the last completed tick, for the watchdog.
  std::chrono::nanoseconds heartbeat() const {
    return std::chrono::nanoseconds(heartbeat_ns_.load());
  }

 private:
  void run();
  // Sleeps until a frame lands or `due`; true if a frame woke it.
  bool wait_for_frame(TimePoint last_tick, TimePoint due);
  void tick(TimePoint now);
  void swap_in_new_set();
  void publish_status(TimePoint now, const core::ControlOutput& out);

  core::Controller& controller_;
  std::chrono::nanoseconds period_;
  LoopChannels& channels_;
  std::chrono::nanoseconds frame_grace_;
  std::uint32_t frames_seen_ = 0;  // the signal's sequence when the last frame was taken
  Thread thread_;
  std::promise<void> finished_;
  std::future<void> finished_future_ = finished_.get_future();
  std::atomic<bool> running_{false};
  std::atomic<std::int64_t> heartbeat_ns_{0};
  SensorFrame frame_;
  std::array<core::ControlRequest, core::max_requests_per_tick> requests_{};
  std::unique_ptr<BehaviourSet> retiring_;  // waiting for room in retired_set
  LoopStats stats_;
  StatusSnapshot snapshot_;
  core::DockPose pose_;
};

}  // namespace behave::io
