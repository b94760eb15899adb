#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# scripts/fleet 3 as a user runs it: three robots come up on one broker in auto, a command
# published on the broker changes one robot's mode, and on SIGTERM everything stops: the
# script, every bridge, behaved (each stops its robot), simulator and the broker.
# Usage: fleet_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
. "$1/tests/packaging/lib.sh"
src=$1 build=$(realpath "$2")
run=$(mktemp -d "${TMPDIR:-/tmp}/fleet-test.XXXXXX")
out=$run/out
free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
port=$(free_port) ws_port=$(free_port)
cleanup() { pkill -f "$run/" 2>/dev/null || true; rm -rf "$run"; }
trap cleanup EXIT

FLEET_DIR=$run/fleet FLEET_SKIP_BUILD=1 BUILD_DIR=$build FLEET_PORT=$port FLEET_WS_PORT=$ws_port \
  "$src/scripts/fleet" 3 >"$out" 2>&1 &
fleet=$!
await() {  # await PATTERN: the fleet's output shows it within 60 s
  for _ in $(seq 600); do grep -aqE -- "$1" "$out" && return 0; sleep 0.1; done
  cat "$out"; fail "no '$1' from scripts/fleet"
}
for robot in r01 r02 r03; do
  await "^$robot availability online$"
  await "^$robot mode auto$"
done
await "fleet: 3 robots in auto"
# A command on the broker, as Home Assistant or the browser map sends it.
mosquitto_pub -h 127.0.0.1 -p "$port" -t behave/r02/command -m '{"id":"t1","command":"mode","mode":"idle"}'
await "^r02 mode idle$"

kill -TERM "$fleet"
for _ in $(seq 300); do kill -0 "$fleet" 2>/dev/null || break; sleep 0.1; done
kill -0 "$fleet" 2>/dev/null && fail "scripts/fleet still runs 30 s after SIGTERM"
grep -aq "fleet: stopped (3 robots)" "$out" || { cat "$out"; fail "no clean stop"; }
left=$(pgrep -af "$run/fleet" || true)
[ -z "$left" ] || fail "left running: $left"
for robot in r01 r02 r03; do
  expect_grep "stopping the robot and exiting" "$run/fleet/$robot/behaved.log"
  expect_grep "stopped$" "$run/fleet/$robot/behave-mqtt.log"
done
echo "fleet: 3 robots up on one broker, a command taken, everything stopped on SIGTERM"
