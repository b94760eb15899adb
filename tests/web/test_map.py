# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""The live map (web/map) in headless Chromium against scripts/fleet with three robots: it
draws every robot with its path, state, battery and behaviour, a screenshot shows them, and
clicking a robot's Stop button changes that robot's mode in its behaved."""

import json
import math
import os
import signal
import socket
import struct
import subprocess
import tempfile
import time
import unittest

from cdp import Chromium

SOURCE = os.environ["BEHAVE_SOURCE_DIR"]
BUILD = os.environ["BEHAVE_BUILD_DIR"]
SHOTS = os.environ.get("BEHAVE_SHOT_DIR", BUILD)


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def wait_for(predicate, timeout_s, what, show=None):
    deadline = time.monotonic() + timeout_s
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError("timed out waiting for %s%s" % (what, show() if show else ""))
        time.sleep(0.2)


CARDS = """JSON.stringify([...document.querySelectorAll('.robot')].map(c => ({
  robot: c.dataset.robot, points: +c.dataset.points, mode: c.dataset.mode || '',
  online: c.dataset.availability || '', scale: +(c.dataset.scale || 0),
  fields: Object.fromEntries([...c.querySelectorAll('dd')].map(d => [d.dataset.field, d.textContent])),
  result: c.querySelector('.result').textContent})))"""

# Opaque pixels of each canvas: [all of them, those clear of the robot's disc (its path)].
PATH_PIXELS = """JSON.stringify(Object.fromEntries([...document.querySelectorAll('.robot')].map(c => {
  const canvas = c.querySelector('canvas');
  const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  const [rx, ry] = (c.dataset.robotPx || '-1e9,-1e9').split(',').map(Number);
  const clear = 174 * (+c.dataset.scale || 0) + 3;
  let all = 0, path = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (data[i + 3] <= 200) continue;
    all++;
    const x = (i / 4) % canvas.width, y = Math.floor(i / 4 / canvas.width);
    if (Math.hypot(x - rx, y - ry) > clear) path++;
  }
  return [c.dataset.robot, [all, path]];
})))"""


class MapTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.run_dir = tempfile.mkdtemp(prefix="behave-map-test-")
        cls.ws_port = free_port()
        env = dict(os.environ, FLEET_DIR=cls.run_dir + "/fleet", FLEET_SKIP_BUILD="1",
                   FLEET_QUIET="1", BUILD_DIR=BUILD, FLEET_PORT=str(free_port()),
                   FLEET_WS_PORT=str(cls.ws_port))
        cls.log = open(cls.run_dir + "/fleet.log", "w")
        cls.fleet = subprocess.Popen([SOURCE + "/scripts/fleet", "3"], env=env, stdout=cls.log,
                                     stderr=subprocess.STDOUT)
        try:
            def started():
                with open(cls.run_dir + "/fleet.log") as f:
                    return "3 robots in auto" in f.read()
            wait_for(started, 90, "scripts/fleet to start three robots")
            cls.browser = Chromium()
            cls.browser.call("Page.navigate", url="http://127.0.0.1:%d/index.html" % cls.ws_port)
        except BaseException:
            cls.stop_fleet()
            raise

    @classmethod
    def stop_fleet(cls):
        cls.fleet.send_signal(signal.SIGTERM)
        cls.fleet.wait(60)
        cls.log.close()

    @classmethod
    def tearDownClass(cls):
        cls.browser.close()
        cls.stop_fleet()
        subprocess.run(["rm", "-rf", cls.run_dir], check=False)

    def cards(self):
        return {c["robot"]: c for c in json.loads(self.browser.evaluate(CARDS))}

    # (Numbered: the drawing is checked while every robot still drives, before the click.)
    def test_1_every_robot_is_drawn_with_its_path_state_battery_and_behaviour(self):
        def drawn():
            cards = self.cards()
            # A robot that has docked starts a new path from the dock, and stays put there.
            return len(cards) == 3 and all(
                c["online"] == "online" and (c["points"] >= 20 or c["fields"]["state"] == "docked")
                for c in cards.values()) and cards
        cards = wait_for(drawn, 90, "three robots with paths on the map",
                         lambda: ": %s" % self.cards())
        self.assertEqual(sorted(cards), ["r01", "r02", "r03"])
        for name, card in cards.items():
            self.assertIn(card["fields"]["state"], ("cleaning", "returning", "docked"), name)
            self.assertTrue(card["fields"]["battery"].endswith("%"), card)
            self.assertIn(card["fields"]["behaviour"],
                          ("docking", "obstacle_avoidance", "wall_following", "none"), name)
        # Each robot is drawn, and each that has not docked has a path beyond its disc (a
        # robot that docked starts a new path at the dock). The path may wind back under the
        # robot for a while, so this waits for it to show.
        def painted():
            pixels = json.loads(self.browser.evaluate(PATH_PIXELS))
            cards = self.cards()
            return all(
                pixels[n][0] > 0.8 * math.pi * (174 * c["scale"]) ** 2 and
                (c["fields"]["state"] == "docked" or pixels[n][1] >= 20)
                for n, c in cards.items())
        wait_for(painted, 60, "every robot and its path painted",
                 lambda: ": %s %s" % (self.browser.evaluate(PATH_PIXELS), self.cards()))
        png = self.browser.screenshot()
        with open(os.path.join(SHOTS, "web-map.png"), "wb") as f:
            f.write(png)
        self.assertEqual(png[:8], b"\x89PNG\r\n\x1a\n")
        width, height = struct.unpack(">II", png[16:24])
        self.assertEqual(width, 1280)  # the window's width; its height less the browser's own
        self.assertGreater(height, 600)
        self.assertGreater(len(png), 20000)  # three cards with paths, not a blank page

    def test_2_clicking_stop_puts_that_robot_and_only_it_in_idle(self):
        def driving():  # a robot still under way (one may have docked already)
            cards = self.cards()
            return sorted(n for n, c in cards.items() if c["mode"] == "auto")
        names = wait_for(driving, 90, "a robot in auto", lambda: ": %s" % self.cards())
        robot, others = names[0], [n for n in self.cards() if n != names[0]]
        rect = json.loads(self.browser.evaluate(
            """JSON.stringify(document.querySelector(
                 '.robot[data-robot="%s"] button[data-command="stop"]').getBoundingClientRect())"""
            % robot))
        self.browser.click(rect["x"] + rect["width"] / 2, rect["y"] + rect["height"] / 2)
        wait_for(lambda: self.cards()[robot]["mode"] == "idle", 30, "the map to show it idle")
        wait_for(lambda: "done, mode idle" in self.cards()[robot]["result"], 30,
                 "the command's result on the map")
        # The daemon itself changed, and the other robots did not.
        status = json.loads(subprocess.run(
            [BUILD + "/cli/behavectl", "--socket", "%s/fleet/%s/behaved.sock" % (self.run_dir, robot),
             "--json", "status"], check=True, capture_output=True, text=True).stdout)
        self.assertEqual(status["mode"], "idle")
        for other in others:
            self.assertNotEqual(self.cards()[other]["mode"], "idle", other)


if __name__ == "__main__":
    unittest.main()
