#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""Reads bench/behaviours.sh's markdown on stdin and prints its robustness rows as one table,
a variant per row and a world per column, each cell the share docked; the lowest of each
column is in bold, and the last row says how many rows of the column are under 95%."""
import re
import sys

cells, worlds, variants = {}, [], []
for line in sys.stdin:
    parts = [p.strip() for p in line.strip().strip("|").split("|")]
    if len(parts) < 3 or not re.match(r"[\d.]+% \(", parts[2]):
        continue
    variant, world, share = parts[0], parts[1].removeprefix("homes/"), float(parts[2].split("%")[0])
    if world not in worlds:
        worlds.append(world)
    if variant not in variants:
        variants.append(variant)
    cells[(variant, world)] = share

if not cells:
    sys.exit("no docking rows on stdin")
lowest = {w: min(v for (_, ww), v in cells.items() if ww == w) for w in worlds}
print("| variant | " + " | ".join(worlds) + " |")
print("|---" * (len(worlds) + 1) + "|")
for v in variants:
    row = []
    for w in worlds:
        share = cells.get((v, w))
        text = "" if share is None else "%.1f" % share
        row.append("**%s**" % text if share is not None and share == lowest[w] else text)
    print("| %s | %s |" % (v, " | ".join(row)))
under = [str(sum(1 for v in variants if cells.get((v, w), 100.0) < 95.0)) for w in worlds]
print("| rows under 95% | " + " | ".join(under) + " |")
