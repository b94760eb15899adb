#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The lockstep runner's speed in every shipped world, with the shipped config and plugins:
# simulated seconds per CPU second with --jobs 1 (per core), the wall-clock speed-up of
# --jobs 2, and whether every trial's JSON is the same with 1 and with 2 jobs.
#   bench/sim_speed.sh [TRIALS] [BUILD_DIR]
# WORLDS: the world files (default config/worlds/*.toml; the held-out homes are
# config/worlds/homes/*.toml).
set -euo pipefail
cd "$(dirname "$0")/.."
trials=${1:-40}
build=${2:-build}
sim="$build/sim/behave-sim"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| world | simulated | --jobs 1, CPU | per core | --jobs 1, wall | --jobs 2, wall | speed-up | per-seed JSON, 1 against 2 |"
echo "|---|---|---|---|---|---|---|---|"
for world in ${WORLDS:-config/worlds/*.toml}; do
  name=$(basename "$world" .toml)
  for jobs in 1 2; do
    /usr/bin/time -o "$work/time-$jobs" -f "%U %S %e" "$sim" run --world "$world" \
      --config config/behaved.toml --plugin-dir "$build/plugins" --trials "$trials" \
      --jobs "$jobs" --json > "$work/out-$jobs.json"
  done
  same=identical
  cmp -s "$work/out-1.json" "$work/out-2.json" || same=DIFFERENT
  python3 - "$name" "$work" "$same" <<'PY'
import json, sys
name, work, same = sys.argv[1:]
simulated = sum(json.loads(l)["simulated_s"] for l in open(f"{work}/out-1.json")
                if '"TRIAL"' in l)
user1, sys1, wall1 = map(float, open(f"{work}/time-1").read().split()[-3:])
wall2 = float(open(f"{work}/time-2").read().split()[-1])
cpu = user1 + sys1
print(f"| {name} | {simulated:.0f} s | {cpu:.2f} s | {simulated / cpu:.0f}× | {wall1:.2f} s "
      f"| {wall2:.2f} s | {wall1 / wall2:.2f}× | {same} |")
PY
done
