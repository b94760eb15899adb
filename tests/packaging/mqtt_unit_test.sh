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

expect_unit_verified_and_exposure_at_most_two "$unit"

for key in 'ExecStartPre=.*behave-mqtt --check-config' Restart=on-failure \
    RestartPreventExitStatus=78 User=behaved 'After=behaved.service' PrivateDevices=yes \
    'RestrictAddressFamilies=AF_UNIX AF_INET AF_INET6'; do
  expect_grep "^$key" "$unit"
done
grep -q "^RuntimeDirectory=" "$unit" && fail "behave-mqtt must not own a runtime directory"
echo "behave-mqtt's unit checked"
