// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// USB serial adapters buffer up to 16 ms by default; the Create 2 cable's FTDI chip can be
// told 1 ms through sysfs: /sys/bus/usb-serial/devices/TTY/latency_timer, where TTY is the
// device's real name once links are followed (/dev/create2 -> ttyUSB0).
#include <filesystem>
#include <string>

namespace behave::io {

inline const std::filesystem::path usb_serial_devices{"/sys/bus/usb-serial/devices"};

enum class LatencyTimer { absent, already_1ms, set_to_1ms, not_writable };

struct LatencyTimerResult {
  LatencyTimer outcome = LatencyTimer::absent;
  std::filesystem::path file;  // the sysfs file it read (or looked for)
  int was_ms = 0;              // what it held before
};

// Sets `device`'s latency timer to 1 ms unless it already is; nothing if it has none (not
// an FTDI adapter, or not a USB serial device at all).
LatencyTimerResult set_latency_timer_1ms(const std::string& device,
                                         const std::filesystem::path& devices = usb_serial_devices);

}  // namespace behave::io
