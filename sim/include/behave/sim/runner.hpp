// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The lockstep runner: the real Controller with the real plugins from a behaved config,
// against the simulated robot, through the OI bytes both ways, as fast as the CPU allows.
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "behave/core/config.hpp"
#include "behave/sim/simulation.hpp"

namespace behave::sim {

struct TrialOptions {
  std::uint64_t seed = 1;
  double time_limit_s = 300.0;   // five simulated minutes
  bool stop_when_docked = true;  // end the trial once it has held the dock after charging
  // How long after the first charging it must stay: the original program rolled off within
  // a minute of docking, when the robot dropped to Passive.
  double hold_after_charge_s = 60.0;
  int start_index = -1;
  std::ostream* trace = nullptr;  // one line per tick: time, pose, who, action, IR, bumps
  // If set: the trial as a recording (docs/recording.md), as behaved would record it, for
  // `behave-sim run --replay` or `behave-sim replay`.
  std::vector<std::uint8_t>* recording = nullptr;
};

struct TrialResult {
  std::uint64_t seed = 0;
  bool docked = false;  // reached charging
  double time_to_dock_s = 0.0;
  bool left_dock_after_contact = false;  // rolled or drove off after first charging
  int roll_offs = 0;                     // of those leavings, with the wheels commanded still
  int drive_offs = 0;                    // and with the wheels commanded to move
  int charging_losses = 0;       // the charger stopped, still on the contacts, after the first
  bool charging_at_end = false;  // still on the charger when the hold ended
  int bumps = 0;
  int cliff_events = 0;
  bool fell = false;
  double distance_mm = 0.0;
  double simulated_s = 0.0;
  std::vector<std::pair<std::string, double>> seconds_in_control;  // per behaviour, and "none"
  double wall_error_rms_mm = 0.0;  // wall following along straight walls: gap minus target
                                   // (nan without a sample)
  std::uint64_t wall_samples = 0;
  double wall_follow_s = 0.0;  // the wall follower in control
  double wall_away_s = 0.0;    // of which with no wall within 300 mm on its side
  double max_dwell_s = 0.0;    // longest stay within 250 mm of one spot (stuck in a corner)
  double max_at_edge_s = 0.0;  // longest run of frames with a cliff sensor over a drop
  std::uint64_t quarantines = 0;
  std::string svg;  // filled when asked for
};

struct RunSetup {
  World world;
  core::Config config;
  std::string plugin_dir;
  std::string wall_follower = "wall_following";  // whose time counts for the wall error
  double wall_target_gap_mm = 30.0;              // the gap the wall follower aims for
  double wall_corner_clear_mm = 500.0;           // the error counts this far from corners
  bool keep_svg = false;
};

// One trial; an error if the config's behaviours cannot be loaded.
Result<TrialResult> run_trial(const RunSetup& setup, const TrialOptions& options);

struct Summary {
  int trials = 0;
  int successes = 0;
  double success_rate = 0.0;
  double ci_low = 0.0, ci_high = 0.0;  // Wilson 95%
  double median_time_to_dock_s = 0.0;
  int left_dock_after_contact = 0;
  int roll_offs = 0, drive_offs = 0, charging_losses = 0;  // summed over the trials
  bool any_docked = false;  // no docked trial: the median time to dock means nothing
  double mean_bumps = 0.0;
  double max_dwell_s = 0.0;
  double max_at_edge_s = 0.0;
  int falls = 0;
  std::uint64_t quarantines = 0;   // behaviours quarantined, over all trials
  double wall_error_rms_mm = 0.0;  // nan without a sample
  std::uint64_t wall_samples = 0;
  double wall_follow_s = 0.0, wall_away_s = 0.0;
  double wall_away_fraction = 0.0;  // away / follow; nan if it never followed
  double bumps_per_m = 0.0;
  double distance_m = 0.0;  // driven, over all trials
};

Summary summarise(const std::vector<TrialResult>& results, bool success_is_docking);

}  // namespace behave::sim
