#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# behave-mqtt's unit verifies clean, its exposure is at most 2.0, it runs as behaved's user
# (so behaved lets it change modes), reaches the network but no device, and does not restart
# into a config error.
# Usage: mqtt_unit_test.sh UNIT
set -euo pipefail
. "$(dirname "$0")/lib.sh"
unit=$1

out=$(systemd-analyze verify --man=no "$unit" 2>&1) || fail "systemd-analyze verify: $out"
[ -z "$out" ] || fail "systemd-analyze verify is not clean: $out"
report=$(systemd-analyze security --offline=yes --no-pager "$unit" 2>&1) || true
exposure=$(sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p' <<<"$report")
[ -n "$exposure" ] || fail "no exposure level in: $report"
awk -v e="$exposure" 'BEGIN { exit !(e <= 2.0) }' || fail "exposure $exposure > 2.0"
echo "systemd-analyze security: exposure $exposure"

for key in 'ExecStartPre=.*behave-mqtt --check-config' Restart=on-failure \
    RestartPreventExitStatus=78 User=behaved 'After=behaved.service' PrivateDevices=yes \
    'RestrictAddressFamilies=AF_UNIX AF_INET AF_INET6'; do
  expect_grep "^$key" "$unit"
done
grep -q "^RuntimeDirectory=" "$unit" && fail "behave-mqtt must not own a runtime directory"
echo "behave-mqtt's unit checked"
