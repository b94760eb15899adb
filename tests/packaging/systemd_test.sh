#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The unit verifies clean and its exposure is at most 2.0; the sysusers, tmpfiles and udev
# files say what the unit and the README rely on.
# Usage: systemd_test.sh UNIT SOURCE_DIR
set -euo pipefail
. "$(dirname "$0")/lib.sh"
unit=$1 src=$2/systemd

expect_unit_verified_and_exposure_at_most_two "$unit"

for key in Type=notify WatchdogSec= Restart=on-failure 'ExecReload=/bin/kill -HUP \$MAINPID' \
    'ExecStopPost=-.*behaved --safe-stop' User=behaved SupplementaryGroups=dialout \
    RuntimeDirectory=behaved LimitRTPRIO= 'DeviceAllow=char-ttyUSB rw'; do
  expect_grep "^$key" "$unit"
done
expect_grep "^u behaved " "$src/behaved.sysusers"
expect_grep "^m behaved dialout$" "$src/behaved.sysusers"
expect_grep "^d /run/behaved " "$src/behaved.tmpfiles"

# The udev rule: every key is one udev knows, with == for matches and =/+= for assignments.
rules=$src/60-create2.rules
while IFS= read -r line; do
  case $line in '#'* | '') continue ;; esac
  IFS=',' read -ra pairs <<<"$line"
  for pair in "${pairs[@]}"; do
    pair=${pair# }
    [[ $pair =~ ^(ACTION|SUBSYSTEM|DRIVER|ATTRS\{[A-Za-z_]+\})==\"[^\"]+\"$ ||
      $pair =~ ^(SYMLINK\+|GROUP|MODE|TAG\+|ENV\{[A-Z_]+\}|ATTR\{[a-z_]+\})=\"[^\"]+\"$ ]] ||
      fail "udev rule: unexpected '$pair'"
  done
done <"$rules"
expect_grep 'ATTRS\{idVendor\}=="0403", ATTRS\{idProduct\}=="6015".*SYMLINK\+="create2"' "$rules"
expect_grep 'ENV\{ID_MM_DEVICE_IGNORE\}="1"' "$rules"
expect_grep 'ATTR\{latency_timer\}="1"' "$rules"
echo "unit, sysusers, tmpfiles and udev rule checked"
