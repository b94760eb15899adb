// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/control_loop.hpp"

#include "behave/io/memory_lock.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace behave::io {
namespace {

timespec to_timespec(TimePoint t) {
  const auto ns = t.time_since_epoch().count();
  return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

// steady_clock is CLOCK_MONOTONIC on Linux; the same clock stamps the frames.
std::chrono::nanoseconds monotonic_now() {
  return Clock::now().time_since_epoch();
}

// The stack a tick may use, touched before the first: its pages are resident (and locked,
// under mlockall) before any tick needs them, not faulted in during one.
[[gnu::noinline]] void prefault_stack() {
  volatile char probe[prefault_stack_bytes];
  for (std::size_t at = 0; at < sizeof probe; at += 4096)
    probe[at] = 0;
}

}  // namespace

ControlLoop::ControlLoop(core::Controller& controller, std::chrono::nanoseconds period,
                         LoopChannels& channels, std::chrono::nanoseconds frame_grace)
    : controller_(controller), period_(period), channels_(channels), frame_grace_(frame_grace) {}

ControlLoop::~ControlLoop() {
  stop();
}

std::vector<std::string> ControlLoop::start(int priority, bool lock_memory) {
  std::vector<std::string> warnings;
  MemoryLockOutcome lock;
  if (lock_memory) lock = lock_memory_within_limits(lock_headroom_bytes);
  if (!lock.warning.empty()) warnings.push_back(lock.warning);
  running_ = true;
  auto started = thread_.start([this] { run(); }, control_stack_bytes, "behaved-control");
  if (!started && lock.locked) {
    // The lock left too little to map the thread's stack: run unlocked rather than not at all.
    unlock_memory();
    warnings.push_back("control.lock_memory: " + started.error() + " with memory locked; " +
                       "unlocked it: the control thread may page-fault");
    started = thread_.start([this] { run(); }, control_stack_bytes, "behaved-control");
  }
  if (!started) throw std::runtime_error(started.error());
  if (priority > 0) {
    sched_param param{};
    param.sched_priority = priority;
    const int rc = ::pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &param);
    if (rc != 0) {
      warnings.push_back("SCHED_FIFO " + std::to_string(priority) + " refused (" +
                         std::strerror(rc) + "): the control thread runs at normal priority");
    }
  }
  return warnings;
}

void ControlLoop::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

bool ControlLoop::stop_within(std::chrono::milliseconds timeout) {
  running_ = false;
  if (!thread_.joinable()) return true;
  if (finished_future_.wait_for(timeout) != std::future_status::ready) {
    thread_.detach();
    return false;
  }
  thread_.join();
  return true;
}

void ControlLoop::run() {
  prefault_stack();
  TimePoint last_tick = Clock::now();
  TimePoint due = last_tick + period_ + frame_grace_;
  while (running_.load(std::memory_order_relaxed)) {
    const bool on_frame = wait_for_frame(last_tick, due);
    const TimePoint now = Clock::now();
    if (on_frame) {
      ++stats_.frame_wakes;
      due = now + period_ + frame_grace_;
    } else {
      ++stats_.deadline_wakes;
      const auto late = now - due;
      stats_.wake_lateness.record(late);
      if (late >= period_) {  // missed whole cycles are skipped, not run in a burst
        const auto missed = late / period_;
        stats_.missed_cycles += static_cast<std::uint64_t>(missed);
        due += missed * period_;
      }
      due += period_;
    }
    tick(now);
    if (on_frame) stats_.wake_lateness.record(now - frame_.stamp);
    last_tick = now;
    heartbeat_ns_.store(monotonic_now().count(), std::memory_order_relaxed);
  }
  finished_.set_value();
}

bool ControlLoop::wait_for_frame(TimePoint last_tick, TimePoint due) {
  const timespec earliest = to_timespec(std::min(last_tick + period_ / 2, due));
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &earliest, nullptr) == EINTR) {
  }
  return channels_.frame_landed.wait_until(frames_seen_, due);
}

