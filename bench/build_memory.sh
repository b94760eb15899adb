#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The compiler's peak memory for each of behave's own translation units (not the tests' or
# benchmarks'), at Release flags: how many build jobs a small board can afford. Needs a
# configured build directory (for compile_commands.json) and /usr/bin/time.
# Usage: bench/build_memory.sh [BUILD_DIR]   (prints "MB file", largest last)
set -euo pipefail
build=${1:-build}
python3 - "$build/compile_commands.json" <<'PY' | sort -n | tail -n 8
import json, re, subprocess, sys
seen = set()
for entry in json.load(open(sys.argv[1])):
    source = entry['file']
    if '/tests/' in source or '/bench/' in source or source in seen:
        continue
    seen.add(source)
    command = re.sub(r' -O\d', ' -O3', entry['command']).replace(' -g ', ' ')
    command = re.sub(r' -o \S+', ' -o /dev/null', command)
    run = subprocess.run(['/usr/bin/time', '-f', '%M', 'sh', '-c', command],
                         cwd=entry['directory'], capture_output=True, text=True)
    peak_kib = int(run.stderr.strip().splitlines()[-1])
    print(f'{peak_kib // 1024} {source}')
PY
