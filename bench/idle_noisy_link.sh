#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# behaved in idle against behave-sim on a noisy cable for SECONDS (default 600): 1% of the
# bytes the robot sends are lost and 5 bursts of garbage a second are inserted. Counts, from
# the simulator's echo of what it received, the moving Drive Direct commands and the Safe or
# Full commands (there should be none), and the daemon's own rejection counters.
#   bench/idle_noisy_link.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
build=${2:-build}
dir=$(mktemp -d)
trap 'kill $sim_pid $pid 2>/dev/null || true; rm -rf "$dir"' EXIT
"$build/sim/behave-sim" serve --world config/worlds/seed-arena.toml --link "$dir/create2" --echo \
  --drop-byte-probability 0.01 --garbage-bursts-per-s 5 > "$dir/sim.out" &
sim_pid=$!
until grep -q device: "$dir/sim.out" 2>/dev/null; do sleep 0.1; done
sed -e "s|^device = .*|device = \"$dir/create2\"|" -e 's|^start_mode = .*|start_mode = "idle"|' \
  -e 's|^realtime_priority = .*|realtime_priority = 0|' -e 's|^lock_memory = .*|lock_memory = false|' \
  -e "s|^path = \"\" .*|path = \"$dir/behaved.sock\"|" config/behaved.toml > "$dir/behaved.toml"
"$build/daemon/behaved" --config "$dir/behaved.toml" --plugin-dir "$build/plugins" 2> "$dir/behaved.err" &
pid=$!
sleep "$seconds"
stats=$(printf '{"class":"stats"}\n' | timeout 5 python3 -c '
import socket, sys
s = socket.socket(socket.AF_UNIX); s.connect(sys.argv[1]); f = s.makefile("rw")
f.readline(); f.write(sys.stdin.read()); f.flush(); print(f.readline().strip())' "$dir/behaved.sock")
kill -TERM $pid; wait $pid || true
kill $sim_pid; wait $sim_pid 2>/dev/null || true
moving=$(grep '^rx .*op=145 ' "$dir/sim.out" | grep -vc 'data=0,0,0,0' || true)
modes=$(grep -cE '^rx .*op=(131|132) ' "$dir/sim.out" || true)
echo "idle for ${seconds} s on a noisy link: ${moving} moving drive commands, ${modes} Safe/Full commands"
echo "daemon mode changes logged: $(grep -c 'mode: ' "$dir/behaved.err" || true)"
python3 -c '
import json, sys
s = json.loads(sys.argv[1])["link"]
print("frames", s["frames"], "checksum errors", s["checksum_errors"], "frames rejected", s["frames_rejected"],
      "rejections", s["rejections"], "hazard stops", s["hazard_stops"], "bytes skipped", s["bytes_skipped"])' "$stats"
