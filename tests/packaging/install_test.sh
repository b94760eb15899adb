#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# cmake --install into a scratch prefix: every file in its place, and the installed behaved
# finds the installed config and plugins by itself (relocatable install_layout).
# Usage: install_test.sh BUILD_DIR PREFIX
set -euo pipefail
. "$(dirname "$0")/lib.sh"
build=$1 prefix=$2
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null

for f in bin/behaved bin/behavectl bin/behave-sim \
    lib/behave/plugins/docking.so lib/behave/plugins/obstacle_avoidance.so \
    lib/behave/plugins/wall_following.so etc/behaved/behaved.toml \
    share/behave/worlds/seed-arena.toml share/behave/worlds/dock-approach.toml \
    lib/systemd/system/behaved.service lib/udev/rules.d/60-create2.rules \
    lib/sysusers.d/behaved.conf lib/tmpfiles.d/behaved.conf \
    share/man/man8/behaved.8.gz share/man/man1/behavectl.1.gz share/man/man1/behave-sim.1.gz \
    share/man/man5/behaved.toml.5.gz \
    bin/behave-mqtt etc/behaved/behave-mqtt.toml lib/systemd/system/behave-mqtt.service \
    share/man/man8/behave-mqtt.8.gz \
    share/bash-completion/completions/behavectl \
    include/behave/plugin.hpp include/behave/behaviour.hpp include/behave/sensor_frame.hpp \
    share/cmake/behave/behaveConfig.cmake share/cmake/behave/behaveConfigVersion.cmake \
    share/cmake/behave/behaveTargets.cmake share/cmake/behave/behavePlugin.cmake \
    share/pkgconfig/behave.pc share/cmake/behave/plugin.map share/doc/behave-dev/PROTOCOL.md \
    share/doc/behave/copyright share/doc/behave/changelog.gz; do
  expect_file "$prefix/$f"
done
# The man pages: help2man's options and the hand-written sections, each one readable by man.
# page X: X rendered into a file, whose path it prints. Runs of spaces from justification
# are squeezed, so the greps can match phrases; a file, because grep -q leaving a pipe early
# would fail it (pipefail).
rendered=$(mktemp)
trap 'rm -f "$rendered"' EXIT
page() {
  MANWIDTH=200 man -l "$prefix/share/man/$1" 2>/dev/null | tr -s " " >"$rendered"
  echo "$rendered"
}
for section in "SIGNALS" "EXIT STATUS" "ENVIRONMENT" "FILES" "SEE ALSO"; do
  grep -q "^$section" "$(page man8/behaved.8.gz)" || fail "behaved(8) has no $section"
done
grep -q -- "--check-config" "$(page man8/behaved.8.gz)" || fail "behaved(8) lacks its options"
grep -q "/etc/behaved/plugins.d" "$(page man8/behaved.8.gz)" || fail "behaved(8) lacks the search path"
grep -q "status and control of behaved" "$(page man1/behavectl.1.gz)" || fail "behavectl(1)"
grep -q -- "--for" "$(page man1/behavectl.1.gz)" || fail "behavectl(1) lacks the subcommands' options"
grep -q -- "--adapter-latency-ms" "$(page man1/behave-sim.1.gz)" || fail "behave-sim(1) lacks serve's options"
grep -q -- "--hold" "$(page man1/behave-sim.1.gz)" || fail "behave-sim(1) lacks run's options"
# behaved.toml(5): every table, keys with their defaults and ranges, the plugins' params.
for want in "^\[robot\]" "^\[control\]" "^\[socket\]" "^\[plugins\]" "^\[\[behaviour\]\]" \
    "Default: 50. Values: 0..98" "Values: 19200, 57600 or 115200" "step_memory_budget_kib" \
    "wall_following" "setpoint"; do
  grep -q -- "$want" "$(page man5/behaved.toml.5.gz)" || fail "behaved.toml(5) lacks $want"
done

# The unit names this prefix's binaries and config.
unit=$prefix/lib/systemd/system/behaved.service
expect_grep "^ExecStart=$prefix/bin/behaved --config $prefix/etc/behaved/behaved.toml$" "$unit"
expect_grep "^ExecStopPost=-$prefix/bin/behaved --safe-stop --config $prefix/etc/behaved/behaved.toml$" "$unit"
expect_grep "^ExecStart=$prefix/bin/behave-mqtt --config $prefix/etc/behaved/behave-mqtt.toml$" \
  "$prefix/lib/systemd/system/behave-mqtt.service"

# No --config and no --plugin-dir: the installed daemon uses <prefix>/etc and <prefix>/lib.
out=$(cd / && "$prefix/bin/behaved" --check-config 2>&1) || fail "installed --check-config: $out"
grep -q "3 behaviours loaded from $prefix/etc/behaved/plugins.d:$prefix/lib/behave/plugins" \
  <<<"$out" || fail "$out"
grep -q "$prefix/etc/behaved/behaved.toml: configuration and plugins are valid" <<<"$out" ||
  fail "$out"

# pkg-config, from wherever the tree is.
pc() { PKG_CONFIG_PATH=$prefix/share/pkgconfig pkg-config "$@" behave; }
[ "$(pc --modversion)" = "$(sed -n 's/^project(behave VERSION \([0-9.]*\).*/\1/p' \
    "$(dirname "$0")/../../CMakeLists.txt")" ] || fail "pkg-config version $(pc --modversion)"
[ "$(pc --variable=plugindir)" = "$prefix/lib/behave/plugins" ] ||
  fail "plugindir $(pc --variable=plugindir)"
[ "$(pc --cflags | xargs)" = "-I$prefix/include -std=c++20" ] || fail "cflags $(pc --cflags)"
[ "$(pc --libs | xargs)" = "-Wl,--version-script=$prefix/share/cmake/behave/plugin.map" ] ||
  fail "libs $(pc --libs)"
echo "installed into $prefix: binaries, plugins, config, unit, udev, sysusers, tmpfiles," \
  "man pages, completion, SDK headers, CMake package, pkg-config; behaved finds them"
