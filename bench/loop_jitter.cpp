// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Control-loop wake jitter: the daemon's real ControlLoop (three behaviours, frames published
// every 15 ms by a feeder thread as the I/O thread would) beside a bare clock_nanosleep
// loop at the same period, in the same run. Prints p50/p99/max lateness of both, in µs.
//   bench_loop_jitter [seconds]
#include <sys/eventfd.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "behave/core/controller.hpp"
#include "behave/io/control_loop.hpp"
#include "three_behaviours.hpp"

namespace {

using namespace behave;
using namespace std::chrono_literals;

timespec to_timespec(TimePoint t) {
  const auto ns = t.time_since_epoch().count();
  return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

// The reference: nothing but absolute sleeps at the period.
core::Histogram bare_loop(std::chrono::seconds duration, std::chrono::nanoseconds period) {
  core::Histogram lateness;
  TimePoint deadline = Clock::now() + period;
  const auto end = Clock::now() + duration;
  while (deadline < end) {
    const auto wake = to_timespec(deadline);
    ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr);
    lateness.record(Clock::now() - deadline);
    deadline += period;
  }
  return lateness;
}

void print(const char* name, const core::Histogram& h) {
  std::printf("%-28s samples %6llu  p50 %8.0f us  p99 %8.0f us  max %8lld us\n", name,
              static_cast<unsigned long long>(h.count()), h.quantile_us(0.5), h.quantile_us(0.99),
              static_cast<long long>(h.max().count() / 1000));
}

}  // namespace

int main(int argc, char** argv) {
  const auto seconds = std::chrono::seconds(argc > 1 ? std::atoi(argv[1]) : 30);
  const auto period = 15ms;
  core::Controller controller({}, bench::three_behaviours(), bench::steady_now);
  io::LoopChannels channels;
  channels.wake_io_fd = ::eventfd(0, EFD_NONBLOCK);
  io::ControlLoop loop(controller, period, channels);
  for (const auto& w : loop.start(50, true))
    std::printf("note: %s\n", w.c_str());

  std::atomic<bool> feeding{true};
  std::thread feeder([&] {  // the I/O thread's part: a frame every 15 ms, outputs drained
    SensorFrame frame;
    frame.oi_mode = OiMode::safe;
    frame.present.bits = ~std::uint64_t{0};
    TimePoint next = Clock::now();
    io::TickOutput out;
    std::uint64_t wakes;
    while (feeding) {
      next += period;
      const auto wake = to_timespec(next);
      ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr);
      frame.stamp = Clock::now();
      channels.frames.publish(frame);
      channels.frame_landed.notify();
      while (channels.outputs.pop(out)) {
      }
      [[maybe_unused]] auto n = ::read(channels.wake_io_fd, &wakes, sizeof wakes);
    }
  });
  const auto bare = bare_loop(seconds, period);
  loop.stop();
  feeding = false;
  feeder.join();
  io::StatusSnapshot status;
  channels.status.take(status);
  std::printf("control period 15 ms, %lld s, both loops running at once\n",
              static_cast<long long>(seconds.count()));
  print("bare clock_nanosleep loop", bare);
  print("behaved control loop (frame)", status.stats.wake_lateness);
  print("  Controller::step time", status.stats.tick_time);
  print("  sensor age at decision", status.stats.sensor_age);
  std::printf("  missed cycles %llu of %llu ticks; woken by a frame %llu, by the deadline %llu\n",
              static_cast<unsigned long long>(status.stats.missed_cycles),
              static_cast<unsigned long long>(status.stats.ticks),
              static_cast<unsigned long long>(status.stats.frame_wakes),
              static_cast<unsigned long long>(status.stats.deadline_wakes));
}
