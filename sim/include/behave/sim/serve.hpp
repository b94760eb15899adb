// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// `behave-sim serve`: the simulation against the wall clock, on a pty.
#include <atomic>
#include <string>

#include "behave/sim/simulation.hpp"

namespace behave::sim {

struct ServeOptions {
  std::string link_path = "/tmp/behave-sim.tty";
  double speed = 1.0;             // simulated seconds per wall-clock second
  bool pace_bytes = true;         // release bytes at the 115200 8N1 wire rate (× speed)
  std::string svg_path;           // written at exit when set
  double duration_s = 0.0;        // stop after this much simulated time; 0 = until a signal
  bool echo = false;              // print every command received and every event on stdout
  bool echo_frames = false;       // print "frame wall=SECONDS" as each frame's last byte goes out
  std::string trace_frames_path;  // one digest line per frame sent (oi::frame_digest), if set
  // The cable as a real one is, both ways: the host's bytes reach the robot at the wire rate
  // (a 2-byte query takes 0.17 ms to arrive), not the moment they are written.
  bool wire_both_ways = false;
  // A USB serial adapter hands the robot's bytes to the host in packets: when 62 are waiting,
  // or this long after the first of them. 0: at once (a bare UART). FTDI's factory latency
  // timer is 16 ms; `setserial low_latency` makes it 1.
  double adapter_latency_ms = 0.0;
};

// An FTDI adapter's packet: 64 bytes, two of them status.
inline constexpr std::size_t adapter_packet_bytes = 62;

// Wire rate of 115200 8N1: ten bits per byte.
inline constexpr double wire_bytes_per_s = 115200.0 / 10.0;

// Serves until `stop` is set (by SIGINT/SIGTERM). Prints "device: PATH" once ready.
int serve(Simulation& sim, const ServeOptions& options, const std::atomic<bool>& stop);

}  // namespace behave::sim
