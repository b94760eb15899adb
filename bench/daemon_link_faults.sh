#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# Never-sent frames taken by the real daemon: behave-sim serves FRAMES frames (default 10^6)
# on a pty at --speed SPEED (default 100) with one fault at a time (1% of bytes dropped,
# inserted or substituted; 1% of frames with a corrupt checksum), and behaved (the shipped
# config and plugins, in auto) reads them. Both write a digest of every frame (the sim: as
# sent, before the fault; behaved: each frame it took and handed to the controller); a
# digest behaved took that the sim never sent is a never-sent frame acted on.
#   bench/daemon_link_faults.sh [FRAMES] [SPEED] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-1000000}
speed=${2:-100}
build=${3:-build}
dir=$(mktemp -d); [ -z "${KEEP:-}" ] || echo "keeping $dir" >&2
sim_pid='' pid=''
trap 'kill $sim_pid $pid 2>/dev/null || true; [ -n "${KEEP:-}" ] || rm -rf "$dir"' EXIT
seconds=$(python3 -c "print($frames * 0.015)")
echo "| fault | frames sent | frames taken by behaved | never sent, taken | rejected by the checks | checksum errors |"
echo "|---|---|---|---|---|---|"
for fault in ${FAULTS:-drop-byte insert-byte substitute-byte corrupt-checksum}; do
  rm -f "$dir"/*
  "$build/sim/behave-sim" serve --world config/worlds/seed-arena.toml --link "$dir/create2" \
    --speed "$speed" --duration "$seconds" --trace-frames "$dir/sent" \
    "--$fault-probability" "${RATE:-0.01}" > "$dir/sim.out" &
  sim_pid=$!
  until grep -q device: "$dir/sim.out" 2>/dev/null; do sleep 0.05; done
  sed -e "s|^device = .*|device = \"$dir/create2\"|" -e 's|^start_mode = .*|start_mode = "auto"|' \
    -e 's|^realtime_priority = .*|realtime_priority = 0|' -e 's|^lock_memory = .*|lock_memory = false|' \
    -e "s|^path = \"\" .*|path = \"$dir/behaved.sock\"|" config/behaved.toml > "$dir/behaved.toml"
  "$build/daemon/behaved" --config "$dir/behaved.toml" --plugin-dir "$build/plugins" \
    --trace-frames "$dir/taken" 2> "$dir/behaved.err" &
  pid=$!
  until [ -S "$dir/behaved.sock" ]; do sleep 0.05; done
  wait $sim_pid || true
  stats=$(printf '{"class":"stats"}\n' | timeout 5 python3 -c '
import socket, sys
s = socket.socket(socket.AF_UNIX); s.connect(sys.argv[1]); f = s.makefile("rw")
f.readline(); f.write(sys.stdin.read()); f.flush(); print(f.readline().strip())' "$dir/behaved.sock")
  kill -TERM $pid; wait $pid || true
  forged=$(awk 'NR == FNR { sent[$1]; next } !($1 in sent)' "$dir/sent" "$dir/taken" | wc -l)
  python3 -c '
import json, sys
s = json.loads(sys.argv[1])["link"]
print("| 1%% %s | %s | %s | **%s** | %s | %s |" % (sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5],
      s["frames_rejected"], s["checksum_errors"]))' "$stats" "$fault" \
    "$(wc -l < "$dir/sent")" "$(wc -l < "$dir/taken")" "$forged"
done
