#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""bench/fleet.sh's measurement of a running scripts/fleet: the broker's message rate (all
topics, as one subscriber to '#' receives them), each behaved's tick lateness (STATS), and
the time from a command published on the broker to (a) its result on .../result, which
behave-mqtt sends when behaved's OK arrives, that is once the mode has changed in behaved,
and (b) the retained .../mode topic showing it (published at the bridge's rate_hz).
Prints one JSON object."""

import argparse
import glob
import json
import os
import statistics
import subprocess
import threading
import time


class Broker:
    """Every message on '#', with the monotonic time it was read."""

    def __init__(self, port):
        self.sub = subprocess.Popen(["mosquitto_sub", "-h", "127.0.0.1", "-p", str(port), "-v",
                                     "-t", "#"], stdout=subprocess.PIPE, text=True)
        self.lock, self.count, self.latest, self.results = threading.Lock(), 0, {}, {}
        self.changed = threading.Condition(self.lock)
        threading.Thread(target=self.read, daemon=True).start()

    def read(self):
        for line in self.sub.stdout:
            topic, _, payload = line.rstrip("\n").partition(" ")
            now = time.monotonic()
            with self.changed:
                self.count += 1
                self.latest[topic] = (payload, now)
                if topic.endswith("/result"):
                    try:
                        result = json.loads(payload)
                        if result.get("ok"):
                            self.results[result.get("id")] = now
                    except ValueError:
                        pass
                self.changed.notify_all()

    def wait(self, predicate, timeout_s):
        with self.changed:
            return self.changed.wait_for(predicate, timeout_s)


def percentile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))] if values else None


def behaved_stats(ctl, sockets):
    out = []
    for s in sockets:
        stats = json.loads(subprocess.run([ctl, "--socket", s, "--json", "stats"], check=True,
                                          capture_output=True, text=True).stdout)
        loop = stats["loop"]
        out.append({"p99_us": loop["wake_lateness"]["p99_us"], "max_us": loop["wake_lateness"]["max_us"],
                    "missed": loop["missed_cycles"], "ticks": loop["ticks"],
                    "act_p99_us": loop["sense_to_act"]["p99_us"]})
    return out


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--port", type=int, required=True)
    a.add_argument("--fleet-dir", required=True)
    a.add_argument("--robots", type=int, required=True)
    a.add_argument("--ctl", required=True)
    a.add_argument("--window-s", type=float, default=30)
    a.add_argument("--commands", type=int, default=20)
    args = a.parse_args()
    deadline = time.monotonic() + 120
    while True:  # scripts/fleet is still starting them
        sockets = sorted(glob.glob(os.path.join(args.fleet_dir, "r*", "behaved.sock")))
        if len(sockets) == args.robots or time.monotonic() > deadline:
            break
        time.sleep(0.2)
    robots = [os.path.basename(os.path.dirname(s)) for s in sockets]
    broker = Broker(args.port)
    online = lambda: all(broker.latest.get("behave/%s/availability" % r, ("",))[0] == "online"
                         and "behave/%s/mode" % r in broker.latest for r in robots)
    if not broker.wait(online, 120):
        raise SystemExit("not every robot came online")
    time.sleep(5)  # warm up: the first tours and dock sightings
    with broker.lock:
        start_count, start = broker.count, time.monotonic()
    time.sleep(args.window_s)
    with broker.lock:
        rate = (broker.count - start_count) / (time.monotonic() - start)
    stats = behaved_stats(args.ctl, sockets)

    pubs = {r: subprocess.Popen(["mosquitto_pub", "-h", "127.0.0.1", "-p", str(args.port), "-l",
                                 "-t", "behave/%s/command" % r], stdin=subprocess.PIPE, text=True)
            for r in robots}
    to_result, to_topic = [], []
    for i in range(args.commands):
        # A robot not on its dock (there only undock is taken), in turn.
        with broker.lock:
            free = [r for r in robots if broker.latest["behave/%s/mode" % r][0] != "docked"]
        if not free:
            break
        robot = free[i % len(free)]
        mode_topic = "behave/%s/mode" % robot
        with broker.lock:
            now_mode = broker.latest[mode_topic][0]
        want = "idle" if now_mode != "idle" else "auto"
        ident = "bench-%d" % i
        sent = time.monotonic()
        pubs[robot].stdin.write(json.dumps({"id": ident, "command": "mode", "mode": want}) + "\n")
        pubs[robot].stdin.flush()
        got_result = broker.wait(lambda: ident in broker.results, 10)
        got_topic = broker.wait(lambda: broker.latest[mode_topic][0] == want, 10)
        if got_result:
            to_result.append((broker.results[ident] - sent) * 1000)
        if got_topic:
            to_topic.append((broker.latest[mode_topic][1] - sent) * 1000)
    for p in pubs.values():
        p.stdin.close()
        p.wait(10)
    broker.sub.terminate()
    print(json.dumps({
        "robots": len(robots), "messages_per_s": rate,
        "lateness_p99_us_median": statistics.median(s["p99_us"] for s in stats),
        "lateness_p99_us_max": max(s["p99_us"] for s in stats),
        "lateness_max_us_max": max(s["max_us"] for s in stats),
        "sense_to_act_p99_us_median": statistics.median(s["act_p99_us"] for s in stats),
        "sense_to_act_p99_us_max": max(s["act_p99_us"] for s in stats),
        "missed_cycles": sum(s["missed"] for s in stats), "ticks": sum(s["ticks"] for s in stats),
        "commands": args.commands, "results": len(to_result), "mode_topics": len(to_topic),
        "to_result_ms_p50": percentile(to_result, 0.5), "to_result_ms_max": max(to_result, default=None),
        "to_mode_topic_ms_p50": percentile(to_topic, 0.5), "to_mode_topic_ms_max": max(to_topic, default=None)}))


if __name__ == "__main__":
    main()
