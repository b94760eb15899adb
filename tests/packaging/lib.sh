# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# Shared by the packaging tests: failing checks with a clear message.
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_file() { [ -e "$1" ] || fail "missing: $1"; }
# The unit verifies clean and its offline exposure is at most 2.0.
expect_unit_verified_and_exposure_at_most_two() {  # unit
  local out report exposure
  out=$(systemd-analyze verify --man=no "$1" 2>&1) || fail "systemd-analyze verify: $out"
  [ -z "$out" ] || fail "systemd-analyze verify is not clean: $out"
  report=$(systemd-analyze security --offline=yes --no-pager "$1" 2>&1) || true
  exposure=$(sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p' <<<"$report")
  [ -n "$exposure" ] || fail "no exposure level in: $report"
  awk -v e="$exposure" 'BEGIN { exit !(e <= 2.0) }' || fail "exposure $exposure > 2.0"
  echo "systemd-analyze security: exposure $exposure"
}
expect_grep() {  # pattern file
  grep -qE -- "$1" "$2" || fail "$2 does not match /$1/"
}
