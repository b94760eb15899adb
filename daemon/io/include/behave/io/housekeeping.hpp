// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The I/O thread's periodic chores: feed the systemd watchdog only while the control loop
// keeps ticking, and keep a docked, Passive robot awake with a BRC pulse.
#include <chrono>

#include "behave/core/modes.hpp"
#include "behave/io/asio.hpp"
#include "behave/io/control_loop.hpp"
#include "behave/io/notify.hpp"
#include "behave/io/serial_link.hpp"

namespace behave::io {

struct HousekeepingSettings {
  std::chrono::nanoseconds period{std::chrono::milliseconds(15)};  // the control period
  std::chrono::duration<double> keep_awake{60.0};                  // 0 = no BRC pulse
  std::string device;                                              // for the warning
};

class Housekeeping {
 public:
  Housekeeping(asio::io_context& io, HousekeepingSettings settings, Notifier& notifier,
               const ControlLoop& loop, SerialLink& link);
  void start();
  void set_mode(core::DaemonMode mode) { mode_ = mode; }

 private:
  void arm();
  void feed_watchdog(Clock::time_point now);
  void keep_awake(Clock::time_point now);

  asio::steady_timer timer_;
  HousekeepingSettings settings_;
  Notifier& notifier_;
  const ControlLoop& loop_;
  SerialLink& link_;
  core::DaemonMode mode_ = core::DaemonMode::idle;
  Clock::time_point last_watchdog_{};
  Clock::time_point last_brc_{};
  bool brc_warned_ = false;
};

}  // namespace behave::io
