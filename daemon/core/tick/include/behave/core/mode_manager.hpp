// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Owns the daemon's mode and the robot's OI mode (DESIGN.md, "OI mode ownership"): Safe or
// Full to drive, Passive on the dock so the robot charges, re-entering Safe after a hazard
// clears, and resuming docking if the contacts are lost without an undock request.
#include <chrono>
#include <optional>

#include "behave/core/events.hpp"
#include "behave/core/evidence.hpp"
#include "behave/core/modes.hpp"
#include "behave/core/requests.hpp"
#include "behave/drive_command.hpp"
#include "behave/sensor_frame.hpp"

namespace behave::core {

struct ModePolicy {
  OiMode drive_mode = OiMode::safe;                                   // safe, or full by config
  std::chrono::nanoseconds oi_retry{std::chrono::milliseconds(250)};  // between mode commands
  double undock_speed_mm_s = 100.0;
  std::chrono::nanoseconds undock_time{std::chrono::milliseconds(1500)};
  DaemonMode after_undock = DaemonMode::idle;
  // Dock contacts, a wheel drop and a new OI mode count once this many consecutive fresh
  // frames agree (3 = 45 ms). Stopping never waits for them.
  int evidence_frames = 3;
};

struct ModeDecision {
  DaemonMode mode = DaemonMode::idle;
  OiCommand oi_command = OiCommand::none;
  bool may_drive = false;       // the robot is in the drive mode and nothing holds it
  bool behaviours_run = false;  // auto or manual: the behaviours are stepped
  bool undock_drive = false;    // drive `undock` instead of any proposal
  DriveCommand undock;
};

// Powered contacts or charging: the robot is on its dock.
bool on_dock_contacts(const SensorFrame& frame);

class ModeManager {
 public:
  ModeManager(ModePolicy policy, DaemonMode start_mode);

  // A mode asked for through the API, applied at once or refused. On the dock only undock
  // is taken: anything else would stop the charge or roll the robot off.
  Refusal request(ModeRequest request, bool on_contacts, TimePoint now, EventList& events);
  ModeDecision update(const SensorFrame& frame, bool fresh, TimePoint now, EventList& events);
  DaemonMode mode() const { return mode_; }

 private:
  void change(DaemonMode mode, EventList& events);
  // The command that brings `reported` to `wanted`, at most once per oi_retry.
  OiCommand steer(std::optional<OiMode> reported, OiMode wanted, TimePoint now);
  ModeDecision drive_modes(const SensorFrame& frame, TimePoint now, EventList& events);
  std::optional<ModeDecision> undock(TimePoint now, EventList& events);
  ModeDecision on_dock(TimePoint now, EventList& events);

  ModePolicy policy_;
  DaemonMode mode_;
  TimePoint last_oi_command_{};
  bool sent_once_ = false;
  TimePoint undock_started_{};
  bool holding_ = false;
  DaemonMode before_docked_ = DaemonMode::idle;  // what contact lost returns to
  Evidence<bool> contacts_;
  Evidence<bool> wheel_dropped_;
  // Unknown until N frames in a row show one OI mode, and nothing is commanded while it is:
  // the serial link sent Start and the drive mode itself, and a guess of Off would send
  // Start again, out of Safe.
  Evidence<std::optional<OiMode>> oi_mode_;
};

}  // namespace behave::core
