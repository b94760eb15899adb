// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/supervisor.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <cstring>

#include "behave/io/fatal_signals.hpp"
#include "behave/io/log.hpp"
#include "behave/oi/commands.hpp"

namespace behave::io {

Supervisor::Supervisor(asio::io_context& io, SupervisorSettings settings, const ControlLoop& loop,
                       const core::Controller& controller, SerialLink& link,
                       const std::vector<std::string>& names)
    : timer_(io),
      settings_(settings),
      loop_(loop),
      controller_(controller),
      link_(link),
      names_(names) {}

Supervisor::~Supervisor() {
  stop();
}

void Supervisor::stop() {
  running_ = false;
  stop_thread_.join();
  timer_.cancel();
}

void Supervisor::start() {
  arm();
  running_ = true;
  const auto started =
      stop_thread_.start([this] { stop_thread_body(); }, 256 * 1024, "behaved-stopper");
  if (!started) {
    spdlog::warn("{}: the I/O thread alone stops the robot on a stall", started.error());
    return;
  }
  if (settings_.control_priority <= 0) return;
  sched_param param{};
  param.sched_priority = std::min(settings_.control_priority + 1, 99);
  if (const int rc = ::pthread_setschedparam(stop_thread_.native_handle(), SCHED_FIFO, &param);
      rc != 0) {
    spdlog::warn(
        "SCHED_FIFO {} refused for the stop thread ({}): a spinning control thread "
        "could delay the stop on a single core",
        param.sched_priority, std::strerror(rc));
  }
}

bool Supervisor::overdue(std::chrono::nanoseconds* since_out) const {
  const auto heartbeat = loop_.heartbeat();
  if (heartbeat.count() == 0) return false;  // not ticked yet
  // A tick is due every period; one that has not finished `margin` periods after that is
  // overdue, whatever it is doing.
  const auto since = Clock::now().time_since_epoch() - heartbeat;
  if (since_out) *since_out = since;
  return since > settings_.period * (1 + settings_.margin_periods);
}

// Async-signal-safe work only: an atomic read, a clock, one write().
void Supervisor::stop_thread_body() {
  static constexpr unsigned char zero_drive[] = {145, 0, 0, 0, 0};
  const auto half = settings_.period / 2;
  timespec next{};
  ::clock_gettime(CLOCK_MONOTONIC, &next);
  while (running_.load()) {
    next.tv_nsec += static_cast<long>(half.count());
    while (next.tv_nsec >= 1'000'000'000) {
      next.tv_nsec -= 1'000'000'000;
      ++next.tv_sec;
    }
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) == EINTR) {
    }
    if (!overdue()) continue;
    const int fd = armed_serial_fd();
    if (fd < 0) continue;
    if (::write(fd, zero_drive, sizeof zero_drive) == static_cast<ssize_t>(sizeof zero_drive))
      ++direct_stops_;
  }
}

void Supervisor::arm() {
  timer_.expires_after(settings_.period / 2);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) return;
    check();
    arm();
  });
}

void Supervisor::check() {
  std::chrono::nanoseconds since{0};
  if (!overdue(&since)) {
    if (stalled_) spdlog::warn("control thread ticking again after a stall in '{}'", stalled_in_);
    stalled_ = false;
    return;
  }
  // Whole, at once, and again while it lasts (a lost byte must not leave the wheels turning).
  link_.send(oi::encode_drive_direct(DriveCommand::stop()));
  ++stops_written_;
  if (since > settings_.stuck_limit && settings_.on_stuck && !gave_up_) {
    gave_up_ = true;
    settings_.on_stuck(controller_.stepping());
  }
  if (stalled_) return;
  stalled_ = true;
  const int in = controller_.stepping();
  stalled_in_ = in >= 0 && static_cast<std::size_t>(in) < names_.size()
                    ? names_[static_cast<std::size_t>(in)]
                    : "";
  spdlog::error("control thread stalled{}{}: no tick for {} ms; the robot is stopped",
                stalled_in_.empty() ? "" : " in behaviour ", stalled_in_,
                std::chrono::duration_cast<std::chrono::milliseconds>(since).count());
}

}  // namespace behave::io
