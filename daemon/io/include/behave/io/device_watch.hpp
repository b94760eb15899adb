// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Waits for an absent serial device to appear: an inotify watch on its directory (or, when
// that is gone too, on the nearest directory that exists, e.g. /dev/serial once by-id/ has
// been removed), so a replug is seen at once however long the cable was out. Only events
// that name the next component of the device's path count; the rest of /dev is ignored.
#include <array>
#include <filesystem>
#include <functional>
#include <string>

#include "behave/io/asio.hpp"

namespace behave::io {

class DeviceWatch {
 public:
  using Appeared = std::function<void()>;
  explicit DeviceWatch(asio::io_context& io);
  ~DeviceWatch();
  DeviceWatch(const DeviceWatch&) = delete;
  DeviceWatch& operator=(const DeviceWatch&) = delete;

  // Calls `appeared` once, on the I/O thread, when something that may be the device is
  // created, moved in or changes its attributes (udev's chmod), or at once if `device`
  // already exists when the watch is in place (so no appearance falls between a failed open
  // and the watch). False if inotify cannot be had: the caller polls instead.
  bool arm(const std::string& device, Appeared appeared);
  void cancel();
  bool armed() const { return watch_ >= 0; }

 private:
  void read();
  void on_events(std::size_t bytes);
  void fire();

  asio::io_context& io_;
  asio::posix::stream_descriptor inotify_;
  int watch_ = -1;
  std::string awaited_name_;  // the entry in the watched directory that leads to the device
  Appeared appeared_;
  std::uint64_t generation_ = 0;
  alignas(8) std::array<char, 4096> buffer_{};
};

// The nearest existing directory on the way to `device` and the name in it that leads
// there: for /dev/serial/by-id/usb-X when by-id/ is gone, {"/dev/serial", "by-id"}.
struct WatchPoint {
  std::filesystem::path directory;
  std::string name;
};
WatchPoint watch_point(const std::filesystem::path& device);

}  // namespace behave::io
