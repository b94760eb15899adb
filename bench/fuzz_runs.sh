#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The long fuzz runs behind bench/RESULTS.md: each target for FUZZ_RUNS inputs (default
# 10^7) from its seed corpus, one after another, with the tree instrumented for coverage
# and ASan/UBSan (scripts/fuzz builds it). Prints per target the runs, the crashes (a crash
# ends the run non-zero), the edges covered and the time. With MERGE=1 the inputs that
# added coverage are merged, minimised, into tests/fuzz/corpus/, which CI's short runs
# start from.
set -euo pipefail
cd "$(dirname "$0")/.."

runs=${FUZZ_RUNS:-10000000}
# Inputs up to this long (bytes): a kilobyte holds 14 whole stream frames or a long config.
max_len=${FUZZ_MAX_LEN:-1024}
build_dir=${BUILD_DIR:-build-fuzz}
targets=(${FUZZ_TARGETS:-stream_parser sensor_stream command_reader api_request config world})
FUZZ_SECONDS=0 FUZZ_BUILD_ONLY=1 scripts/fuzz

for target in "${targets[@]}"; do
  work=$(mktemp -d)
  cp tests/fuzz/corpus/"$target"/* "$work"/
  log=$(mktemp)
  start=$(date +%s)
  rc=0
  "$build_dir/tests/fuzz/fuzz_$target" -runs="$runs" -max_len="$max_len" -print_final_stats=1 \
    "$work" >"$log" 2>&1 || rc=$?
  seconds=$(($(date +%s) - start))
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1 || true)
  executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  echo "fuzz $target: runs=$executed rc=$rc seconds=$seconds max_len=$max_len ${done_line#*DONE}"
  if [ "$rc" -ne 0 ]; then
    tail -n 40 "$log"
    exit "$rc"
  fi
  if [ "${MERGE:-0}" = 1 ]; then
    merged=$(mktemp -d)
    "$build_dir/tests/fuzz/fuzz_$target" -merge=1 -max_len="$max_len" "$merged" \
      tests/fuzz/corpus/"$target" "$work" >/dev/null 2>&1
    rm -f tests/fuzz/corpus/"$target"/*
    for f in "$merged"/*; do cp "$f" tests/fuzz/corpus/"$target"/; done
    kept_cov=$("$build_dir/tests/fuzz/fuzz_$target" -runs=0 -max_len="$max_len" \
      tests/fuzz/corpus/"$target" 2>&1 | grep -Eo 'INITED cov: [0-9]+ ft: [0-9]+' | tail -n 1)
    echo "fuzz $target: corpus kept: $(ls tests/fuzz/corpus/"$target" | wc -l) inputs, ${kept_cov#INITED }"
    rm -rf "$merged"
  fi
  rm -rf "$work" "$log"
done
