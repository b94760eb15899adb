#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The I/O thread's system calls per stream frame, under strace, over SECONDS (default 10)
# after 2 s of start-up: behaved with the three stand-in behaviours of bench/lib.sh in auto,
# driving, against behave-sim on a pty. Needs strace (apt-get install strace). strace slows
# each call; the counts, not the times, are the figure.
#   bench/io_syscalls.sh [SECONDS] [BUILD_DIR]
# KEEP_TRACE=FILE keeps strace's own output there.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-10}
build=${2:-build}
command -v strace > /dev/null || { echo "io_syscalls: needs strace" >&2; exit 1; }
source bench/lib.sh
trap 'kill ${daemon_pid:-} ${sim_pid:-} 2>/dev/null || true; rm -rf "$dir"' EXIT
start_sim "$build"
write_config "$build" "" > "$dir/behaved.toml"
sed -i 's|^start_mode = .*|start_mode = "auto"\nrealtime_priority = 0\nlock_memory = false|' "$dir/behaved.toml"
"$build/daemon/behaved" --config "$dir/behaved.toml" 2> "$dir/behaved.err" &
daemon_pid=$!
sleep 2
# The serial port: the descriptor open on the pty's slave side.
serial_fd=$(ls -l /proc/$daemon_pid/fd | awk '$NF ~ /^\/dev\/pts\// {print $(NF-2); exit}')
timeout -s INT "$seconds" strace -f -qq -o "$dir/trace" -e trace=read,epoll_wait,ioctl -p $daemon_pid || true
if [ -n "${KEEP_TRACE:-}" ]; then cp "$dir/trace" "$KEEP_TRACE"; fi
python3 - "$dir/trace" "$daemon_pid" "$serial_fd" <<'PY'
import re, sys
from collections import Counter
trace, io_tid, fd = sys.argv[1], sys.argv[2], sys.argv[3]
calls, serial_bytes, serial_reads, eagain = Counter(), 0, 0, 0
for line in open(trace):
    tid, rest = line.split(" ", 1)
    if tid != io_tid: continue  # the I/O thread is the main thread
    m = re.match(r"\s*(\w+)\((\d+)?.*\)\s+=\s+(-?\d+)", rest)
    if not m: continue
    name, first, result = m.group(1), m.group(2), int(m.group(3))
    calls[name] += 1
    if name == "read" and first == fd:
        serial_reads += 1
        serial_bytes += max(result, 0)
        eagain += result < 0
frames = serial_bytes / 135
print(f"I/O thread over the window: {serial_bytes} bytes from the robot ({frames:.0f} frames of 135 bytes)")
print(f"per frame: epoll_wait {calls['epoll_wait'] / frames:.2f}, read of the port {serial_reads / frames:.2f} "
      f"({eagain} EAGAIN), every read {calls['read'] / frames:.2f}, ioctl {calls['ioctl'] / frames:.2f}")
PY
