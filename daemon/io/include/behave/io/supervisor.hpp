// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Watches the control thread from the I/O thread. When no tick has finished for
// `margin_periods` past its deadline (a behaviour that loops, blocks or sleeps in step), it
// writes a zero drive itself and repeats it every half period while the tick is overdue, so
// the robot never keeps a command nobody is deciding any more. It names the behaviour that
// was in step; STATUS shows `control: stalled`, and the systemd watchdog stops being fed
// (Housekeeping reads the same heartbeat). Past the stuck limit it hands over to on_stuck.
//
// The stop itself does not wait for the I/O thread: under SCHED_FIFO a control thread that
// spins can starve every normal thread on its core. A small thread of its own, one real-time
// priority above the control thread, checks the heartbeat every half period and writes the
// zero drive straight to the serial descriptor (as the fatal-signal handler does).
#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "behave/core/controller.hpp"
#include "behave/io/asio.hpp"
#include "behave/io/control_loop.hpp"
#include "behave/io/serial_link.hpp"
#include "behave/io/thread.hpp"

namespace behave::io {

struct SupervisorSettings {
  std::chrono::nanoseconds period{std::chrono::milliseconds(15)};
  int margin_periods = 2;
  // A tick stuck this long will not come back: on_stuck is called (once) with the index of
  // the behaviour in step (-1: none), to stop the robot, record it and end the process.
  std::chrono::nanoseconds stuck_limit{std::chrono::seconds(1)};
  std::function<void(int behaviour)> on_stuck;
  int control_priority = 0;  // the control thread's SCHED_FIFO priority (0: none)
};

class Supervisor {
 public:
  Supervisor(asio::io_context& io, SupervisorSettings settings, const ControlLoop& loop,
             const core::Controller& controller, SerialLink& link,
             const std::vector<std::string>& names);
  void start();  // returns warnings in the log if the stop thread cannot be real-time
  ~Supervisor();
  // Ends the stop thread (an orderly shutdown, once the control thread has ended).
  void stop();

  bool stalled() const { return stalled_; }
  // The behaviour that was in step when the stall began ("" if none was).
  const std::string& stalled_in() const { return stalled_in_; }
  std::uint64_t stops_written() const { return stops_written_; }
  std::uint64_t direct_stops_written() const { return direct_stops_.load(); }

 private:
  void arm();
  void check();
  bool overdue(std::chrono::nanoseconds* since = nullptr) const;
  void stop_thread_body();

  asio::steady_timer timer_;
  SupervisorSettings settings_;
  const ControlLoop& loop_;
  const core::Controller& controller_;
  SerialLink& link_;
  const std::vector<std::string>& names_;
  bool stalled_ = false;
  bool gave_up_ = false;
  std::string stalled_in_;
  std::uint64_t stops_written_ = 0;
  Thread stop_thread_;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> direct_stops_{0};
};

}  // namespace behave::io
