// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// How fast the daemon takes the robot back from a plugin that misbehaves, against behave-sim
// on a pty with real test plugins (the same rig as the integration tests):
//   - for each fault, from the fault's first tick to the zero drive on the wire, and to the
//     process's exit (or quarantine, for faults the daemon survives);
//   - SIGTERM to the stop sequence on the wire (its Start byte), with a behaving plugin and
//     with one stuck in step.
// The wire's times are those the simulator stamps on each command it takes off the pty
// (CLOCK_MONOTONIC, this process's clock too).
//   bench_supervisor [RUNS_PER_FAULT [SIGTERM_RUNS]]
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "support/daemon_rig.hpp"

namespace {

using behave::test::DaemonRig;
using behave::test::Rx;
using Wall = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr int after_steps = 30;  // good steps before the fault
constexpr double period_s = 0.015;

double wall_s() {
  return std::chrono::duration<double>(Wall::now().time_since_epoch()).count();
}

// Reads the simulator's echo lines.
class Wire {
 public:
  explicit Wire(DaemonRig& rig) : rig_(rig) {}
  template <class Match>
  std::optional<Rx> next(Match match, std::chrono::milliseconds timeout) {
    const double until = wall_s() + std::chrono::duration<double>(timeout).count();
    while (wall_s() < until) {
      const auto left = std::chrono::milliseconds(static_cast<int>((until - wall_s()) * 1000) + 1);
      auto line = rig_.sim().read_line(left);
      if (!line) return std::nullopt;
      auto rx = behave::test::parse_echo(*line);
      if (!rx) continue;
      if (match(*rx)) return rx;
    }
    return std::nullopt;
  }

 private:
  DaemonRig& rig_;
};

bool moving(const Rx& rx) {
  return rx.op == 145 && rx.data != std::vector<int>{0, 0, 0, 0};
}
bool zero_drive(const Rx& rx) {
  return rx.op == 145 && rx.data == std::vector<int>{0, 0, 0, 0};
}

std::string hostile(const std::string& fault) {
  return "[[behaviour]]\nname = \"hostile\"\nplugin = \"test_hostile\"\n[behaviour.params]\n"
         "fault = \"" +
         fault + "\"\nafter_steps = " + std::to_string(after_steps) + "\ndrive_mm_s = 200\n";
}

struct Sample {
  double to_zero_ms = -1, to_exit_ms = -1;
};

// The fault's first tick is the one after the plugin's last good drive (for "leak", whose
// over-budget steps still drive, from its last drive).
Sample run_fault(const std::string& fault) {
  DaemonRig rig(behave::test::shipped_world("seed-arena"));
  Wire wire(rig);
  rig.start_daemon(rig.write_config(hostile(fault)));
  double last_moving = -1;
  std::optional<Rx> zero;
  while (!zero) {
    const auto rx = wire.next([](const Rx& r) { return r.op == 145; }, 15s);
    if (!rx) return {};
    if (moving(*rx)) last_moving = rx->wall;
    if (zero_drive(*rx) && last_moving >= 0) zero = rx;
  }
  // A leak's last drive is its second over-budget step; the third is quarantined in its tick.
  const double fault_t = last_moving + (fault == "leak" ? 0.0 : period_s);
  Sample s;
  // The fault's tick is estimated from the drive before it; a tick that ran a little early
  // reads as slightly negative: it is counted as 0.
  s.to_zero_ms = std::max(0.0, (zero->wall - fault_t) * 1000);
  if (fault == "sleep" || fault == "leak") return s;  // the daemon survives these
  if (rig.daemon().wait_exit(10s)) s.to_exit_ms = (wall_s() - fault_t) * 1000;
  return s;
}

double sigterm_to_stop_ms(bool stuck) {
  DaemonRig rig(behave::test::shipped_world("seed-arena"));
  Wire wire(rig);
  const auto config =
      stuck ? rig.write_config(hostile("loop"), "behaved.toml", "stuck_limit_ms = 60000\n")
            : rig.write_config(behave::test::scripted_behaviour("cruise", 100, 100));
  rig.start_daemon(config);
  if (!wire.next(moving, 15s)) {
    std::fprintf(stderr, "no sample: it never drove\n");
    return -1;
  }
  if (stuck && !wire.next(zero_drive, 10s)) {  // the supervisor has it stopped
    std::fprintf(stderr, "no sample: no zero drive while stuck\n");
    return -1;
  }
  const double sent = wall_s();
  rig.daemon().signal(SIGTERM);
  const auto start = wire.next([](const Rx& rx) { return rx.op == 128; }, 10s);
  const auto status = rig.daemon().wait_exit(10s);
  if (!start)
    std::fprintf(stderr, "no sample: no Start byte after SIGTERM (exit %d)\n%s\n",
                 status.value_or(-1), rig.daemon().stderr_text().c_str());
  return start ? (start->wall - sent) * 1000 : -1;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

void report(const char* what, const std::vector<double>& v) {
  if (v.empty()) {
    std::printf("  %-28s no samples\n", what);
    return;
  }
  std::printf("  %-28s n=%-3zu p50 %7.1f ms  p99 %7.1f ms  max %7.1f ms\n", what, v.size(),
              quantile(v, 0.5), quantile(v, 0.99), *std::max_element(v.begin(), v.end()));
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 10;
  const int sigterm_runs = argc > 2 ? std::atoi(argv[2]) : 50;
  if (runs == 0) {  // SIGTERM with a stuck plugin only
    std::vector<double> v;
    for (int i = 0; i < sigterm_runs; ++i) {
      if (const double ms = sigterm_to_stop_ms(true); ms >= 0) v.push_back(ms);
    }
    report("with a plugin stuck in step", v);
    return 0;
  }
  std::printf("fault in step -> zero drive on the wire, -> process exit (%d runs each)\n", runs);
  for (const std::string fault :
       {"loop", "block", "sleep", "leak", "exit", "quick_exit", "abort", "segfault"}) {
    std::vector<double> zero, exit;
    for (int i = 0; i < runs; ++i) {
      const auto s = run_fault(fault);
      if (s.to_zero_ms >= 0) zero.push_back(s.to_zero_ms);
      if (s.to_exit_ms >= 0) exit.push_back(s.to_exit_ms);
    }
    std::printf("%s\n", fault.c_str());
    report("to zero drive", zero);
    if (fault != "sleep" && fault != "leak") report("to exit", exit);
  }
  std::printf("SIGTERM -> stop sequence on the wire (%d runs each)\n", sigterm_runs);
  for (const bool stuck : {false, true}) {
    std::vector<double> v;
    for (int i = 0; i < sigterm_runs; ++i) {
      if (const double ms = sigterm_to_stop_ms(stuck); ms >= 0) v.push_back(ms);
    }
    report(stuck ? "with a plugin stuck in step" : "with a behaving plugin", v);
  }
  return 0;
}
