#pragma once
// One control tick, pure: the newest sensor frame, the time and the API's requests in; a
// drive command, OI mode commands and events out. Deterministic for a given frame sequence,
// clock and seed. The daemon, the tests and the simulator's lockstep runner all call it.
#include <chrono>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "behave/core/arbiter.hpp"
#include "behave/core/events.hpp"
#include "behave/core/guarded_behaviour.hpp"
#include "behave/core/mode_manager.hpp"

namespace behave::core {

struct ControllerConfig {
  ModePolicy modes;
  DaemonMode start_mode = DaemonMode::automatic;
  double max_wheel_speed_mm_s = 350.0;
  std::chrono::nanoseconds stale_after{std::chrono::milliseconds(60)};  // 4 stream periods
  std::uint64_t seed = 1;
};

// A request from the API, carried to the control thread by value.
struct ControlRequest {
  enum class Kind : std::uint8_t { mode, enable, disable, drive };
  Kind kind = Kind::mode;
  ModeRequest mode = ModeRequest::none;
  int behaviour = -1;       // enable/disable
  DriveCommand drive;       // manual drive
  TimePoint drive_until{};  // the dead-man deadline
};

struct ControlOutput {
  DaemonMode mode = DaemonMode::idle;
  OiCommand oi_command = OiCommand::none;
  bool send_drive = false;  // the robot is in Safe/Full and should get `drive`
  DriveCommand drive;
  int winner = -1;          // the behaviour in control, -1 if none
  Label action;             // its action, or "manual", "undock", "stop"
  bool fresh = false;       // the frame was fresh enough to act on
  TimePoint frame_stamp{};  // when the frame it acted on arrived (sense-to-act latency)
  EventList events;
};

class Controller {
 public:
  Controller(ControllerConfig config, std::vector<GuardedBehaviour> behaviours, NowFn clock);

  ControlOutput step(const SensorFrame& frame, TimePoint now,
                     std::span<const ControlRequest> requests = {});

  std::span<GuardedBehaviour> behaviours() { return behaviours_; }
  std::span<const GuardedBehaviour> behaviours() const { return behaviours_; }
  // Swaps in a new behaviour set at a tick boundary; returns the old one (to be destroyed
  // off the control thread).
  std::vector<GuardedBehaviour> replace_behaviours(std::vector<GuardedBehaviour> next);
  DaemonMode mode() const { return modes_.mode(); }
  const ControllerConfig& config() const { return config_; }

 private:
  ModeRequest take(std::span<const ControlRequest> requests);
  void report_quarantines(EventList& events);
  void set_running(bool running);

  ControllerConfig config_;
  std::vector<GuardedBehaviour> behaviours_;
  NowFn clock_;
  ModeManager modes_;
  std::mt19937_64 rng_;
  TimePoint last_tick_{};
  bool ticked_ = false;
  bool was_fresh_ = false;
  bool running_ = false;
  std::vector<bool> quarantine_reported_;
  DriveCommand manual_drive_;
  TimePoint manual_until_{};
};

}  // namespace behave::core
