// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behave-sim: a simulated Create 2 that speaks the OI on a pty.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>

#include "behave/core/install_layout.hpp"
#include "behave/sim/replay.hpp"
#include "behave/sim/run_command.hpp"
#include "behave/sim/serve.hpp"
#include "behave/sim/world_loader.hpp"

namespace {

std::atomic<bool> stop_requested{false};

void on_stop_signal(int) {
  stop_requested.store(true);
}

void install_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

void add_fault_options(CLI::App& cmd, behave::sim::Faults& f) {
  cmd.add_option("--garbage-bursts-per-s", f.garbage_bursts_per_s,
                 "random-byte bursts between frames");
  cmd.add_option("--garbage-burst-bytes", f.garbage_burst_bytes, "bytes per garbage burst");
  cmd.add_option("--chatter-lines-per-s", f.chatter_lines_per_s, "ASCII text lines between frames");
  cmd.add_option("--drop-byte-probability", f.drop_byte_probability, "each byte sent may be lost");
  cmd.add_option("--corrupt-checksum-probability", f.corrupt_checksum_probability,
                 "each frame's checksum may be wrong");
  cmd.add_option("--insert-byte-probability", f.insert_byte_probability,
                 "a random byte may follow each byte sent");
  cmd.add_option("--substitute-byte-probability", f.substitute_byte_probability,
                 "each byte sent may become a random one");
  cmd.add_flag("--resample-copies", f.resample_copies,
               "sample a packet's second copy in a frame again (firmware that does)");
  cmd.add_option("--stall-at", f.stall_at_s, "stream stops at this simulated second");
  cmd.add_option("--stall-for", f.stall_for_s, "for this many seconds");
  cmd.add_option("--unplug-at", f.unplug_at_s, "the pty disappears at this simulated second");
  cmd.add_option("--unplug-for", f.unplug_for_s, "and comes back at the same path after this");
}

int run_serve(const std::string& world_path, const std::vector<std::string>& overrides,
              behave::sim::SimOptions sim_options, const behave::sim::ServeOptions& serve_options,
              bool seed_given) {
  auto world = behave::sim::load_world(world_path, overrides);
  if (!world) {
    std::cerr << "behave-sim: " << world.error() << '\n';
    return 1;
  }
  if (!seed_given) sim_options.seed = world->seed;
  behave::sim::Simulation sim(std::move(*world), sim_options);
  install_stop_signals();
  return behave::sim::serve(sim, serve_options, stop_requested);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"behave-sim: a simulated iRobot Create 2 speaking the Open Interface on a pty"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "behave-sim " BEHAVE_VERSION);
  app.set_help_all_flag("--help-all", "print the help of every subcommand and exit");

  std::string world_path;
  std::vector<std::string> overrides;
  constexpr const char* set_help = "override a world value: table.key=value (repeatable)";
  behave::sim::SimOptions sim_options;
  behave::sim::ServeOptions serve_options;
  bool no_pacing = false;
  auto* serve = app.add_subcommand("serve", "serve the OI on a pty linked at --link");
  serve->add_option("--world", world_path, "world TOML file")->required()->check(CLI::ExistingFile);
  serve->add_option("--set", overrides, set_help);
  serve->add_option("--link", serve_options.link_path, "path of the device link")
      ->capture_default_str();
  serve->add_option("--speed", serve_options.speed, "simulated seconds per second")
      ->check(CLI::Range(0.01, 100.0))
      ->capture_default_str();
  auto* seed = serve->add_option("--seed", sim_options.seed, "random seed (default: the world's)");
  serve->add_option("--start", sim_options.start_index, "which [[start]] pose; -1 = by seed");
  serve->add_option("--svg", serve_options.svg_path, "write the path as SVG here at exit");
  serve->add_option("--duration", serve_options.duration_s,
                    "stop after this many simulated seconds");
  serve->add_flag("--no-pacing", no_pacing, "send bytes at once, not at the 115200 wire rate");
  serve->add_flag("--echo", serve_options.echo,
                  "print each command received and each event on stdout");
  serve->add_flag("--echo-frames", serve_options.echo_frames,
                  "print the CLOCK_MONOTONIC time each frame's last byte went out on stdout");
  serve->add_option("--trace-frames", serve_options.trace_frames_path,
                    "write a digest of every frame sent here, one per line (a query reply as the "
                    "frame of its ids)");
  serve->add_flag("--wire-both-ways", serve_options.wire_both_ways,
                  "the host's bytes reach the robot at the 115200 wire rate too");
  serve
      ->add_option("--adapter-latency-ms", serve_options.adapter_latency_ms,
                   "a USB adapter's latency timer: the robot's bytes reach the host in 62-byte "
                   "packets or this long after the first (FTDI: 16; low_latency: 1)")
      ->check(CLI::Range(0.0, 255.0));
  add_fault_options(*serve, sim_options.faults);

