#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# From the daemon's first byte to the robot (its Start) to its first moving drive, as
# behave-sim received them (its echo's CLOCK_MONOTONIC stamps), RUNS times (default 10):
# behaved with three stand-in behaviours (bench/lib.sh), start_mode = "auto".
#   bench/startup_to_drive.sh [RUNS] [BUILD_DIR]
# SIM_ARGS: more behave-sim serve flags (e.g. "--wire-both-ways --adapter-latency-ms 1");
# KEEP_ECHO=FILE keeps the last run's behave-sim echo there.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-10}
build=${2:-build}
source bench/lib.sh
trap 'kill ${daemon_pid:-} ${sim_pid:-} 2>/dev/null || true; rm -rf "$dir"' EXIT
results=()
for _ in $(seq "$runs"); do
  "$build/sim/behave-sim" serve --world config/worlds/seed-arena.toml --link "$dir/create2" \
    --echo ${SIM_ARGS:-} > "$dir/sim.out" &
  sim_pid=$!
  until grep -q device: "$dir/sim.out" 2>/dev/null; do sleep 0.05; done
  write_config "$build" "" > "$dir/behaved.toml"
  sed -i 's|^start_mode = .*|start_mode = "auto"\nrealtime_priority = 0\nlock_memory = false|' "$dir/behaved.toml"
  "$build/daemon/behaved" --config "$dir/behaved.toml" 2> "$dir/behaved.err" &
  daemon_pid=$!
  until grep -q '^rx .*op=145 .*data=' "$dir/sim.out" 2>/dev/null &&
    grep '^rx .*op=145 ' "$dir/sim.out" | grep -vq 'data=0,0,0,0'; do sleep 0.05; done
  kill $daemon_pid; wait $daemon_pid 2>/dev/null || true
  kill $sim_pid; wait $sim_pid 2>/dev/null || true
  results+=("$(python3 - "$dir/sim.out" <<'PY'
import re, sys
start = drive = None
for line in open(sys.argv[1]):
    m = re.search(r"op=(\d+) .*data=([\d,]*).*wall=([\d.]+)", line)
    if not line.startswith("rx ") or not m: continue
    op, data, wall = int(m.group(1)), m.group(2), float(m.group(3))
    if op == 128 and start is None: start = wall
    if op == 145 and data != "0,0,0,0" and drive is None: drive = wall
print(f"{1000 * (drive - start):.1f}")
PY
)")
  if [ -n "${KEEP_ECHO:-}" ]; then cp "$dir/sim.out" "$KEEP_ECHO"; fi
  rm -f "$dir/sim.out"
done
printf '%s\n' "${results[@]}" | sort -n | python3 -c '
import sys
v = [float(x) for x in sys.stdin]
print(f"Start to first moving drive over {len(v)} runs: median {v[len(v)//2]:.1f} ms, min {v[0]:.1f}, max {v[-1]:.1f}")'
