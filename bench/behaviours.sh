#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The measured goals of the behaviours (bench/RESULTS.md), with the shipped config's
# behaviours and defaults, in behave-sim's lockstep runner:
#   docking: dock-approach, seed-arena and room, TRIALS seeded trials each (default 500); a
#     trial succeeds when it charges within 5 minutes and is still charging when the 60 s
#     hold after its first charging ends; roll-offs, drive-offs and losses of charging on the
#     contacts within the hold are counted, and falls;
#   robustness: seed-arena and room with each uncertain (⚠) dock and receiver value at the
#     ends of its plausible range, with sensor noise on, and with everything at its worst;
#   wall following: corners, both sides.
#   held-out homes (config/worlds/homes, written after the behaviours and never tuned on
#     before they were measured): each with the shipped defaults, with all the worst beam
#     and receiver ends and noise at once, and the original decision table beside;
#   unseen homes (config/worlds/unseen, written in session 25 after every other choice):
#     each with the shipped defaults (not in the default set: name the section);
# Prints markdown tables. Usage: bench/behaviours.sh [TRIALS] [BUILD_DIR] [SECTIONS]
# SECTIONS: any of docking, homes, unseen, robustness, walls (default all but unseen); JOBS threads (default 2);
# ROBUST_TRIALS for the robustness and worst-at-once rows (default TRIALS); ROBUST_WORLDS
# the worlds of the robustness rows (default "seed-arena room"; bench/robustness_matrix.py
# turns those rows into a table of variant by world).
set -euo pipefail
cd "$(dirname "$0")/.."
trials=${1:-500}
build=${2:-build}
sections=${3:-docking homes robustness walls}
robust_trials=${ROBUST_TRIALS:-$trials}
jobs=${JOBS:-2}
sim=$build/sim/behave-sim
config=config/behaved.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# "docked 99.6% (95% CI ...), median time to dock 33.2 s, 0 left ..., 0.01 bumps/m"
docking_row() {  # docking_row LABEL WORLD [--set ...]; N= and CONFIG= override
  local label=$1 world=$2
  shift 2
  local out
  out=$("$sim" run --world "config/worlds/$world.toml" --config "${CONFIG:-$config}" \
    --trials "${N:-$trials}" --jobs "$jobs" --json "$@" | tail -1)
  python3 - "$label" "$world" "$out" <<'PY'
import json, sys
label, world, s = sys.argv[1], sys.argv[2], json.loads(sys.argv[3])
lo, hi = s["success_rate_ci95"]
median = s['median_time_to_dock_s']
median = "none docked" if median is None else f"{median:.1f} s"
print(f"| {label} | {world} | {100*s['success_rate']:.1f}% ({s['successes']}/{s['trials']}) "
      f"| {100*lo:.1f}–{100*hi:.1f}% | {median} "
      f"| {s['roll_offs']} / {s['drive_offs']} / {s['charging_losses']} | {s['falls']} "
      f"| {s['bumps_per_m']:.2f} |")
PY
}

docking_header() {
  echo "| variant | world | docked within 5 min, still charging when the 60 s hold ends | 95% CI | median time to dock | in the hold: rolled off / drove off / lost charging on the contacts | falls | bumps/m |"
  echo "|---|---|---|---|---|---|---|---|"
}

if [[ " $sections " == *" docking "* ]]; then
echo "### Docking, $trials trials per world"
echo
docking_header
for world in dock-approach seed-arena room; do
  docking_row "shipped defaults" "$world"
done
# Homes written after the behaviours were tuned (the detour was tuned on dining).
for world in two-rooms hallway l-flat dining; do
  docking_row "shipped defaults, other homes" "$world"
done
fi

noise=(--set noise.ir_dropout=0.1 --set noise.light_bump_sd=30 --set noise.cliff_signal_sd=30
  --set noise.wheel_slip_sd=0.05)
worst=(--set dock.buoy_lobe_deg=25 --set dock.buoy_overlap_deg=6 --set dock.buoy_range_mm=1500
  --set dock.force_field_radius_mm=500 --set receivers.side_fov_deg=60
  --set receivers.omni_fov_deg=220 --set receivers.side_range_scale=0.7
  --set receivers.side_yaw_deg=20 --set receivers.omni_forward_mm=110 "${noise[@]}")

