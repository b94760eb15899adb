#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# cpack -G DEB: the three packages (behave, behave-dev, python3-behave) unpack into a scratch root with every file under /usr and /etc,
# the control data is right, the unpacked daemon runs on the unpacked plugins, and the
# maintainer scripts create the user and reload systemd and udev (run against stub tools
# that record their arguments).
# Usage: package_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
. "$(dirname "$0")/lib.sh"
build=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
(cd "$build" && cpack -G DEB -B "$work/debs" >"$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$work"/debs/behave_*_*.deb)
dev=$(ls "$work"/debs/behave-dev_*_all.deb)
py=$(ls "$work"/debs/python3-behave_*_all.deb)

root=$work/root
dpkg-deb -x "$deb" "$root"
dpkg-deb -x "$dev" "$root"
dpkg-deb -x "$py" "$root"
for f in usr/bin/behaved usr/bin/behavectl usr/bin/behave-sim \
    usr/lib/behave/plugins/docking.so usr/lib/behave/plugins/obstacle_avoidance.so \
    usr/lib/behave/plugins/wall_following.so etc/behaved/behaved.toml \
    usr/lib/systemd/system/behaved.service usr/lib/udev/rules.d/60-create2.rules \
    usr/bin/behave-mqtt etc/behaved/behave-mqtt.toml usr/lib/systemd/system/behave-mqtt.service \
    usr/share/man/man8/behave-mqtt.8.gz usr/share/behave/web/map/index.html \
    usr/share/behave/web/map/map.js usr/share/behave/web/map/vendor/mqtt.min.js \
    usr/share/behave/web/map/vendor/LICENSE-mqtt.js.md \
    usr/lib/sysusers.d/behaved.conf usr/lib/tmpfiles.d/behaved.conf \
    usr/share/man/man8/behaved.8.gz usr/share/man/man1/behavectl.1.gz \
    usr/share/man/man1/behave-sim.1.gz usr/share/man/man5/behaved.toml.5.gz \
    usr/share/doc/behave/copyright \
    usr/share/doc/behave/changelog.gz usr/share/doc/behave-dev/copyright \
    usr/share/doc/behave-dev/changelog.gz usr/share/doc/behave-dev/PROTOCOL.md \
    usr/share/behave/worlds/seed-arena.toml \
    usr/include/behave/plugin.hpp usr/share/cmake/behave/behaveConfig.cmake \
    usr/share/pkgconfig/behave.pc usr/share/behave/schema/protocol.schema.json \
    usr/lib/python3/dist-packages/behave/__init__.py usr/lib/python3/dist-packages/behave/client.py \
    usr/share/doc/python3-behave/examples/drive_square.py usr/share/doc/python3-behave/copyright \
    usr/share/doc/python3-behave/changelog.gz; do
  expect_file "$root/$f"
done
# The packaged pkg-config file names /usr itself, and local plugins go outside the package's
# directory, to one behaved searches first.
pcfile=$root/usr/share/pkgconfig/behave.pc
expect_grep "^prefix=/usr$" "$pcfile"
expect_grep "^local_plugindir=/usr/local/lib/behave/plugins$" "$pcfile"
# Nothing outside /usr and /etc, and nothing of the SDK in the daemon package.
dpkg-deb -c "$deb" | awk '{print $6}' | grep -vE '^\./$|^\./(usr|etc)/' && fail "stray paths"
dpkg-deb -c "$deb" | grep -q include/behave && fail "SDK headers in the daemon package"
expect_grep "^ExecStart=/usr/bin/behaved --config /etc/behaved/behaved.toml$" \
  "$root/usr/lib/systemd/system/behaved.service"
expect_grep "^ExecStart=/usr/bin/behave-mqtt --config /etc/behaved/behave-mqtt.toml$" \
  "$root/usr/lib/systemd/system/behave-mqtt.service"

control=$work/control
dpkg-deb -e "$deb" "$control"
expect_grep "^Package: behave$" "$control/control"
expect_grep "^Depends: .*libspdlog" "$control/control"
expect_grep "^/etc/behaved/behaved.toml$" "$control/conffiles"
expect_grep "^/etc/behaved/behave-mqtt.toml$" "$control/conffiles"
expect_grep "^Depends: .*libmosquitto1" "$control/control"
# The vendored mqtt.js is named, with its licence, in the package's copyright file.
expect_grep "^Files: usr/share/behave/web/map/vendor/mqtt.min.js$" "$root/usr/share/doc/behave/copyright"
for script in postinst prerm postrm; do
  [ -x "$control/$script" ] || fail "$script is not executable"
  sh -n "$control/$script" || fail "$script has a syntax error"
