// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// `behave-sim run`: many seeded trials, one JSON object per trial and a summary.
#include <string>
#include <vector>

namespace behave::sim {

struct RunOptions {
  std::string world_path;
  std::string config_path;
  std::string plugin_dir;
  int trials = 100;
  int jobs = 1;  // trials run on this many threads at once; the results are the same
  std::uint64_t seed = 1;
  bool json = false;
  std::string svg_dir;
  double time_limit_s = 300.0;
  double hold_s = 60.0;  // a docked trial goes on this long after its first charging
  int start_index = -1;
  std::string trace_path;                    // every tick of every trial, for debugging a behaviour
  std::vector<std::string> world_overrides;  // --set table.key=value
  std::string record_dir;                    // each trial's recording as DIR/trial-SEED.bhr
  std::string replay_path;  // instead of trials: a recording's decisions taken again
};

int run_command(const RunOptions& options);
// behave-sim run --replay: the recording's frames and requests through the controller and the
// config's plugins in lockstep; says where today's decisions differ from the recorded ones.
// 0: all the same; 1: some differ (or the recording or config could not be used).
int replay_decisions_command(const RunOptions& options);

}  // namespace behave::sim
