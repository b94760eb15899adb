#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# examples/plugin builds out of tree against the installed SDK (find_package(behave), and
# pkg-config), with nothing from this source tree, and installs into behaved's plugin dir.
# Usage: example_plugin_test.sh SOURCE_DIR PREFIX WORK_DIR
set -euo pipefail
. "$(dirname "$0")/lib.sh"
source_dir=$1 prefix=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
# A copy, so the build cannot reach the source tree by a relative path.
cp -r "$source_dir/examples/plugin" "$work/src"

cmake -S "$work/src" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/build" >/dev/null
# Its own unit test, on the SDK's helper, passes.
(cd "$work/build" && ctest --output-on-failure) >"$work/ctest.log" 2>&1 ||
  { cat "$work/ctest.log"; fail "the example plugin's own test"; }
grep -q "1 tests passed\|100% tests passed" "$work/ctest.log" || fail "cruise_test did not run"
cmake --install "$work/build" >/dev/null
expect_file "$prefix/lib/behave/plugins/cruise.so"
only_descriptor() {
  local exported
  exported=$(nm -D --defined-only "$1" | awk '{print $3}')
  [ "$exported" = behave_plugin_descriptor ] || fail "$1 exports: $exported"
}
only_descriptor "$prefix/lib/behave/plugins/cruise.so"

# The same source through pkg-config.
flags=$(PKG_CONFIG_PATH=$prefix/share/pkgconfig pkg-config --cflags --libs behave)
# shellcheck disable=SC2086
g++ -Wall -Wextra -Wpedantic -Werror -shared -fPIC -fvisibility=hidden \
  -o "$work/cruise-pc.so" "$work/src/cruise.cpp" $flags
expect_file "$work/cruise-pc.so"
only_descriptor "$work/cruise-pc.so"
echo "examples/plugin built with find_package(behave) and with pkg-config; installed cruise.so"
