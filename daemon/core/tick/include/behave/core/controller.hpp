// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// One control tick, pure: the newest sensor frame, the time and the API's requests in; the
// tick's whole effect on the robot out, as complete OI commands, with events and one reply
// per request. Deterministic for a given frame sequence, clock and seed. The daemon, the
// tests and the simulator's lockstep runner all call it and only send what it returns.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "behave/core/arbiter.hpp"
#include "behave/core/events.hpp"
#include "behave/core/guarded_behaviour.hpp"
#include "behave/core/mode_manager.hpp"
#include "behave/core/requests.hpp"
#include "behave/core/safety_filter.hpp"
#include "behave/oi/command.hpp"

namespace behave::core {

struct ControllerConfig {
  ModePolicy modes;
  SafetyPolicy safety;
  DaemonMode start_mode = DaemonMode::automatic;
  double max_wheel_speed_mm_s = 350.0;
  std::chrono::nanoseconds stale_after{std::chrono::milliseconds(60)};      // 4 stream periods
  std::chrono::nanoseconds manual_timeout{std::chrono::milliseconds(500)};  // the dead-man
  // Not driving, a stop is repeated every this many ticks in case one was lost on the wire.
  int idle_stop_every_ticks = 16;
  std::uint64_t seed = 1;
};

struct ControlOutput {
  oi::CommandList commands;  // what the robot is sent this tick, in order, each whole
  DaemonMode mode = DaemonMode::idle;
  bool send_drive = false;  // the robot is in Safe/Full and `drive` is among the commands
  DriveCommand drive;
  int winner = -1;              // the behaviour in control, -1 if none
  Label action;                 // its action, or "manual", "undock", "stop"
  Veto vetoed_by = Veto::none;  // the safety filter changed the drive, and why
  bool fresh = false;           // the frame was fresh enough to act on
  TimePoint frame_stamp{};      // when the frame it acted on arrived (sense-to-act latency)
  EventList events;
  ReplyList replies;               // one per request taken this tick
  bool new_behaviour_set = false;  // the first tick of a set swapped in by a reload
};

class Controller {
 public:
  // `clock` times each step in CPU time; `wall_clock`, if given, is the monotonic clock the
  // frames are stamped with: it times steps in wall time and ages the frame once they return.
  Controller(ControllerConfig config, std::vector<GuardedBehaviour> behaviours, NowFn clock,
             NowFn wall_clock = nullptr);

  ControlOutput step(const SensorFrame& frame, TimePoint now,
                     std::span<const ControlRequest> requests = {});
  // Counts what each step keeps on the heap against the behaviours' memory budgets.
  void meter_held_bytes(HeldBytesFn held) { held_bytes_ = held; }

  std::span<GuardedBehaviour> behaviours() { return behaviours_; }
  std::span<const GuardedBehaviour> behaviours() const { return behaviours_; }
  // Swaps in a new behaviour set at a tick boundary; returns the old one (to be destroyed
  // off the control thread).
  std::vector<GuardedBehaviour> replace_behaviours(std::vector<GuardedBehaviour> next);
  DaemonMode mode() const { return modes_.mode(); }
  // The behaviour in step right now (-1: none), safe to read from another thread.
  int stepping() const { return stepping_.load(std::memory_order_relaxed); }
  const ControllerConfig& config() const { return config_; }

 private:
  void take(std::span<const ControlRequest> requests, bool on_contacts, TimePoint now,
            ControlOutput& out);
  RequestReply apply(const ControlRequest& request, bool on_contacts, TimePoint now,
                     EventList& events);
  DriveCommand choose_drive(const ModeDecision& decision, const SensorFrame& frame, TimePoint now,
                            std::chrono::nanoseconds period, bool same_frame, ControlOutput& out);
  void add_commands(const ModeDecision& decision, ControlOutput& out);
  void report_quarantines(EventList& events);
  void set_running(bool running);

  ControllerConfig config_;
  std::vector<GuardedBehaviour> behaviours_;
  NowFn clock_;
  NowFn wall_clock_;
  HeldBytesFn held_bytes_ = nullptr;
  ModeManager modes_;
  SafetyFilter safety_;
  std::mt19937_64 rng_;
  TimePoint last_tick_{};  // the last tick on a new frame
  TimePoint last_frame_stamp_{};
  bool ticked_ = false;
  bool was_fresh_ = false;
  bool running_ = false;
  bool set_replaced_ = false;
  std::vector<bool> quarantine_reported_;
  DriveCommand manual_drive_;
  TimePoint manual_until_{};
  std::atomic<int> stepping_{-1};
  void add_locate(ControlOutput& out);
  bool drove_ = false;         // the last drive sent was not a stop
  bool locate_asked_ = false;  // a locate to play with this tick's commands
  int idle_ticks_ = 0;         // ticks since the last drive or stop was sent
};

}  // namespace behave::core
