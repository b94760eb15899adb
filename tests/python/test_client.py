# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""The Python client against the real daemon on the simulator's pty."""

import os
import subprocess
import sys
import time
import unittest

import behave
from rig import Rig, wait_for, SOURCE


def link_up(robot):
    return robot.status()["link"] == "up"


class ClientTest(unittest.TestCase):
    def setUp(self):
        self.rig = Rig()
        self.robot = behave.connect(self.rig.socket)
        wait_for(lambda: link_up(self.robot), 15, "the link to come up")

    def tearDown(self):
        self.robot.close()
        self.rig.close()

    def test_connect_reads_the_version_and_status(self):
        self.assertEqual(self.robot.version["class"], "VERSION")
        self.assertEqual(self.robot.version["proto_major"], 1)
        status = self.robot.status()
        self.assertEqual(status["class"], "STATUS")
        self.assertEqual(status["mode"], "idle")
        self.assertEqual(set(status["pose"]), {"x_mm", "y_mm", "heading_deg", "origin"})
        self.assertEqual(self.robot.stats()["class"], "STATS")

    def test_mode_enable_disable_and_reload_return_the_state_that_resulted(self):
        self.assertEqual(self.robot.mode("auto")["mode"], "auto")
        off = self.robot.disable("wall_following")
        self.assertEqual((off["behaviour"], off["enabled"]), ("wall_following", False))
        shown = {b["name"]: b["enabled"] for b in self.robot.status()["behaviours"]}
        self.assertFalse(shown["wall_following"])
        self.assertTrue(self.robot.enable("wall_following")["enabled"])
        reloaded = self.robot.reload()
        self.assertEqual(reloaded["behaviours"], ["docking", "obstacle_avoidance", "wall_following"])
        self.assertEqual(self.robot.mode("idle")["mode"], "idle")
        self.assertEqual(self.robot.locate()["request"], "locate")

    def test_errors_are_exceptions_with_the_daemons_message(self):
        with self.assertRaises(behave.RequestError) as refused:
            self.robot.drive(100, 100)
        self.assertIn("not in manual mode", str(refused.exception))
        self.assertEqual(refused.exception.reply["class"], "ERROR")
        with self.assertRaises(behave.RequestError) as unknown:
            self.robot.enable("ghost")
        self.assertIn("no behaviour 'ghost'", str(unknown.exception))
        with self.assertRaises(behave.RequestError) as bad:
            self.robot.mode("sideways")
        self.assertIn("unknown mode", str(bad.exception))
        self.assertEqual(self.robot.status()["class"], "STATUS")  # the connection stays

    def test_drive_in_manual_mode_moves_the_robot_and_watch_shows_it(self):
        self.assertEqual(self.robot.mode("manual")["mode"], "manual")
        self.robot.drive(120, 120, for_s=0.4)
        seen_drive = moved = False
        for message in self.robot.watch(rate_hz=20, timeout=5):
            if message["class"] != "STATUS":
                continue
            seen_drive = seen_drive or message["drive"]["left_mm_s"] == 120
            moved = message["pose"]["x_mm"] > 20
            if moved:
                break
            self.robot.drive(120, 120, for_s=0.4)  # renewed inside the dead-man timeout
        self.assertTrue(seen_drive and moved)
        # After the watch the client still answers requests in order.
        self.assertEqual(self.robot.mode("idle")["mode"], "idle")

    def test_watch_yields_the_events_of_a_change(self):
        stream = self.robot.watch(rate_hz=10, timeout=5)
        # A start-up EVENT (sensors_fresh, after the link came up) may come before the first STATUS.
        first = next(stream)
        while first["class"] == "EVENT":
            first = next(stream)
        self.assertEqual(first["class"], "STATUS")
        self.robot.mode("auto")
        deadline = time.monotonic() + 10
        seen_auto = False
        for message in stream:
            if message["class"] == "EVENT" and message["event"] == "mode_changed":
                seen_auto = message["mode"] == "auto"
            if seen_auto or time.monotonic() > deadline:
                break
        stream.close()
        self.assertTrue(seen_auto, "no mode_changed event to auto within 10 s")
        self.assertEqual(self.robot.status()["mode"], "auto")


class ConnectTest(unittest.TestCase):
    def test_a_missing_socket_names_the_path_tried(self):
        with self.assertRaises(behave.ConnectError) as missing:
            behave.connect("/nonexistent/behaved.sock")
        self.assertIn("/nonexistent/behaved.sock", str(missing.exception))
        self.assertIn("is behaved running", str(missing.exception))


class ReplayTest(unittest.TestCase):
    """The client against behaved running on a replay of a recorded robot."""

    def test_the_client_reads_a_replayed_robot(self):
        live = Rig(start_mode="auto")
        try:
            with behave.connect(live.socket) as robot:
                wait_for(lambda: link_up(robot), 15, "the link to come up")
                recording = os.path.join(live.dir, "live.bhr")
                live.record(recording, 4)  # a margin for a slow start of the replayed rig
                live_counts = robot.status()["sensors"]["left_encoder_counts"]
            replayed = Rig(replay=recording)
            try:
                with behave.connect(replayed.socket) as robot:
                    wait_for(lambda: link_up(robot), 15, "the replayed link to come up")
                    seen = set()
                    for message in robot.watch(rate_hz=20, timeout=5):
                        if message["class"] == "EVENT":  # they come between the STATUSes
                            if message.get("event") == "link_down":
                                break  # the recording ended: the cable is pulled
                            continue
                        if message["link"] != "up":
                            break
                        seen.add(message["sensors"]["left_encoder_counts"])
                # The recorded robot was driving: its counts moved, and they are the live ones.
                self.assertGreater(len(seen), 5)
                self.assertLess(min(abs(c - live_counts) for c in seen), 2000)
            finally:
                replayed.close()
        finally:
            live.close()


class ExampleTest(unittest.TestCase):
    """The shipped example drives its square and comes back near where it started."""

    def test_drive_square_closes_its_square(self):
        rig = Rig()
        try:
            with behave.connect(rig.socket) as robot:
                wait_for(lambda: link_up(robot), 15, "the link to come up")
            example = os.path.join(SOURCE, "python", "examples", "drive_square.py")
            done = subprocess.run([sys.executable, example, "--socket", rig.socket,
                                   "--side-mm", "400"], capture_output=True, text=True, timeout=120)
            self.assertEqual(done.returncode, 0, done.stderr + rig.log())
            corners = [line for line in done.stdout.splitlines() if line.startswith("corner")]
            self.assertEqual(len(corners), 4, done.stdout)
            with behave.connect(rig.socket) as robot:
                status = robot.status()
            self.assertEqual(status["mode"], "idle")
            pose = status["pose"]
            # Four 400 mm sides: the square closes within what overshoot and slip leave.
            self.assertLess(abs(pose["x_mm"]), 120, pose)
            self.assertLess(abs(pose["y_mm"]), 120, pose)
        finally:
            rig.close()


if __name__ == "__main__":
    unittest.main()
