#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The daemon against the simulator on a pty for SECONDS (default 60): its CPU% and peak RSS,
# and its own statistics line at exit (wake lateness, sense-to-act on the pty, frames).
#   bench/daemon_soak.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build}
source bench/lib.sh
trap 'kill $sim_pid 2>/dev/null || true; rm -rf "$dir"' EXIT
start_sim "$build"
write_config "$build" "" > "$dir/behaved.toml"
"$build/daemon/behaved" --config "$dir/behaved.toml" 2> "$dir/behaved.err" &
pid=$!
sleep 2  # past start-up
ticks=$(getconf CLK_TCK)
read -r u0 s0 < <(awk '{print $14, $15}' /proc/$pid/stat)
sleep "$seconds"
read -r u1 s1 < <(awk '{print $14, $15}' /proc/$pid/stat)
rss_kb=$(awk '/VmHWM/ {print $2}' /proc/$pid/status)
kill -TERM $pid
wait $pid
cpu=$(awk -v a=$((u1 + s1 - u0 - s0)) -v t="$ticks" -v s="$seconds" 'BEGIN {printf "%.2f", 100 * a / t / s}')
echo "behaved over ${seconds} s: CPU ${cpu}% of one core, peak RSS ${rss_kb} KiB"
grep statistics "$dir/behaved.err" | sed 's/^<6>//'
