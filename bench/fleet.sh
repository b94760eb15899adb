#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The fleet on one machine (issue #18), measured: scripts/fleet with 1 robot and then with N
# (default 20), one after the other in the same run, each measured by bench/fleet_measure.py
# for WINDOW_S seconds (default 30) after every robot is online, then COMMANDS mode commands
# (default 20) published on the broker. Prints a markdown table.
#   bench/fleet.sh [N] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-20}
build=$(realpath "${2:-build}")
work=$(mktemp -d)
trap 'pkill -f "$work/" 2>/dev/null || true; rm -rf "$work"' EXIT
free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }

measure() {  # measure ROBOTS: one JSON line
  local robots=$1 port ws fleet
  port=$(free_port) ws=$(free_port)
  FLEET_DIR=$work/fleet-$robots FLEET_SKIP_BUILD=1 FLEET_QUIET=1 BUILD_DIR=$build \
    FLEET_PORT=$port FLEET_WS_PORT=$ws scripts/fleet "$robots" >"$work/fleet-$robots.log" 2>&1 &
  fleet=$!
  /usr/bin/python3 bench/fleet_measure.py --port "$port" --fleet-dir "$work/fleet-$robots" --robots "$robots" \
    --ctl "$build/cli/behavectl" --window-s "${WINDOW_S:-30}" --commands "${COMMANDS:-20}"
  kill -TERM "$fleet"
  wait "$fleet" || true
}
one=$(measure 1)
many=$(measure "$n")
/usr/bin/python3 - "$one" "$many" <<'PY'
import json, sys
rows = [json.loads(a) for a in sys.argv[1:]]
print("| robots | broker messages/s (all topics, to one '#' subscriber) | behaved wake lateness p99, median / worst robot | worst single wake | sense-to-act p99, median / worst robot | missed cycles / ticks | command to its result (mode changed in behaved), p50 / max | command to the retained mode topic (2 Hz state), p50 / max |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    print("| %d | %.1f | %d / %d µs | %.1f ms | %d / %d µs | %d / %d | %.1f / %.1f ms (%d of %d) | %.0f / %.0f ms (%d of %d) |" % (
        r["robots"], r["messages_per_s"], r["lateness_p99_us_median"], r["lateness_p99_us_max"],
        r["lateness_max_us_max"] / 1000, r["sense_to_act_p99_us_median"],
        r["sense_to_act_p99_us_max"], r["missed_cycles"], r["ticks"],
        r["to_result_ms_p50"], r["to_result_ms_max"], r["results"], r["commands"],
        r["to_mode_topic_ms_p50"], r["to_mode_topic_ms_max"], r["mode_topics"], r["commands"]))
PY
