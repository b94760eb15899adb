#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""Drives a square in manual mode, steering by STATUS's encoder pose, then goes idle.

    drive_square.py [--socket PATH] [--side-mm 500] [--speed-mm-s 150]

Obstacle avoidance (preempts_manual in the shipped config) and the daemon's safety filter
still act: a bump or a cliff on the way shows in the STATUS lines printed.
"""

import argparse
import math
import sys
import time

import behave

RENEW_S = 0.2  # well inside the daemon's 500 ms dead-man timeout


def heading_change_deg(start, now):
    return (now - start + 180.0) % 360.0 - 180.0


def drive_until(robot, left, right, done, limit_s):
    """Renews the drive every RENEW_S until done(status) or limit_s; then stops."""
    deadline = time.monotonic() + limit_s
    try:
        while time.monotonic() < deadline:
            status = robot.status()
            if done(status):
                return status
            robot.drive(left, right, for_s=2 * RENEW_S)
            time.sleep(RENEW_S / 4)
        raise behave.BehaveError("the side did not finish within %.0f s" % limit_s)
    finally:
        robot.drive(0, 0, for_s=RENEW_S)


def side(robot, length_mm, speed):
    start = robot.status()["pose"]

    def far_enough(s):
        p = s["pose"]
        return math.hypot(p["x_mm"] - start["x_mm"], p["y_mm"] - start["y_mm"]) >= length_mm

    drive_until(robot, speed, speed, far_enough, 4 * length_mm / speed + 5)


def quarter_turn(robot, speed):
    start = robot.status()["pose"]["heading_deg"]

    def turned(s):
        return heading_change_deg(start, s["pose"]["heading_deg"]) >= 88.0

    drive_until(robot, -speed / 2, speed / 2, turned, 20)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--socket", help="behaved's socket (default: where behavectl looks)")
    parser.add_argument("--side-mm", type=float, default=500.0)
    parser.add_argument("--speed-mm-s", type=float, default=150.0)
    args = parser.parse_args()
    try:
        with behave.connect(args.socket) as robot:
            robot.mode("manual")
            try:
                for corner in range(4):
                    side(robot, args.side_mm, args.speed_mm_s)
                    quarter_turn(robot, args.speed_mm_s)
                    p = robot.status()["pose"]
                    print("corner %d: x %.0f mm  y %.0f mm  heading %.0f°"
                          % (corner + 1, p["x_mm"], p["y_mm"], p["heading_deg"]))
            finally:
                robot.mode("idle")
    except behave.BehaveError as e:
        print("drive_square: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
