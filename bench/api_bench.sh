#!/usr/bin/env bash
# The socket API benchmark: behave-sim + behaved (three stand-in behaviours), then bench_api.
#   bench/api_bench.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build=${2:-build}
dir=$(mktemp -d)
trap 'kill $daemon_pid $sim_pid 2>/dev/null || true; rm -rf "$dir"' EXIT
"$build/sim/behave-sim" serve --world config/worlds/seed-arena.toml --link "$dir/create2" > "$dir/sim.out" &
sim_pid=$!
until grep -q device: "$dir/sim.out" 2>/dev/null; do sleep 0.1; done
cat > "$dir/behaved.toml" <<TOML
[robot]
device = "$dir/create2"
[socket]
path = "$dir/behaved.sock"
max_clients = 128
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
[[behaviour]]
name = "wall_following"
plugin = "test_scripted"
TOML
"$build/daemon/behaved" --config "$dir/behaved.toml" 2> "$dir/behaved.err" &
daemon_pid=$!
until [ -S "$dir/behaved.sock" ]; do sleep 0.1; done
"$build/bench/bench_api" "$dir/behaved.sock" "$seconds"
