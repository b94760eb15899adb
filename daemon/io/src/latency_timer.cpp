// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/latency_timer.hpp"

#include <fstream>

namespace behave::io {

LatencyTimerResult set_latency_timer_1ms(const std::string& device,
                                         const std::filesystem::path& devices) {
  LatencyTimerResult result;
  std::error_code ec;
  const auto real = std::filesystem::canonical(device, ec);
  if (ec) return result;
  result.file = devices / real.filename() / "latency_timer";
  if (!std::filesystem::exists(result.file, ec)) return result;
  if (std::ifstream(result.file) >> result.was_ms && result.was_ms == 1) {
    result.outcome = LatencyTimer::already_1ms;  // the udev rule did it
    return result;
  }
  std::ofstream out(result.file);
  out << "1\n";
  out.flush();
  result.outcome = out ? LatencyTimer::set_to_1ms : LatencyTimer::not_writable;
  return result;
}

}  // namespace behave::io
