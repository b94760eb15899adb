// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Changes asked for through the API, carried to the control thread by value with a ticket,
// and the control thread's answer to each: applied, or refused and why, with the state that
// resulted. The policy (what may be asked when) lives here, in the core, once.
#include <array>
#include <chrono>
#include <cstdint>
#include <string_view>

#include "behave/core/modes.hpp"
#include "behave/drive_command.hpp"

namespace behave::core {

struct ControlRequest {
  // locate: play a short chirp, so that someone can find the robot (it does not move).
  enum class Kind : std::uint8_t { mode, enable, disable, drive, locate };
  Kind kind = Kind::mode;
  ModeRequest mode = ModeRequest::none;  // mode
  int behaviour = -1;                    // enable/disable: index in priority order
  DriveCommand drive;                    // drive
  // drive: how long it lasts; negative = as long as the dead-man allows. Never longer.
  std::chrono::nanoseconds drive_for{-1};
  std::uint32_t ticket = 0;  // the I/O side's, echoed in the reply
};

enum class Refusal : std::uint8_t {
  none,
  docked_only_undock,  // on the dock only undock is taken
  not_docked,          // undock while not on the dock
  not_manual,          // a drive outside manual mode
  no_such_behaviour,
};

constexpr std::string_view explain(Refusal refusal) {
  switch (refusal) {
    case Refusal::none:
      return "";
    case Refusal::docked_only_undock:
      return "the robot is docked and charging: only undock is taken";
    case Refusal::not_docked:
      return "the robot is not docked";
    case Refusal::not_manual:
      return "not in manual mode; ask for mode manual first";
    case Refusal::no_such_behaviour:
      return "no such behaviour";
  }
  return "?";
}

struct RequestReply {
  std::uint32_t ticket = 0;
  Refusal refusal = Refusal::none;
  DaemonMode mode = DaemonMode::idle;  // the mode after the tick that took the request
  int behaviour = -1;                  // enable/disable: which, and whether it is now enabled
  bool enabled = false;
};

// At most this many requests are taken per tick; the rest wait for the next.
inline constexpr std::size_t max_requests_per_tick = 16;

class ReplyList {
 public:
  static constexpr std::size_t capacity = max_requests_per_tick;
  void push(const RequestReply& reply) {
    if (size_ < capacity) replies_[size_++] = reply;
  }
  RequestReply* begin() { return replies_.data(); }
  RequestReply* end() { return replies_.data() + size_; }
  const RequestReply* begin() const { return replies_.data(); }
  const RequestReply* end() const { return replies_.data() + size_; }
  std::size_t size() const { return size_; }

 private:
  std::array<RequestReply, capacity> replies_{};
  std::size_t size_ = 0;
};

}  // namespace behave::core
