// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Faults the simulated robot can inject into what it sends, as `serve` options.
namespace behave::sim {

struct Faults {
  double garbage_bursts_per_s = 0.0;  // bursts of random bytes between frames
  int garbage_burst_bytes = 24;
  double chatter_lines_per_s = 0.0;           // ASCII text lines between frames, as on the charger
  double drop_byte_probability = 0.0;         // each byte sent may be lost
  double corrupt_checksum_probability = 0.0;  // each frame's checksum may be wrong
  double insert_byte_probability = 0.0;       // a random byte may follow each byte sent
  double substitute_byte_probability = 0.0;   // each byte sent may become a random one
  // Samples the sensors again for a packet's second copy in a frame, as firmware that
  // builds each packet when it sends it would: while the robot moves, the copies differ.
  bool resample_copies = false;
  double stall_at_s = -1.0;  // the stream stops for stall_for_s from this time
  double stall_for_s = 0.0;
  double unplug_at_s = -1.0;  // serve: the pty disappears for unplug_for_s
  double unplug_for_s = 0.0;
};

}  // namespace behave::sim
