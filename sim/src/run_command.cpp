// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/run_command.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "behave/sim/runner.hpp"
#include "behave/sim/world_loader.hpp"

namespace behave::sim {

using nlohmann::json;

namespace {

// JSON has no nan: a figure with no evidence behind it is null.
json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json trial_json(const TrialResult& r) {
  json control = json::object();
  for (const auto& [name, s] : r.seconds_in_control)
    control[name] = s;
  return {{"class", "TRIAL"},
          {"seed", r.seed},
          {"success", r.docked && !r.left_dock_after_contact && r.charging_at_end},
          {"docked", r.docked},
          {"time_to_dock_s", r.docked ? json(r.time_to_dock_s) : json(nullptr)},
          {"left_dock_after_contact", r.left_dock_after_contact},
          {"roll_offs", r.roll_offs},
          {"drive_offs", r.drive_offs},
          {"charging_losses", r.charging_losses},
          {"bumps", r.bumps},
          {"cliff_events", r.cliff_events},
          {"fell", r.fell},
          {"distance_m", r.distance_mm / 1000.0},
          {"simulated_s", r.simulated_s},
          {"seconds_in_control", control},
          {"charging_at_end", r.charging_at_end},
          {"wall_error_rms_mm", number_or_null(r.wall_error_rms_mm)},
          {"wall_samples", r.wall_samples},
          {"wall_follow_s", r.wall_follow_s},
          {"wall_away_s", r.wall_away_s},
          {"max_dwell_s", r.max_dwell_s},
          {"max_at_edge_s", r.max_at_edge_s},
          {"quarantines", r.quarantines}};
}

json summary_json(const Summary& s, double hold_s) {
  return {{"class", "SUMMARY"},
          {"trials", s.trials},
          {"successes", s.successes},
          {"success_rate", s.success_rate},
          {"success_rate_ci95", {s.ci_low, s.ci_high}},
          {"median_time_to_dock_s", s.any_docked ? json(s.median_time_to_dock_s) : json(nullptr)},
          {"hold_s", hold_s},
          {"left_dock_after_contact", s.left_dock_after_contact},
          {"roll_offs", s.roll_offs},
          {"drive_offs", s.drive_offs},
          {"charging_losses", s.charging_losses},
          {"mean_bumps", s.mean_bumps},
          {"bumps_per_m", s.bumps_per_m},
          {"wall_error_rms_mm", number_or_null(s.wall_error_rms_mm)},
          {"wall_samples", s.wall_samples},
          {"wall_away_fraction", number_or_null(s.wall_away_fraction)},
          {"max_dwell_s", s.max_dwell_s},
          {"max_at_edge_s", s.max_at_edge_s},
          {"falls", s.falls},
          {"quarantines", s.quarantines}};
}

// Trials taken in turn by `jobs` threads; the results in trial order. A trial depends only
// on its seed (its own simulation, controller, plugins and clock), so each is the same
// whichever thread ran it.
template <class OptionsOf>
std::vector<Result<TrialResult>> run_in_parallel(const RunSetup& setup, int trials, int jobs,
                                                 OptionsOf options_of) {
  std::vector<Result<TrialResult>> results(static_cast<std::size_t>(trials), Error{"not run"});
  std::atomic<int> next{0};
  std::vector<std::thread> workers;
  for (int j = 0; j < std::min(jobs, trials); ++j) {
    workers.emplace_back([&] {
      for (int i = next++; i < trials; i = next++)
        results[static_cast<std::size_t>(i)] = run_trial(setup, options_of(i));
    });
  }
  for (auto& w : workers)
    w.join();
  return results;
}

void print_docking_summary(const Summary& s, const std::string& world, double hold_s) {
  char median[64] = "no trial docked";
  if (s.any_docked)
    std::snprintf(median, sizeof median, "median time to dock %.1f s", s.median_time_to_dock_s);
  std::printf(
      "%d trials of %s: docked %.1f%% (95%% CI %.1f-%.1f%%), %s, in the %.0f s after charging "
      "%d left the dock (%d rolled off, %d drove off) and %d lost charging on it, "
      "%.2f bumps/m\n",
      s.trials, world.c_str(), 100 * s.success_rate, 100 * s.ci_low, 100 * s.ci_high, median,
      hold_s, s.left_dock_after_contact, s.roll_offs, s.drive_offs, s.charging_losses,
      s.bumps_per_m);
}

// Refused before any trial runs, not found missing after them.
bool svg_dir_usable(const std::string& dir) {
  std::error_code error;
  if (std::filesystem::is_directory(dir, error)) return true;
  std::cerr << "behave-sim: --svg " << dir << ": not a directory (create it first)\n";
  return false;
}

}  // namespace

int run_command(const RunOptions& o) {
  auto world = load_world(o.world_path, o.world_overrides);
  if (!world) {
    std::cerr << "behave-sim: " << world.error() << '\n';
    return 1;
  }
  auto config = core::load_config(o.config_path);
  if (!config) {
    std::cerr << "behave-sim: " << config.error() << '\n';
    return 1;
  }
  RunSetup setup{std::move(*world), std::move(*config), o.plugin_dir};
  setup.keep_svg = !o.svg_dir.empty();
  if (setup.keep_svg && !svg_dir_usable(o.svg_dir)) return 2;
  const bool docking_goal = setup.world.has_dock;
  if (o.jobs > 1 && !o.trace_path.empty()) {
    std::cerr << "behave-sim: --trace writes one trial's ticks after another: use --jobs 1\n";
    return 2;
  }
  if (!o.record_dir.empty() && !std::filesystem::is_directory(o.record_dir)) {
    std::cerr << "behave-sim: --record " << o.record_dir << ": not a directory (create it first)\n";
    return 2;
  }
  // One recording per trial, each filled by whichever thread runs it.
  std::vector<std::vector<std::uint8_t>> recordings(
      o.record_dir.empty() ? 0 : static_cast<std::size_t>(o.trials));
  std::vector<TrialResult> results;
  std::ofstream trace;
  if (!o.trace_path.empty()) trace.open(o.trace_path);
  const auto report = [&](Result<TrialResult>& r) {
    if (!r) {
      std::cerr << "behave-sim: " << r.error() << '\n';
      return false;
    }
    if (setup.keep_svg) {
      const std::string path = o.svg_dir + "/trial-" + std::to_string(r->seed) + ".svg";
      std::ofstream svg(path);
      svg << r->svg;
      if (!svg.flush()) {
        std::cerr << "behave-sim: cannot write " << path << '\n';
        return false;
      }
    }
    if (!recordings.empty()) {
      auto& bytes = recordings[static_cast<std::size_t>(r->seed - o.seed)];
      const std::string path = o.record_dir + "/trial-" + std::to_string(r->seed) + ".bhr";
      std::ofstream out(path, std::ios::binary);
      out.write(reinterpret_cast<const char*>(bytes.data()),
                static_cast<std::streamsize>(bytes.size()));
      if (!out.flush()) {
        std::cerr << "behave-sim: cannot write " << path << '\n';
        return false;
      }
      std::vector<std::uint8_t>().swap(bytes);
    }
    if (o.json) std::cout << trial_json(*r).dump() << '\n';
    results.push_back(std::move(*r));
    return true;
  };
  const auto trial_options = [&](int i) {
    TrialOptions t;
    t.seed = o.seed + static_cast<std::uint64_t>(i);
    t.time_limit_s = o.time_limit_s;
    t.stop_when_docked = true;
    t.hold_after_charge_s = o.hold_s;
    t.start_index = o.start_index;
    if (trace.is_open()) t.trace = &trace;
    if (!recordings.empty()) t.recording = &recordings[static_cast<std::size_t>(i)];
    return t;
  };
  if (o.jobs <= 1) {
    for (int i = 0; i < o.trials; ++i) {
      auto r = run_trial(setup, trial_options(i));
      if (!report(r)) return 1;
    }
  } else {
    auto all = run_in_parallel(setup, o.trials, o.jobs, trial_options);
    for (auto& r : all) {
      if (!report(r)) return 1;
    }
  }
  const auto summary = summarise(results, docking_goal);
  if (o.json) {
    std::cout << summary_json(summary, o.hold_s).dump() << '\n';
  } else if (docking_goal) {
    print_docking_summary(summary, setup.world.name, o.hold_s);
  } else {
    std::printf(
        "%d trials of %s: no fall in %.1f%%, %.2f bumps/m, wall error %.1f mm RMS over %llu "
        "samples, away from the wall %.1f%% of the following time, longest dwell %.1f s\n",
        summary.trials, setup.world.name.c_str(), 100 * summary.success_rate, summary.bumps_per_m,
        summary.wall_error_rms_mm, static_cast<unsigned long long>(summary.wall_samples),
        100 * summary.wall_away_fraction, summary.max_dwell_s);
  }
  return 0;
}

}  // namespace behave::sim