  behave::sim::RunOptions run_options;
  run_options.plugin_dir = behave::core::this_install_layout().plugin_path;
  auto* run = app.add_subcommand("run", "lockstep trials of behaved's Controller and plugins");
  auto* run_world = run->add_option("--world", run_options.world_path, "world TOML file")
                        ->check(CLI::ExistingFile);
  run->add_option("--config", run_options.config_path, "behaved config")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--plugin-dir", run_options.plugin_dir,
                  "plugins by name (default: the build's, or the install's)");
  run->add_option("--trials", run_options.trials, "how many")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  run->add_option("--seed", run_options.seed, "first seed; trial i uses seed + i")
      ->capture_default_str();
  run->add_option("--start", run_options.start_index, "which [[start]] pose; -1 = by seed");
  run->add_option("--set", run_options.world_overrides, set_help);
  run->add_option("--time-limit", run_options.time_limit_s, "simulated seconds per trial")
      ->capture_default_str();
  run->add_option("--hold", run_options.hold_s,
                  "a docked trial goes on this many simulated seconds after charging")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  run->add_option("--jobs", run_options.jobs,
                  "trials run at once on this many threads (each trial's result is the same)")
      ->check(CLI::Range(1, 64));
  run->add_option("--trace", run_options.trace_path,
                  "write every tick (time, pose, behaviour, action, IR, bump) to this file");
  run->add_flag("--json", run_options.json, "one JSON object per trial, then a summary");
  run->add_option("--svg", run_options.svg_dir, "write each trial's path as DIR/trial-SEED.svg");
  run->add_option("--record", run_options.record_dir,
                  "write each trial's recording as DIR/trial-SEED.bhr (docs/recording.md)");
  auto* run_replay =
      run->add_option("--replay", run_options.replay_path,
                      "instead of trials: take a recording's decisions again with --config's "
                      "plugins, tick for tick, and say where they differ (exit 1 if any do)")
          ->check(CLI::ExistingFile)
          ->excludes(run_world);
  run_world->excludes(run_replay);

  behave::sim::ReplayOptions replay_options;
  auto* replay = app.add_subcommand(
      "replay", "serve a recording's robot bytes on a pty at their recorded pace (as gpsfake)");
  replay->add_option("FILE", replay_options.recording_path, "a recording (docs/recording.md)")
      ->required()
      ->check(CLI::ExistingFile);
  replay->add_option("--link", replay_options.link_path, "path of the device link")
      ->capture_default_str();
  replay->add_option("--speed", replay_options.speed, "recorded seconds per second")
      ->check(CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  bool replay_at_once = false;
  replay->add_flag("--no-wait", replay_at_once,
                   "start at once, not when the host first writes (its Start)");
  replay->add_flag("--echo", replay_options.echo, "print what the host writes");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // CLI11's own codes start at 100; usage errors are 2 here
  }
  serve_options.pace_bytes = !no_pacing;
  if (*serve)
    return run_serve(world_path, overrides, sim_options, serve_options, seed->count() > 0);
  if (*run && !run_options.replay_path.empty())
    return behave::sim::replay_decisions_command(run_options);
  if (*run && run_options.world_path.empty()) {
    std::cerr << "behave-sim run: --world is required (or --replay FILE)\n";
    return 2;
  }
  if (*run) return behave::sim::run_command(run_options);
  if (*replay) {
    replay_options.wait_for_host = !replay_at_once;
    install_stop_signals();
    return behave::sim::replay(replay_options, stop_requested);
  }
  return 2;
}
