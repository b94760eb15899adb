// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// One simulated Create 2 in a world, stepped by fixed time steps: takes command bytes,
// produces the bytes the robot sends. Deterministic for a world, options and seed. This is
// the lockstep API; `behave-sim serve` runs it against the wall clock on a pty.
#include <chrono>
#include <cstdint>
#include <functional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "behave/oi/command_reader.hpp"
#include "behave/oi/commands.hpp"
#include "behave/sim/faults.hpp"
#include "behave/sim/oi_state.hpp"
#include "behave/sim/robot_body.hpp"
#include "behave/sim/sensors.hpp"
#include "behave/sim/world.hpp"

namespace behave::sim {

using SimDuration = std::chrono::nanoseconds;

struct SimOptions {
  std::uint64_t seed = 1;
  int start_index = -1;  // which [[start]]; -1 picks one with the seed
  Faults faults;
  // The pose every 20 ms, for a drawing: a runner that draws nothing saves the memory (most
  // of a trial's allocations, and its page faults).
  bool keep_trace = true;
};

enum class EventKind {
  bump,
  cliff,
  fell,
  wheel_drop,
  dock_contact,
  dock_left,
  charging,
  charging_stopped,  // the charger stopped with the robot still on its contacts
  safety_trip,
  reset,
  unknown_opcode
};

struct SimEvent {
  SimDuration at{};
  EventKind kind{};
  Vec2 where_mm = Vec2::Zero();
};

struct TracePoint {
  SimDuration at{};
  Pose pose;
  int label = -1;  // index into Simulation::labels(), -1 when unknown
};

struct SimCounters {
  std::uint64_t frames_sent = 0;
  std::uint64_t commands = 0;
  std::uint64_t unknown_opcodes = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t bytes_ignored_booting = 0;  // received while booting after a Reset
};

inline constexpr SimDuration stream_period = std::chrono::milliseconds(15);
inline constexpr SimDuration physics_step = std::chrono::milliseconds(1);

class Simulation {
 public:
  Simulation(World world, SimOptions options);

  // Host → robot bytes, taking effect at now().
  void receive(std::span<const std::uint8_t> bytes);
  // Called with every command received and the OI mode after it (serve's --echo).
  using CommandObserver = std::function<void(SimDuration, const oi::RobotCommand&, OiMode)>;
  void observe_commands(CommandObserver observer) { observer_ = std::move(observer); }
  // Advances the world by dt (in whole physics steps); stream frames fall due on the way.
  void step(SimDuration dt);
  // Robot → host bytes produced since the last call.
  oi::Bytes take_output();

  SimDuration now() const { return now_; }
  // When the next stream frame will be sent, if a stream is running.
  std::optional<SimDuration> next_frame_at() const;

  // The sensors as the robot reads them now (without side effects on distance/angle).
  SensorFrame sense() const;
  void lift(bool lifted);  // a wheel drop triggered by a test or the world
  // The behaviour in control, for the trace and the SVG.
  void set_label(const std::string& label);

  const World& world() const { return world_; }
  const RobotBody& body() const { return body_; }
  const OiState& oi() const { return oi_; }
  bool on_dock_contacts() const { return contact_; }
  bool charging() const { return charging_; }
  const std::vector<SimEvent>& events() const { return events_; }
  const std::vector<TracePoint>& trace() const { return trace_; }
  const std::vector<std::string>& labels() const { return labels_; }
  const SimCounters& counters() const { return counters_; }
  const Faults& faults() const { return options_.faults; }
  // Called with every stream frame as encoded, before any fault touches it.
  void on_frame_sent(std::function<void(std::span<const std::uint8_t>)> sink) {
    frame_sink_ = std::move(sink);
  }
  // Called with every query reply laid out as the stream frame of the same ids would be, so
  // that a host's trace of the frames it took can be matched against what was sent.
  void on_reply_sent(std::function<void(std::span<const std::uint8_t>)> sink) {
    reply_sink_ = std::move(sink);
  }

 private:
  void physics_tick();
  void check_hazards();
  void update_charging(double dt_s);
  void emit_frame();
  void emit_faults();
  void resample_second_copies(oi::Bytes& frame);
  void send(std::span<const std::uint8_t> bytes);
  void record(EventKind kind);
  void reset_robot();
  void emit_due_banner();
  void sample_sensors();
  void take_odometry_if_reported(std::span<const std::uint8_t> ids);
  struct OdometryReported {
    bool distance = false;  // packet 19, directly or in a group
    bool angle = false;     // packet 20
  };
  static OdometryReported odometry_packets_in(std::span<const std::uint8_t> ids);

  World world_;
  SimOptions options_;
  std::mt19937_64 rng_;
  RobotBody body_;
  OiState oi_;
  oi::CommandReader reader_;
  SimDuration now_{};
  SimDuration next_frame_{};
  oi::Bytes output_;
  DockOptics optics_;  // the dock's beams against this world's walls, worked out once
  DockSeat seat_;      // where its contacts meet the robot's, worked out once
  // After a Reset: the banner's lines still to come, each at its time, and the boot's end.
  std::vector<std::pair<SimDuration, std::string_view>> banner_due_;
  SimDuration booting_until_{};

  // Cached sensor readings, refreshed every stream period as the robot's own 15 ms cycle.
  // The geometry of the pose sampled last is kept: a robot that stands (the hold on the
  // dock, a rest) meets the same edges and beams every frame, so only its noise is drawn.
  struct SampledGeometry {
    Pose pose;
    LightBumpHits light_bumps;
    IrBeams ir;
  };
  std::optional<SampledGeometry> sampled_;
  LightBumpReading light_bumps_;
  CliffReading cliffs_;
  IrReading ir_;

  double left_encoder_ = 0, right_encoder_ = 0;  // counts, commanded-direction rule
  double distance_mm_ = 0, angle_deg_ = 0;       // since last reported
  double charge_mah_ = 0;
  double current_ma_ = 0;
  bool contact_ = false;
  SimDuration contact_since_{};
  bool charging_ = false;
  Bumper last_bumper_;
  bool last_cliff_ = false, last_drop_ = false, last_fell_ = false;

  std::vector<SimEvent> events_;
  std::vector<TracePoint> trace_;
  std::vector<std::string> labels_;
  int label_ = -1;
  SimCounters counters_;
  CommandObserver observer_;
  std::function<void(std::span<const std::uint8_t>)> frame_sink_;
  std::function<void(std::span<const std::uint8_t>)> reply_sink_;
  std::vector<std::uint8_t> odometry_ids_;  // the list odometry_reported_ is for
  OdometryReported odometry_reported_;
};

std::string_view name(EventKind kind);

// The pose a trial starts from: a [[start]] entry, spread by the seed.
Pose pick_start(const World& world, int start_index, std::mt19937_64& rng);

// What a Create 2 prints after Reset (7), paraphrased.
std::string_view reset_banner();

}  // namespace behave::sim
