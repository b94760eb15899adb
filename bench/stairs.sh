#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# Docking beside stairwells (config/worlds/stairs-*.toml): TRIALS seeded trials per world
# (default 2000) in Safe mode and in Full mode (where nothing but behaved's safety filter
# stops the robot at an edge). Prints a markdown table: docked, falls, and the longest time
# any trial held a cliff sensor over the drop.
#   bench/stairs.sh [TRIALS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
trials=${1:-2000}
build=${2:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed 's/^oi_mode = "safe"/oi_mode = "full"/' config/behaved.toml > "$work/full.toml"
echo "| world | OI mode | docked within 5 min | falls | longest at an edge | median time to dock |"
echo "|---|---|---|---|---|---|"
for world in stairs-dock stairs-landing room; do
  for mode in safe full; do
    config=config/behaved.toml
    [ "$mode" = full ] && config="$work/full.toml"
    out=$("$build/sim/behave-sim" run --world "config/worlds/$world.toml" --config "$config" \
      --plugin-dir "$build/plugins" --trials "$trials" --jobs "${JOBS:-2}" --json | tail -1)
    python3 - "$world" "$mode" "$out" <<'PY'
import json, sys
world, mode, s = sys.argv[1], sys.argv[2], json.loads(sys.argv[3])
median = s['median_time_to_dock_s']
median = "none docked" if median is None else f"{median:.1f} s"
print(f"| {world} | {mode} | {100*s['success_rate']:.2f}% ({s['successes']}/{s['trials']}) "
      f"| {s['falls']} | {s['max_at_edge_s']:.2f} s | {median} |")
PY
  done
done
