#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# Sense-to-act and CPU on a pty, behaved beside a bare C reader (bench/bare_reader.c) in the
# same run. Measured from outside, by behave-sim's echo: from the CLOCK_MONOTONIC time a
# frame's last byte went out (--echo-frames) to the time the next Drive Direct was taken off
# the pty. Each program runs SECONDS (default 30) after 2 s of start-up; behaved has the
# three stand-in behaviours of bench/lib.sh in auto, driving.
#   bench/sense_to_act.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build=${2:-build}
source bench/lib.sh
trap 'kill ${prog_pid:-} ${sim_pid:-} 2>/dev/null || true; rm -rf "$dir"' EXIT

serve() {  # serve OUT: the simulator with its echo of commands and frames
  "$build/sim/behave-sim" serve --world config/worlds/seed-arena.toml --link "$dir/create2" \
    --echo --echo-frames > "$1" &
  sim_pid=$!
  until grep -q device: "$1" 2>/dev/null; do sleep 0.05; done
}
cpu_over() {  # cpu_over PID: "CPU% RSS_KB", per cent of one core over $seconds after 2 s
  sleep 2
  local ticks u0 s0 u1 s1
  ticks=$(getconf CLK_TCK)
  read -r u0 s0 < <(awk '{print $14, $15}' /proc/"$1"/stat)
  sleep "$seconds"
  read -r u1 s1 < <(awk '{print $14, $15}' /proc/"$1"/stat)
  awk -v a=$((u1 + s1 - u0 - s0)) -v t="$ticks" -v s="$seconds" 'BEGIN {printf "%.2f ", 100 * a / t / s}'
  awk '/VmHWM/ {print $2}' /proc/"$1"/status
}
report() {  # report NAME SIM_OUT CPU RSS_KB
  python3 - "$@" <<'PY'
import bisect, re, sys
name, path, cpu, rss = sys.argv[1:5]
frames, drives = [], []
for line in open(path):
    if line.startswith("frame wall="):
        frames.append(float(line.split("=")[1]))
    elif line.startswith("rx ") and " op=145 " in line:
        drives.append(float(re.search(r"wall=([\d.]+)", line).group(1)))
frames = frames[len(frames) // 10:]  # past start-up
latencies, answered = [], set()
for d in drives:
    i = bisect.bisect_right(frames, d) - 1
    if i < 0 or i in answered: continue
    answered.add(i)
    latencies.append(d - frames[i])
latencies.sort()
q = lambda p: 1e3 * latencies[min(len(latencies) - 1, int(p * len(latencies)))]
unanswered = len(frames) - 1 - len([i for i in answered if i < len(frames) - 1])
print(f"{name}: CPU {cpu}% of one core, peak RSS {int(rss) / 1024:.1f} MiB; sense-to-act "
      f"p50 {q(0.5):.3f} ms, p99 {q(0.99):.3f} ms, max {1e3 * latencies[-1]:.3f} ms; "
      f"frames without a drive {unanswered} of {len(frames)} ({100 * unanswered / len(frames):.2f}%)")
PY
}

serve "$dir/daemon.out"
write_config "$build" "" > "$dir/behaved.toml"
"$build/daemon/behaved" --config "$dir/behaved.toml" 2> "$dir/behaved.err" &
prog_pid=$!
read -r cpu rss_kb < <(cpu_over $prog_pid)
kill -TERM $prog_pid; wait $prog_pid || true
kill $sim_pid; wait $sim_pid 2>/dev/null || true
report behaved "$dir/daemon.out" "$cpu" "$rss_kb"
stream=$(grep -m1 '^rx .*op=148 ' "$dir/daemon.out" | sed 's/.*data=\([0-9,]*\).*/\1/' | tr , ' ')

serve "$dir/bare.out"
# shellcheck disable=SC2086
"$build/bench/bench_bare_reader" "$dir/create2" $((seconds + 3)) $stream > "$dir/bare.txt" &
prog_pid=$!
read -r cpu rss_kb < <(cpu_over $prog_pid)
wait $prog_pid || true
kill $sim_pid; wait $sim_pid 2>/dev/null || true
report "bare C reader" "$dir/bare.out" "$cpu" "$rss_kb"
