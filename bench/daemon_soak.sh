#!/usr/bin/env bash
# The daemon against the simulator on a pty for SECONDS (default 60): its CPU% and peak RSS,
# and its own statistics line at exit (wake lateness, sense-to-act on the pty, frames).
#   bench/daemon_soak.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build}
dir=$(mktemp -d)
trap 'kill $sim_pid 2>/dev/null || true; rm -rf "$dir"' EXIT

"$build/sim/behave-sim" serve --world config/worlds/seed-arena.toml --link "$dir/create2" > "$dir/sim.out" &
sim_pid=$!
until grep -q device: "$dir/sim.out" 2>/dev/null; do sleep 0.1; done
cat > "$dir/behaved.toml" <<TOML
[robot]
device = "$dir/create2"
[control]
seed = 1
[plugins]
dir = "$PWD/$build/test-plugins"
[[behaviour]]
name = "docking"
plugin = "test_scripted"
[behaviour.params]
propose = "never"
[[behaviour]]
name = "obstacle_avoidance"
plugin = "test_scripted"
[behaviour.params]
propose = "on_bump"
left_mm_s = -100
right_mm_s = 100
[[behaviour]]
name = "wall_following"
plugin = "test_scripted"
[behaviour.params]
left_mm_s = 150
right_mm_s = 140
TOML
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
