// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Proof that a checksum-valid frame is one the robot sent: every packet's raw value within
// the spec's range or value set (the packet table's ValidRange), then plausibility against
// the last accepted frame. A one-byte checksum passes about 1 corrupt frame in 256; these
// checks are what keep such a frame from being acted on.
#include <array>
#include <chrono>
#include <cstdint>
#include <span>
#include <string_view>

#include "behave/sensor_frame.hpp"

namespace behave::oi {

enum class RejectKind : std::uint8_t {
  none,
  out_of_range,
  encoder_jump,
  charge_jump,
  slow_value_jump,  // temperature, capacity, voltage or charging state moved too fast
  copy_mismatch,    // the two copies of a packet in one frame differ
};

struct Rejection {
  RejectKind kind = RejectKind::none;
  std::uint8_t packet_id = 0;  // out_of_range: the first packet whose value is impossible
  explicit operator bool() const { return kind != RejectKind::none; }
};

// The first packet of a stream payload (id, data, id, data, ...) whose raw value is outside
// its range; none if all hold. The payload's layout has been checked by the parser.
Rejection check_ranges(std::span<const std::uint8_t> payload);

struct PlausibilityLimits {
  // The wheels reach 500 mm/s; one encoder count is 0.4446 mm: about 1 125 counts/s. Twice
  // that, plus slack for a frame's timing jitter, is what a real wheel cannot exceed.
  double max_counts_per_s = 2250.0;
  int count_slack = 40;
  // Charge moves by about 1 mAh/s at the robot's largest currents.
  double max_charge_mah_per_s = 5.0;
  int charge_slack_mah = 10;
  // Values that move slowly on a real robot, per frame: the battery's temperature and
  // voltage, its capacity estimate.
  int max_temperature_step_c = 2;
  int max_voltage_step_mv = 500;
  int max_capacity_step_mah = 0;  // an estimate, re-made rarely: a run of frames re-bases
  // Frames further apart than this (a reconnect) start a new reference.
  std::chrono::nanoseconds rebase_after{std::chrono::seconds(1)};
  // This many consecutive frames that agree with each other but not with the reference
  // (the robot was reset, its encoders jumped) become the new reference.
  int agree_to_rebase = 3;
};

// Compares each frame with the last accepted one. Its state changes only on accepted frames
// (and on a run of mutually plausible ones, which re-bases it).
class Plausibility {
 public:
  explicit Plausibility(PlausibilityLimits limits = {}) : limits_(limits) {}
  Rejection check(const SensorFrame& frame);
  void reset() { has_reference_ = false; }

 private:
  Rejection compare(const SensorFrame& from, const SensorFrame& to) const;

  PlausibilityLimits limits_;
  SensorFrame reference_;
  bool has_reference_ = false;
  SensorFrame candidate_;  // the last rejected frame, a possible new reference
  int agreeing_ = 0;
};

// What was rejected, by reason, for the statistics.
struct RejectionCounts {
  std::uint64_t frames_rejected = 0;
  std::array<std::uint64_t, 64> out_of_range{};  // by packet id
  std::uint64_t encoder_jumps = 0;
  std::uint64_t charge_jumps = 0;
  std::uint64_t slow_value_jumps = 0;
  std::uint64_t copy_mismatches = 0;
  void add(const Rejection& r);
};

}  // namespace behave::oi
