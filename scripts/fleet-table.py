#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""scripts/fleet's display: the fleet's retained state from the broker (mosquitto_sub), one
line per robot, redrawn on a terminal when anything changes, or one line per change
otherwise. Usage: fleet-table.py PORT"""

import json
import signal
import subprocess
import sys

FIELDS = ("availability", "mode", "behaviour", "action", "battery", "charging")


def battery_text(payload):
    try:
        return "%.0f%%" % json.loads(payload)["percent"]
    except (ValueError, KeyError, TypeError):
        return "?"


def draw(robots):
    lines = ["%-5s %-8s %-8s %-20s %-18s %-8s %s" %
             ("robot", "online", "mode", "in control", "action", "battery", "charging")]
    for name in sorted(robots):
        r = robots[name]
        lines.append("%-5s %-8s %-8s %-20s %-18s %-8s %s" % (
            name, r.get("availability", "?"), r.get("mode", "?"), r.get("behaviour", "?"),
            r.get("action", "?"), r.get("battery", "?"), r.get("charging", "?")))
    sys.stdout.write("\x1b[H\x1b[2J" + "\n".join(lines) + "\n")
    sys.stdout.flush()


def main():
    port = sys.argv[1]
    args = ["mosquitto_sub", "-h", "127.0.0.1", "-p", port, "-v"]
    for field in FIELDS:
        args += ["-t", "behave/+/" + field]
    sub = subprocess.Popen(args, stdout=subprocess.PIPE, text=True)
    signal.signal(signal.SIGTERM, lambda *_: (sub.terminate(), sys.exit(0)))
    signal.signal(signal.SIGINT, lambda *_: (sub.terminate(), sys.exit(0)))
    robots, tty = {}, sys.stdout.isatty()
    for line in sub.stdout:
        topic, _, payload = line.rstrip("\n").partition(" ")
        parts = topic.split("/")
        if len(parts) != 3:
            continue
        robot, field = parts[1], parts[2]
        value = battery_text(payload) if field == "battery" else payload
        if robots.setdefault(robot, {}).get(field) == value:
            continue
        robots[robot][field] = value
        if tty:
            draw(robots)
        else:
            print("%s %s %s" % (robot, field, value), flush=True)


if __name__ == "__main__":
    main()
