#!/usr/bin/env bash
# The socket API benchmark: behave-sim + behaved (three stand-in behaviours), then bench_api.
#   bench/api_bench.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build=${2:-build}
source bench/lib.sh
trap 'kill ${daemon_pid:-} $sim_pid 2>/dev/null || true; rm -rf "$dir"' EXIT
start_sim "$build"
write_config "$build" "max_clients = 128" > "$dir/behaved.toml"
"$build/daemon/behaved" --config "$dir/behaved.toml" 2> "$dir/behaved.err" &
daemon_pid=$!
until [ -S "$dir/behaved.sock" ]; do sleep 0.1; done
"$build/bench/bench_api" "$dir/behaved.sock" "$seconds" "$daemon_pid"
