// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The real behave-sim on a real pty and the real behaved against it, with the simulator's
// --echo lines (every command the robot received) read back as the wire's record.
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace behave::test {

struct Rx {
  double t = 0;
  int op = -1;
  std::vector<int> data;
  std::string mode;
  std::string event;  // set for "event" lines instead
  double wall = 0;    // CLOCK_MONOTONIC seconds when the simulator took the command
  int baud = 0;       // host_claimed: the line speed the host set
};

inline std::optional<Rx> parse_echo(const std::string& line) {
  Rx rx;
  std::istringstream in(line);
  std::string kind, field;
  in >> kind;
  if (kind != "rx" && kind != "event") return std::nullopt;
  while (in >> field) {
    const auto eq = field.find('=');
    if (eq == std::string::npos) {
      rx.event = field;
      continue;
    }
    const auto key = field.substr(0, eq), value = field.substr(eq + 1);
    if (key == "t") rx.t = std::stod(value);
    if (key == "wall") rx.wall = std::stod(value);
    if (key == "op") rx.op = std::stoi(value);
    if (key == "mode") rx.mode = value;
    if (key == "baud") rx.baud = std::stoi(value);
    if (key == "data") {
      std::istringstream bytes(value);
      std::string b;
      while (std::getline(bytes, b, ','))
        rx.data.push_back(std::stoi(b));
    }
  }
  return rx;
}

class DaemonRig {
 public:
  explicit DaemonRig(std::string world_path, std::vector<std::string> sim_args = {})
      : dir_(scratch_dir()), link_(dir_ + "/create2") {
    std::vector<std::string> argv{BEHAVE_SIM_BIN, "serve", "--world", std::move(world_path),
                                  "--link",       link_,   "--echo"};
    argv.insert(argv.end(), sim_args.begin(), sim_args.end());
    sim_ = std::make_unique<Process>(argv);
    ready_ = sim_->read_line(10s).has_value();
  }
  ~DaemonRig() {
    daemon_.reset();
    sim_.reset();
    std::filesystem::remove_all(dir_);
  }

  // A config with the robot on this rig's pty, the test plugins, `control` lines in the
  // [control] table, `socket` lines in [socket], `robot` lines in [robot] and `extra` TOML
  // after.
  std::string write_config(const std::string& extra, const std::string& name = "behaved.toml",
                           const std::string& control = "", const std::string& socket = "",
                           const std::string& robot = "") {
    const auto path = dir_ + "/" + name;
    std::ofstream(path) << "[robot]\ndevice = \"" << link_ << "\"\n"
                        << robot << "\n[control]\nrealtime_priority = 0\n"
                        << "lock_memory = false\nseed = 7\n"
                        << (control.find("start_mode") == std::string::npos
                                ? "start_mode = \"auto\"\n"
                                : "")
                        << control << "\n[plugins]\ndir = \"" << BEHAVE_TEST_PLUGIN_DIR << "\"\n"
                        << "state_dir = \"" << dir_ << "/state\"\n\n"
                        << "[socket]\npath = \"" << socket_path() << "\"\n"
                        << socket << "\n"
                        << extra;
    return path;
  }

  void start_daemon(const std::string& config_path, std::vector<std::string> extra = {},
                    std::vector<std::string> env = {}) {
    std::vector<std::string> argv{BEHAVE_DAEMON_BIN, "--config", config_path};
    argv.insert(argv.end(), extra.begin(), extra.end());
    daemon_ = std::make_unique<Process>(argv, std::move(env));
  }

  // The next echo line that satisfies `match`, within `timeout`.
  template <class Match>
  std::optional<Rx> wait_for(Match match, std::chrono::milliseconds timeout = 15s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      auto line = sim_->read_line(left);
      if (!line) return std::nullopt;
      auto rx = parse_echo(*line);
      if (!rx) continue;
      seen_.push_back(*rx);
      if (match(*rx)) return rx;
    }
  }
  // Now, on the simulator's clock (CLOCK_MONOTONIC): taken when a test asks for something,
  // so that its wait skips every record from before the request (a Start sent at start-up
  // is no evidence that "idle" sent one).
  using Mark = double;
  static Mark mark() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  // The next echo line received at or after `since` that satisfies `match`.
  template <class Match>
  std::optional<Rx> wait_for_after(Mark since, Match match,
                                   std::chrono::milliseconds timeout = 15s) {
    return wait_for([&](const Rx& rx) { return rx.wall >= since && match(rx); }, timeout);
  }
  std::optional<Rx> wait_for_op(int op, std::chrono::milliseconds timeout = 15s) {
    return wait_for([op](const Rx& rx) { return rx.op == op; }, timeout);
  }
  std::optional<Rx> wait_for_event(const std::string& event,
                                   std::chrono::milliseconds timeout = 15s) {
    return wait_for([event](const Rx& rx) { return rx.event == event; }, timeout);
  }

  std::string socket_path() const { return dir_ + "/behaved.sock"; }
  bool ready() const { return ready_; }
  Process& sim() { return *sim_; }
  Process& daemon() { return *daemon_; }
  const std::string& dir() const { return dir_; }
  const std::vector<Rx>& seen() const { return seen_; }

 private:
  std::string dir_, link_;
  std::unique_ptr<Process> sim_, daemon_;
  bool ready_ = false;
  std::vector<Rx> seen_;
};

inline std::string shipped_world(const std::string& name) {
  return std::string(BEHAVE_SOURCE_DIR) + "/config/worlds/" + name + ".toml";
}

// [[behaviour]] entries for the scripted test plugin.
inline std::string scripted_behaviour(const std::string& name, double left_mm_s, double right_mm_s,
                                      const std::string& more = "") {
  std::ostringstream out;
  out << "[[behaviour]]\nname = \"" << name << "\"\nplugin = \"test_scripted\"\n"
      << more << "[behaviour.params]\nleft_mm_s = " << left_mm_s << "\nright_mm_s = " << right_mm_s
      << "\n\n";
  return out.str();
}

}  // namespace behave::test
