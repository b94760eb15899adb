// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// behave-sim replay: a recording's bytes from the robot, served on a pty at their recorded
// pace, as gpsfake serves a GPS log: behaved, libcreate or any OI client runs against a
// real robot's stream. What the host writes is read and counted (and echoed with --echo),
// never answered: the recording is what the robot said.
#include <atomic>
#include <string>

namespace behave::sim {

struct ReplayOptions {
  std::string recording_path;
  std::string link_path = "/tmp/behave-sim.tty";
  double speed = 1.0;         // recorded seconds per wall-clock second
  bool wait_for_host = true;  // start when the host first writes (its Start), not at once
  bool echo = false;          // print each read of the host's bytes
};

// 0: the whole recording was served; 1: it could not be read or served (the message says
// where the recording is damaged: what came before was served).
int replay(const ReplayOptions& options, const std::atomic<bool>& stop);

}  // namespace behave::sim
