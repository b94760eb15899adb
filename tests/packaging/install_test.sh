#!/usr/bin/env bash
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
    share/man/man8/behaved.8 share/man/man1/behavectl.1 \
    share/bash-completion/completions/behavectl \
    include/behave/plugin.hpp include/behave/behaviour.hpp include/behave/sensor_frame.hpp \
    share/cmake/behave/behaveConfig.cmake share/cmake/behave/behaveConfigVersion.cmake \
    share/cmake/behave/behaveTargets.cmake share/cmake/behave/behavePlugin.cmake \
    share/pkgconfig/behave.pc share/doc/behave/PROTOCOL.md; do
  expect_file "$prefix/$f"
done
expect_grep "status and control of behaved" "$prefix/share/man/man1/behavectl.1"
expect_grep "behaviour-based control daemon" "$prefix/share/man/man8/behaved.8"

# The unit names this prefix's binaries and config.
unit=$prefix/lib/systemd/system/behaved.service
expect_grep "^ExecStart=$prefix/bin/behaved --config $prefix/etc/behaved/behaved.toml$" "$unit"
expect_grep "^ExecStopPost=-$prefix/bin/behaved --safe-stop --config $prefix/etc/behaved/behaved.toml$" "$unit"

# No --config and no --plugin-dir: the installed daemon uses <prefix>/etc and <prefix>/lib.
out=$(cd / && "$prefix/bin/behaved" --check-config 2>&1) || fail "installed --check-config: $out"
grep -q "3 behaviours loaded from $prefix/lib/behave/plugins" <<<"$out" || fail "$out"
grep -q "$prefix/etc/behaved/behaved.toml: configuration and plugins are valid" <<<"$out" ||
  fail "$out"

# pkg-config, from wherever the tree is.
pc() { PKG_CONFIG_PATH=$prefix/share/pkgconfig pkg-config "$@" behave; }
[ "$(pc --modversion)" = "$(sed -n 's/^project(behave VERSION \([0-9.]*\).*/\1/p' \
    "$(dirname "$0")/../../CMakeLists.txt")" ] || fail "pkg-config version $(pc --modversion)"
[ "$(realpath "$(pc --variable=plugindir)")" = "$prefix/lib/behave/plugins" ] ||
  fail "plugindir $(pc --variable=plugindir)"
echo "installed into $prefix: binaries, plugins, config, unit, udev, sysusers, tmpfiles," \
  "man pages, completion, SDK headers, CMake package, pkg-config; behaved finds them"