void ControlLoop::swap_in_new_set() {
  // The old set goes back to the I/O thread to be destroyed (dlclose is no real-time call).
  if (retiring_ && !channels_.retired_set.push(std::move(retiring_))) return;
  std::unique_ptr<BehaviourSet> next;
  if (!channels_.next_set.pop(next)) return;
  // Moving vectors swaps pointers: no allocation here.
  *next = controller_.replace_behaviours(std::move(*next));
  if (!channels_.retired_set.push(std::move(next))) retiring_ = std::move(next);
}

void ControlLoop::tick(TimePoint now) {
  swap_in_new_set();
  // Read before the take, so that a frame landing in between is not counted as taken.
  const std::uint32_t landed = channels_.frame_landed.sequence();
  if (landed - frames_seen_ > 1) stats_.frames_passed_over += landed - frames_seen_ - 1;
  frames_seen_ = landed;
  channels_.frames.take(frame_);
  std::size_t count = 0;
  while (count < requests_.size() && channels_.requests.pop(requests_[count]))
    ++count;
  const auto started = Clock::now();
  TickOutput out;
  static_cast<core::ControlOutput&>(out) =
      controller_.step(frame_, now, std::span(requests_.data(), count));
  stats_.tick_time.record(Clock::now() - started);
  if (out.fresh) stats_.sensor_age.record(now - frame_.stamp);
  if (out.vetoed_by != core::Veto::none) ++stats_.vetoes[static_cast<std::size_t>(out.vetoed_by)];
  ++stats_.ticks;
  pose_.update(frame_, out.mode);
  // Published before the commands go to the robot (and before the output is pushed), so a
  // status read after the robot got them shows this tick (its wire counters, the last).
  publish_status(now, out);
  if (!out.commands.empty()) {
    out.on_wire = channels_.wire.try_write(out.commands);
    if (out.on_wire) out.written_at = Clock::now();
    ++(out.on_wire ? stats_.written_on_wire : stats_.handed_over);
  }
  if (!channels_.outputs.push(out)) {
    ++stats_.outputs_dropped;
  } else if (!out.on_wire && !out.commands.empty()) {
    channels_.wire.handed_over();
  }
  const std::uint64_t one = 1;
  [[maybe_unused]] const auto written = ::write(channels_.wake_io_fd, &one, sizeof one);
}

void ControlLoop::publish_status(TimePoint now, const core::ControlOutput& out) {
  snapshot_.at = now;
  snapshot_.wall_at = std::chrono::system_clock::now();
  snapshot_.pose = pose_.pose();
  snapshot_.output = out;
  snapshot_.frame = frame_;
  const auto behaviours = controller_.behaviours();
  snapshot_.behaviour_count = std::min(behaviours.size(), max_reported_behaviours);
  for (std::size_t i = 0; i < snapshot_.behaviour_count; ++i) {
    const auto& b = behaviours[i];
    auto& s = snapshot_.behaviours[i];
    s.enabled = b.enabled();
    s.quarantined = b.quarantined();
    s.won = b.won_last_tick();
    s.proposed = b.last_proposal().has_value();
    s.action = s.proposed ? b.last_proposal()->action : Label{};
    const auto reason = b.quarantine_reason();
    const auto n = std::min(reason.size(), s.quarantine_reason.size() - 1);
    std::memcpy(s.quarantine_reason.data(), reason.data(), n);
    s.quarantine_reason[n] = '\0';
    s.steps = b.stats().steps;
    s.held_bytes = b.stats().held_bytes;
    s.last_step = b.stats().last;
    s.max_step = b.stats().max;
    s.mean_step = b.stats().steps ? b.stats().total / static_cast<std::int64_t>(b.stats().steps)
                                  : std::chrono::nanoseconds(0);
  }
  snapshot_.stats = stats_;
  channels_.status.publish(snapshot_);
}

}  // namespace behave::io
