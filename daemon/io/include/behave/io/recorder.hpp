// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The daemon's side of a recording (docs/recording.md): every byte read from the robot,
// every command written to it (by the link or by the control thread), each tick's decision
// and each API change taken, encoded as records for the API's recording clients. On the
// I/O thread; while nobody records it encodes nothing.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "behave/core/api_request.hpp"
#include "behave/io/control_loop.hpp"
#include "behave/oi/recording.hpp"

namespace behave::io {

// An API change as a request record's text: its JSON without the id.
std::string request_text(const core::ApiRequest& request);

class Recorder {
 public:
  // Flushed at once past this many bytes, not only at the next tick.
  static constexpr std::size_t flush_bytes = 16 * 1024;

  bool active() const { return active_; }
  void set_active(bool active);

  void from_robot(std::span<const std::uint8_t> bytes, TimePoint at);
  void to_robot(std::span<const std::uint8_t> command, TimePoint at);
  void decision(const core::ControlOutput& out, const std::vector<std::string>& names,
                TimePoint at);
  void request(const core::ApiRequest& request, TimePoint at);

  bool has_pending() const { return !pending_.empty(); }
  bool full() const { return pending_.size() >= flush_bytes; }
  // The records since the last take, in order.
  std::vector<std::uint8_t> take();

 private:
  void add(oi::RecordKind kind, TimePoint at, std::span<const std::uint8_t> payload);
  bool active_ = false;
  std::vector<std::uint8_t> pending_;
};

}  // namespace behave::io
