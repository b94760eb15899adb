#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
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
"$build/bench/bench_api" "$dir/behaved.sock" "$seconds" "$daemon_pid" | tee "$dir/bench.out"

# The reference in the same run: redis GET of a value as long as a STATUS reply, over a Unix
# socket, 1 and 8 clients back to back (Debian's redis-server and redis-tools; only this
# benchmark uses them).
if ! command -v redis-server > /dev/null || ! command -v redis-benchmark > /dev/null; then
  echo "redis reference skipped: apt-get install redis-server redis-tools"
  exit 0
fi
bytes=$(grep -o 'replies of [0-9]*' "$dir/bench.out" | head -1 | grep -o '[0-9]*$')
redis-server --port 0 --unixsocket "$dir/redis.sock" --save '' --appendonly no > /dev/null &
redis_pid=$!
trap 'kill ${daemon_pid:-} $sim_pid ${redis_pid:-} 2>/dev/null || true; rm -rf "$dir"' EXIT
until [ -S "$dir/redis.sock" ]; do sleep 0.1; done
redis-cli -s "$dir/redis.sock" SET 'key:__rand_int__' "$(head -c "$bytes" /dev/zero | tr '\0' x)" > /dev/null
for clients in 1 8; do
  printf 'redis GET of %s bytes, %s client(s): ' "$bytes" "$clients"
  redis-benchmark -s "$dir/redis.sock" -c "$clients" -n $((clients * 150000)) -t get -q |
    tr '\r' '\n' | grep -o 'GET: [0-9.]* requests per second.*' | tail -1
done
