// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/housekeeping.hpp"

#include "behave/io/log.hpp"

namespace behave::io {

using namespace std::chrono_literals;

Housekeeping::Housekeeping(asio::io_context& io, HousekeepingSettings settings, Notifier& notifier,
                           const ControlLoop& loop, SerialLink& link)
    : timer_(io), settings_(std::move(settings)), notifier_(notifier), loop_(loop), link_(link) {}

void Housekeeping::start() {
  arm();
}

void Housekeeping::arm() {
  timer_.expires_after(100ms);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) return;
    const auto now = Clock::now();
    feed_watchdog(now);
    keep_awake(now);
    arm();
  });
}

// WATCHDOG=1 only while the control loop keeps ticking.
void Housekeeping::feed_watchdog(Clock::time_point now) {
  const auto interval = notifier_.watchdog_interval();
  if (!interval) return;
  const auto age = now.time_since_epoch() - loop_.heartbeat();
  if (age < 4 * settings_.period + 50ms && now - last_watchdog_ >= *interval / 2) {
    notifier_.watchdog();
    last_watchdog_ = now;
  }
}

void Housekeeping::keep_awake(Clock::time_point now) {
  if (mode_ != core::DaemonMode::docked || settings_.keep_awake.count() <= 0) return;
  if (now - last_brc_ < settings_.keep_awake) return;
  last_brc_ = now;
  if (!link_.pulse_brc() && !brc_warned_) {
    brc_warned_ = true;
    spdlog::warn("cannot pulse BRC through RTS on {}: a docked robot may fall asleep",
                 settings_.device);
  }
}

}  // namespace behave::io