done
[ "$(dpkg-deb -f "$dev" Architecture)" = all ] || fail "behave-dev is architecture-dependent"
[ "$(dpkg-deb -f "$py" Architecture)" = all ] || fail "python3-behave is architecture-dependent"
dpkg-deb -f "$py" Depends | grep -q python3 || fail "python3-behave does not depend on python3"
dpkg-deb -c "$py" | grep -q __pycache__ && fail "byte-compiled files in python3-behave"
# The unpacked client imports with Debian's python3 and nothing but the standard library.
/usr/bin/python3 -I -c "import sys; sys.path.insert(0, '$root/usr/lib/python3/dist-packages')
import behave; assert behave.__file__.startswith('$root'), behave.__file__
assert callable(behave.connect)" || fail "the unpacked python3-behave does not import"

# The unpacked daemon finds the unpacked plugins (its prefix is $root/usr).
out=$("$root/usr/bin/behaved" --check-config --config "$root/etc/behaved/behaved.toml" 2>&1) ||
  fail "unpacked behaved: $out"
grep -q "3 behaviours loaded from .*:$root/usr/lib/behave/plugins" <<<"$out" || fail "$out"
out=$("$root/usr/bin/behave-mqtt" --check-config --config "$root/etc/behaved/behave-mqtt.toml" 2>&1) ||
  fail "unpacked behave-mqtt: $out"

# Each plugin exports its descriptor and nothing else (no weak std:: template instances).
for so in "$root"/usr/lib/behave/plugins/*.so; do
  exported=$(nm -D --defined-only "$so" | awk '{print $3}')
  [ "$exported" = behave_plugin_descriptor ] || fail "$(basename "$so") exports: $exported"
done

# lintian: no error and no warning on any package (informational tags are not checked).
if command -v lintian >/dev/null; then
  lintian --fail-on error,warning "$deb" "$dev" "$py" >"$work/lintian.log" 2>&1 ||
    { cat "$work/lintian.log"; fail "lintian"; }
  grep -E "^[EW]: " "$work/lintian.log" && fail "lintian errors or warnings"
  echo "package_test: lintian: 0 errors, 0 warnings"
else
  fail "lintian is not installed (scripts/setup installs it)"
fi

# The maintainer scripts against stubs that log what they were asked to do.
stubs=$work/stubs && mkdir -p "$stubs"
for tool in systemd-sysusers adduser udevadm systemctl systemd-tmpfiles deb-systemd-helper \
    deb-systemd-invoke; do
  printf '#!/bin/sh\necho "%s $*" >>"%s/calls"\n' "$tool" "$work" >"$stubs/$tool"
  chmod +x "$stubs/$tool"
done
PATH=$stubs /bin/sh "$control/postinst" configure
expect_grep "^systemd-sysusers behaved.conf$" "$work/calls"
expect_grep "^udevadm control --reload-rules$" "$work/calls"
expect_grep "^udevadm trigger " "$work/calls"
expect_grep "^deb-systemd-helper enable behaved.service$" "$work/calls"
if [ -d /run/systemd/system ]; then
  expect_grep "^systemctl daemon-reload$" "$work/calls"
else
  echo "package_test: NOT CHECKED: daemon-reload (no /run/systemd/system here, and the postinst"
  echo "  reloads only under a running systemd)"
  grep -q "^systemctl daemon-reload$" "$work/calls" && fail "daemon-reload without systemd"
fi
grep -q "behave-mqtt" "$work/calls" && fail "a fresh install must not enable behave-mqtt (it needs a broker)"
grep -qE "(systemctl|deb-systemd-invoke) .*start" "$work/calls" &&
  fail "a fresh install must not start the robot"
# Without systemd-sysusers the user comes from adduser, in dialout.
rm "$stubs/systemd-sysusers" "$work/calls"
PATH=$stubs /bin/sh "$control/postinst" configure
expect_grep "^adduser --quiet --system --group .* behaved$" "$work/calls"
expect_grep "^adduser --quiet behaved dialout$" "$work/calls"
rm "$work/calls"
PATH=$stubs /bin/sh "$control/postrm" purge
expect_grep "^udevadm control --reload-rules$" "$work/calls"
expect_grep "^deb-systemd-helper purge behaved.service$" "$work/calls"
expect_grep "^deb-systemd-helper purge behave-mqtt.service$" "$work/calls"
rm "$work/calls"
PATH=$stubs /bin/sh "$control/prerm" remove
if [ -d /run/systemd/system ]; then
  expect_grep "^deb-systemd-invoke stop behave-mqtt.service$" "$work/calls"
fi
echo "packages: $(basename "$deb") and $(basename "$dev") unpack with every file in place;" \
  "the unpacked daemon loads its plugins; the maintainer scripts create the user and" \
  "reload systemd and udev"
