// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The daemon's modes, and what the API may ask for.
#include <cstdint>
#include <optional>
#include <string_view>

namespace behave::core {

enum class DaemonMode : std::uint8_t {
  idle,       // robot not driven, OI Passive
  automatic,  // behaviours run ("auto")
  manual,     // drive requests from the API; behaviours marked preempts_manual still preempt
  docked,     // on powered contacts: Passive, charging, not driven
  undocking,  // asked to leave the dock: Safe, backing off
};

enum class ModeRequest : std::uint8_t { none, idle, automatic, manual, dock, undock };

// OI commands the mode manager asks the link to send.
enum class OiCommand : std::uint8_t { none, start, safe, full };

constexpr std::string_view name(DaemonMode mode) {
  switch (mode) {
    case DaemonMode::idle:
      return "idle";
    case DaemonMode::automatic:
      return "auto";
    case DaemonMode::manual:
      return "manual";
    case DaemonMode::docked:
      return "docked";
    case DaemonMode::undocking:
      return "undocking";
  }
  return "?";
}

// As the API spells it; "none" for no request.
constexpr std::string_view name(ModeRequest request) {
  switch (request) {
    case ModeRequest::idle:
      return "idle";
    case ModeRequest::automatic:
      return "auto";
    case ModeRequest::manual:
      return "manual";
    case ModeRequest::dock:
      return "dock";
    case ModeRequest::undock:
      return "undock";
    case ModeRequest::none:
      break;
  }
  return "none";
}

constexpr std::optional<DaemonMode> parse_start_mode(std::string_view text) {
  if (text == "idle") return DaemonMode::idle;
  if (text == "auto") return DaemonMode::automatic;
  if (text == "manual") return DaemonMode::manual;
  return std::nullopt;
}

constexpr std::optional<ModeRequest> parse_mode_request(std::string_view text) {
  if (text == "idle") return ModeRequest::idle;
  if (text == "auto") return ModeRequest::automatic;
  if (text == "manual") return ModeRequest::manual;
  if (text == "dock") return ModeRequest::dock;
  if (text == "undock") return ModeRequest::undock;
  return std::nullopt;
}

}  // namespace behave::core
