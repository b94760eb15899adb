// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// behaved's configuration: one struct with in-class defaults; each field names its key.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "behave/oi/packets.hpp"
#include "behave/params.hpp"
#include "behave/result.hpp"

namespace behave::core {

struct BehaviourConfig {
  std::string name;              // name: unique, used by the API
  std::string plugin;            // plugin: a name in plugins.dir, or a path (default: name)
  bool enabled = true;           // enabled
  bool preempts_manual = false;  // preempts_manual: may take over from manual driving
  double step_budget_ms = 2.0;   // step_budget_ms: a longer step counts against it (0: none)
  double wall_budget_ms = 10.0;  // wall_budget_ms: in wall time, counted when in a row (0: none)
  std::int64_t step_memory_budget_kib = 64;  // step_memory_budget_kib: kept by one step (0: none)
  std::int64_t memory_budget_mib = 16;       // memory_budget_mib: held over all steps (0: none)
  Params params;                             // [behaviour.params]: handed to the plugin
  std::string where;                         // file:line:column of the entry
};

struct Config {
  std::string source;  // the file it came from

  std::string device = "/dev/create2";  // robot.device
  int baud = 115200;                    // robot.baud
  std::string oi_mode = "safe";         // robot.oi_mode: "safe" or "full"
  std::vector<std::uint8_t> stream_packets{
      // robot.stream_packets: must fit 172 bytes
      oi::default_stream_packets.begin(), oi::default_stream_packets.end()};
  int stream_copies = 2;             // robot.stream_copies: each packet twice, both must agree
  bool set_latency_timer = true;     // robot.latency_timer: FTDI timer to 1 ms
  double stream_timeout_ms = 100.0;  // robot.stream_timeout_ms: re-request after
  int stream_retries = 3;            // robot.stream_retries: then reopen the port
  double reconnect_max_s = 5.0;      // robot.reconnect_max_s: backoff ceiling
  double keep_awake_s = 60.0;        // robot.keep_awake_s: BRC pulse when docked

  double period_ms = 15.0;  // control.period_ms
  // control.frame_grace_ms: a tick follows each frame as it lands; with no frame this long
  // past a period after the last tick, the loop ticks without one.
  double frame_grace_ms = 4.0;
  double align_after_ms = 1.0;   // no longer used (the loop wakes on each frame); still read
  int realtime_priority = 50;    // control.realtime_priority: SCHED_FIFO, 0 = off
  bool lock_memory = true;       // control.lock_memory: mlockall
  double stale_after_ms = 60.0;  // control.stale_after_ms: no motion on older frames
  std::string start_mode =
      "idle";  // control.start_mode: idle (never drives by itself), auto, manual
  double max_wheel_speed_mm_s = 350.0;  // control.max_wheel_speed_mm_s
  double manual_timeout_ms = 500.0;     // control.manual_timeout_ms: dead-man for drive
  int quarantine_after = 3;             // control.quarantine_after: strikes
  double stuck_limit_ms = 1000.0;  // control.stuck_limit_ms: a tick stuck this long ends behaved
  int evidence_frames = 3;  // control.evidence_frames: fresh frames that must agree on a change
  double cliff_hold_ms = 500.0;    // control.cliff_hold_ms: a cliff forbids moving to it this long
  double bump_creep_mm_s = 100.0;  // control.bump_creep_mm_s: wheel speed cap while bumped
  std::int64_t seed = 0;           // control.seed: 0 = a new seed each start
  double undock_speed_mm_s = 100.0;   // control.undock_speed_mm_s
  double undock_time_s = 1.5;         // control.undock_time_s
  std::string after_undock = "idle";  // control.after_undock: idle, auto or manual

  std::string socket_path;  // socket.path ("" = /run/behaved under systemd, else a user path)
  std::string socket_mode = "0660";  // socket.mode (octal)
  std::string socket_group;          // socket.group: owner group
  std::string control_group;         // socket.control_group: may change
  int max_clients = 64;              // socket.max_clients
  int max_clients_per_user = 8;      // socket.max_clients_per_user: an unprivileged peer's cap
  int reserved_clients = 8;          // socket.reserved_clients: only privileged peers use these
  double idle_timeout_s = 30.0;      // socket.idle_timeout_s: a silent non-watcher is closed

  std::string plugin_dir;  // plugins.dir (empty: the built-in default)
  std::string state_dir;   // plugins.state_dir: persisted quarantines ("" = $STATE_DIRECTORY, else
                           // /tmp/behaved-state-UID)
  std::vector<BehaviourConfig> behaviours;  // [[behaviour]], highest priority first
};

// Parses and validates; every error names file:line:column and the key.
Result<Config> load_config(const std::string& path);
// The same for text in memory, named `source` in errors (the config fuzzer uses it).
Result<Config> parse_config(std::string_view text, const std::string& source);

// Every key the parser reads ("robot.baud", "behaviour.name", "behaviour.params"), with the
// values it accepts where it checks them ("19200, 57600 or 115200", "0..98"; "" if any value
// of the type will do): behaved.toml(5) is generated from this, so it cannot miss a key.
std::map<std::string, std::string> config_catalogue();

}  // namespace behave::core
