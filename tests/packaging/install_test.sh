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
    share/bash-completion/completions/behavectl \
    include/behave/plugin.hpp include/behave/behaviour.hpp include/behave/sensor_frame.hpp \
    share/cmake/behave/behaveConfig.cmake share/cmake/behave/behaveConfigVersion.cmake \
    share/cmake/behave/behaveTargets.cmake share/cmake/behave/behavePlugin.cmake \
    share/pkgconfig/behave.pc share/cmake/behave/plugin.map share/doc/behave-dev/PROTOCOL.md \
    share/doc/behave/copyright share/doc/behave/changelog.gz; do
  expect_file "$prefix/$f"
done
# The man pages: help2man's options and the hand-written sections, each one readable by man.
page() { MANWIDTH=100 man -l "$prefix/share/man/$1" 2>/dev/null; }
for section in "SIGNALS" "EXIT STATUS" "ENVIRONMENT" "FILES" "SEE ALSO"; do
  page man8/behaved.8.gz | grep -q "^$section" || fail "behaved(8) has no $section"
done
page man8/behaved.8.gz | grep -q -- "--check-config" || fail "behaved(8) lacks its options"
page man8/behaved.8.gz | grep -q "/etc/behaved/plugins.d" || fail "behaved(8) lacks the search path"
page man1/behavectl.1.gz | grep -q "status and control of behaved" || fail "behavectl(1)"
page man1/behavectl.1.gz | grep -q -- "--for" || fail "behavectl(1) lacks the subcommands' options"
page man1/behave-sim.1.gz | grep -q -- "--adapter-latency-ms" || fail "behave-sim(1) lacks serve's options"
page man1/behave-sim.1.gz | grep -q -- "--hold" || fail "behave-sim(1) lacks run's options"

# The unit names this prefix's binaries and config.
unit=$prefix/lib/systemd/system/behaved.service
expect_grep "^ExecStart=$prefix/bin/behaved --config $prefix/etc/behaved/behaved.toml$" "$unit"
expect_grep "^ExecStopPost=-$prefix/bin/behaved --safe-stop --config $prefix/etc/behaved/behaved.toml$" "$unit"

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
