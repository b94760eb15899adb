# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# Shared by the packaging tests: failing checks with a clear message.
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_file() { [ -e "$1" ] || fail "missing: $1"; }
expect_grep() {  # pattern file
  grep -qE -- "$1" "$2" || fail "$2 does not match /$1/"
}