if [[ " $sections " == *" homes "* ]]; then
# The original table, with the lineup-only params taken out of the config.
sed -e 's/^strategy = "lineup"/strategy = "seed"/' -e '/^# side_yaw_deg\|^# omni_forward_mm\|^# detour/d' \
  "$config" >"$work/seed.toml"
homes=$(cd config/worlds && ls homes/*.toml | sed 's/\.toml$//')
echo
echo "### Held-out homes, $trials trials per world (all the worst at once: $robust_trials)"
echo
docking_header
for world in $homes; do
  docking_row "shipped defaults" "$world"
  N=$robust_trials docking_row "all of the worst ends at once, with noise" "$world" "${worst[@]}"
  N=$robust_trials CONFIG="$work/seed.toml" docking_row "the original table (seed)" "$world"
done
fi

if [[ " $sections " == *" unseen "* ]]; then
# Homes written after every choice so far (config/worlds/unseen), measured as shipped.
echo
echo "### Unseen homes, $trials trials per world"
echo
docking_header
for world in $(cd config/worlds && ls unseen/*.toml | sed 's/\.toml$//'); do
  docking_row "shipped defaults" "$world"
done
fi

if [[ " $sections " == *" robustness "* ]]; then
echo
echo "### Robustness, $robust_trials trials per row"
echo
docking_header
for world in ${ROBUST_WORLDS:-seed-arena room}; do
  for set in dock.buoy_lobe_deg=25 dock.buoy_lobe_deg=30 dock.buoy_overlap_deg=6 \
      dock.buoy_overlap_deg=14 dock.buoy_range_mm=1500 dock.buoy_range_mm=2500 \
      dock.force_field_radius_mm=500 dock.force_field_radius_mm=600 \
      receivers.side_fov_deg=60 receivers.side_fov_deg=140 receivers.side_yaw_deg=20 \
      receivers.side_yaw_deg=50 receivers.omni_fov_deg=220 receivers.side_range_scale=0.7 \
      receivers.omni_forward_mm=110 receivers.omni_forward_mm=180; do
    N=$robust_trials docking_row "\`$set\`" "$world" --set "$set"
  done
  N=$robust_trials docking_row \
    "sensor noise on (IR dropout 10%, light-bump and cliff σ 30, wheel slip σ 5%)" \
    "$world" "${noise[@]}"
  N=$robust_trials docking_row "all of the worst ends at once, with noise" "$world" "${worst[@]}"
done
fi
[[ " $sections " == *" walls "* ]] || exit 0

# Wall following alone: obstacle avoidance, then wall following on one side.
for side in right left; do
  cat >"$work/$side.toml" <<TOML
[control]
realtime_priority = 0
lock_memory = false
[[behaviour]]
name = "obstacle_avoidance"
[[behaviour]]
name = "wall_following"
[behaviour.params]
side = "$side"
TOML
done
echo
echo "### Wall following in corners, $trials trials per side, 120 s each"
echo
echo "| side | RMS wall-distance error, straight walls (target gap 30 mm) | error samples | time away from any wall (> 300 mm), of the following time | bumps per metre | longest dwell within 250 mm, worst trial | trials with a dwell over 10 s |"
echo "|---|---|---|---|---|---|---|"
for side in right left; do
  start=0
  [ "$side" = left ] && start=1
  "$sim" run --world config/worlds/corners.toml --config "$work/$side.toml" --trials "$trials" \
    --time-limit 120 --start "$start" --jobs "$jobs" --json >"$work/$side.json"
  python3 - "$side" "$work/$side.json" <<'PY'
import json, sys
side, path = sys.argv[1], sys.argv[2]
rows = [json.loads(l) for l in open(path)]
s = rows[-1]
over = sum(1 for r in rows[:-1] if r["max_dwell_s"] > 10)
rms = "no samples" if s['wall_error_rms_mm'] is None else f"{s['wall_error_rms_mm']:.1f} mm"
away = "never followed" if s['wall_away_fraction'] is None else f"{100*s['wall_away_fraction']:.1f}%"
print(f"| {side} | {rms} | {s['wall_samples']} | {away} | {s['bumps_per_m']:.3f} | {s['max_dwell_s']:.1f} s | {over} of {s['trials']} |")
PY
done
