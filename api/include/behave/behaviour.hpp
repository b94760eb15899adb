// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The plugin contract: a behaviour proposes an action for every new frame, or has no opinion.
#include <algorithm>
#include <array>
#include <chrono>
#include <optional>
#include <random>
#include <string_view>

#include "behave/drive_command.hpp"
#include "behave/params.hpp"
#include "behave/result.hpp"
#include "behave/sensor_frame.hpp"

namespace behave {

// A short name of the chosen action ("rotate_cw", "back_off", "seek_wall"), held by value
// so it outlives the plugin and costs no allocation.
class Label {
 public:
  static constexpr std::size_t capacity = 31;
  constexpr Label() = default;
  constexpr Label(std::string_view text) {  // NOLINT: implicit from literals by design
    size_ = std::min(text.size(), capacity);
    std::copy_n(text.begin(), size_, chars_.begin());
  }
  constexpr Label(const char* text) : Label(std::string_view(text)) {}  // NOLINT
  constexpr std::string_view view() const { return {chars_.data(), size_}; }
  constexpr bool operator==(const Label& other) const { return view() == other.view(); }

 private:
  std::array<char, capacity + 1> chars_{};
  std::size_t size_ = 0;
};

struct Proposal {
  DriveCommand drive;
  Label action;
};

// What a behaviour sees each step (once per new frame).
struct Context {
  const SensorFrame& frame;
  TimePoint now;
  // Measured since the last step, host wake jitter included: for the robot's own time
  // between frames, which a rate wants, see behave::FrameInterval (frame_interval.hpp).
  std::chrono::nanoseconds period;
  bool won_last_tick;    // false after it was preempted (or never won)
  std::mt19937_64& rng;  // seeded: runs are reproducible
  // It proposed last tick and lost it (a higher behaviour took over, or it may not win in
  // manual mode): a timed manoeuvre or an integrator should start afresh.
  bool preempted = false;
};

class Behaviour {
 public:
  virtual ~Behaviour() = default;

  // Reads the params table; an error message refuses the configuration.
  virtual Status configure(const Params& params) = 0;
  // The behaviour joins the running set (start, enable, reload) or leaves it.
  virtual void on_activate() {}
  virtual void on_deactivate() {}
  // The hot call: no allocation, no blocking. nullopt = no opinion. Called once for each new
  // frame: a tick without one (a late frame) takes the last proposal again.
  virtual std::optional<Proposal> step(const Context& context) = 0;
};

}  // namespace behave
