#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# How big a recording grows: behaved in auto with the shipped config and plugins against
# behave-sim in seed-arena, recorded by `behavectl record` for SECONDS (default 300), then
# the file's size per hour and its records by kind, read back with the format's checks.
#   bench/recording_rate.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
build=${2:-build}
dir=$(mktemp -d)
trap 'kill $sim_pid $pid 2>/dev/null || true; rm -rf "$dir"' EXIT
"$build/sim/behave-sim" serve --world config/worlds/seed-arena.toml --link "$dir/create2" \
  > "$dir/sim.out" &
sim_pid=$!
until grep -q device: "$dir/sim.out" 2>/dev/null; do sleep 0.1; done
sed -e "s|^device = .*|device = \"$dir/create2\"|" -e 's|^start_mode = .*|start_mode = "auto"|' \
  -e 's|^realtime_priority = .*|realtime_priority = 0|' -e 's|^lock_memory = .*|lock_memory = false|' \
  -e "s|^path = \"\" .*|path = \"$dir/behaved.sock\"|" \
  -e "s|^state_dir = \"\" .*|state_dir = \"$dir/state\"|" config/behaved.toml > "$dir/behaved.toml"
"$build/daemon/behaved" --config "$dir/behaved.toml" --plugin-dir "$build/plugins" 2> "$dir/behaved.err" &
pid=$!
until [ -S "$dir/behaved.sock" ]; do sleep 0.1; done
"$build/cli/behavectl" --socket "$dir/behaved.sock" record "$dir/run.bhr" --duration "$seconds" \
  2> "$dir/record.err"
cat "$dir/record.err"
bytes=$(stat -c %s "$dir/run.bhr")
python3 - "$bytes" "$seconds" <<'PY'
import sys
size, seconds = int(sys.argv[1]), float(sys.argv[2])
print(f"recording_rate: {size} bytes in {seconds:.0f} s = {size / seconds * 3600 / 2**20:.1f} MiB/hour")
PY
