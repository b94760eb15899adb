// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// One request line of the socket API (api/PROTOCOL.md), parsed and checked. Pure, so it is
// unit-tested and fuzzed on its own.
#include <chrono>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "behave/core/modes.hpp"
#include "behave/core/requests.hpp"
#include "behave/result.hpp"

namespace behave::core {

inline constexpr int protocol_major = 1;
inline constexpr int protocol_minor = 2;  // 1: record, STATUS time/frame_age_ms/pose; 2: locate

// Bounds on the numbers a request may carry (beyond them a request is refused, not clamped,
// except the watch rate, which is clamped into what the daemon serves).
inline constexpr double max_request_wheel_speed_mm_s = 500;  // the OI's own limit
inline constexpr double max_drive_for_s = 60;                // the dead-man caps it further
inline constexpr double max_request_rate_hz = 1000;
inline constexpr double min_watch_rate_hz = 0.1;

struct ApiRequest {
  enum class Kind { status, watch, mode, enable, disable, drive, reload, stats, record, locate };
  Kind kind = Kind::status;
  ModeRequest mode = ModeRequest::none;  // mode
  std::string name;                      // enable, disable
  double left_mm_s = 0, right_mm_s = 0;  // drive
  std::optional<double> for_s;           // drive: how long (capped by the dead-man timeout)
  bool watch_on = true;                  // watch
  double rate_hz = 1.0;                  // watch
  bool record_on = true;                 // record
  std::string id;                        // echoed back when given, to match replies

  // Whether the request changes something (and so needs a permitted peer).
  bool changes() const {
    return kind == Kind::mode || kind == Kind::enable || kind == Kind::disable ||
           kind == Kind::drive || kind == Kind::reload || kind == Kind::locate;
  }
};

std::string_view name(ApiRequest::Kind kind);

// Errors say what was wrong with the line, for the ERROR reply.
Result<ApiRequest> parse_api_request(std::string_view line);

// A change as the control thread takes it, with the behaviour named by its index in
// priority order. Errors name the behaviours there are. The daemon's API and the replay of
// a recording both convert here, so a replay asks the controller exactly what the API did.
// Reload and the read-only kinds are not control requests.
Result<ControlRequest> to_control_request(const ApiRequest& request,
                                          std::span<const std::string> behaviour_names);

// The line's "id" if it has a valid one, for an ERROR reply to a line that failed otherwise.
std::string request_id(std::string_view line);

}  // namespace behave::core
