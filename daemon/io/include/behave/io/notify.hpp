// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// sd_notify(3) without libsystemd: a datagram to $NOTIFY_SOCKET. A no-op when not run by
// systemd.
#include <chrono>
#include <optional>
#include <string>

namespace behave::io {

class Notifier {
 public:
  Notifier();  // reads NOTIFY_SOCKET and WATCHDOG_USEC
  ~Notifier();
  Notifier(const Notifier&) = delete;
  Notifier& operator=(const Notifier&) = delete;

  bool enabled() const { return fd_ >= 0; }
  void ready() { send("READY=1"); }
  void status(const std::string& text) { send("STATUS=" + text); }
  void watchdog() { send("WATCHDOG=1"); }
  void stopping() { send("STOPPING=1"); }
  void reloading() { send("RELOADING=1"); }
  // How often systemd wants WATCHDOG=1, if it does.
  std::optional<std::chrono::microseconds> watchdog_interval() const { return watchdog_; }

 private:
  void send(const std::string& message);
  int fd_ = -1;
  std::string path_;
  std::optional<std::chrono::microseconds> watchdog_;
};

}  // namespace behave::io
