# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""The real behave-sim on a real pty and the real behaved on it, with the shipped config and
plugins, for the Python client's tests. Paths come from the environment ctest sets."""

import os
import re
import shutil
import subprocess
import tempfile
import time

SIM = os.environ.get("BEHAVE_SIM_BIN", "behave-sim")
DAEMON = os.environ.get("BEHAVE_DAEMON_BIN", "behaved")
CTL = os.environ.get("BEHAVE_CTL_BIN", "behavectl")
PLUGINS = os.environ.get("BEHAVE_PLUGIN_DIR", "")
SOURCE = os.environ.get("BEHAVE_SOURCE_DIR", ".")

# A 4 m square room, the dock on its south wall and the robot in the middle facing east.
OPEN_ROOM = """name = "open-room"
[[wall]]
points = [[0, 0], [4000, 0], [4000, 4000], [0, 4000], [0, 0]]
[dock]
x_mm = 2000
y_mm = 0
heading_deg = 90
[[start]]
x_mm = 1500
y_mm = 1500
heading_deg = 0
"""


def wait_for(predicate, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.02)
    raise AssertionError("timed out waiting for " + what)


class Rig:
    def __init__(self, world=OPEN_ROOM, start_mode="idle", replay=None):
        """The simulator in `world`, or with `replay` a recording served by behave-sim replay."""
        self.dir = tempfile.mkdtemp(prefix="behave-py-")
        self.link = os.path.join(self.dir, "create2")
        self.socket = os.path.join(self.dir, "behaved.sock")
        world_path = os.path.join(self.dir, "world.toml")
        with open(world_path, "w") as f:
            f.write(world)
        self._logs = [open(os.path.join(self.dir, name), "w") for name in ("sim.log", "behaved.log")]
        serve = ["replay", replay] if replay else ["serve", "--world", world_path]
        self.sim = subprocess.Popen([SIM] + serve + ["--link", self.link],
                                    stdout=subprocess.DEVNULL, stderr=self._logs[0])
        wait_for(lambda: os.path.exists(self.link), 10, "the simulator's pty")
        config = os.path.join(self.dir, "behaved.toml")
        with open(os.path.join(SOURCE, "config", "behaved.toml")) as f:
            text = f.read()
        text = re.sub(r'^state_dir = "".*$', 'state_dir = "%s/state"' % self.dir, text, flags=re.M)
        text = re.sub(r'^start_mode = "\w+"', 'start_mode = "%s"' % start_mode, text, flags=re.M)
        text = re.sub(r"^realtime_priority = \d+", "realtime_priority = 0", text, flags=re.M)
        text = re.sub(r"^lock_memory = \w+", "lock_memory = false", text, flags=re.M)
        with open(config, "w") as f:
            f.write(text)
        self.log_path = os.path.join(self.dir, "behaved.log")
        self.daemon = subprocess.Popen(
            [DAEMON, "--config", config, "--device", self.link, "--socket", self.socket,
             "--plugin-dir", PLUGINS],
            stdout=subprocess.DEVNULL, stderr=self._logs[1])
        try:
            wait_for(lambda: os.path.exists(self.socket), 10, "behaved's socket")
        except AssertionError:
            self.close()
            raise

    def record(self, path, seconds):
        """behavectl record, for `seconds`."""
        subprocess.run([CTL, "--socket", self.socket, "record", path, "--duration", str(seconds),
                        "--quiet"], check=True, timeout=seconds + 30)

    def log(self):
        with open(self.log_path) as f:
            return f.read()

    def close(self):
        for process in (self.daemon, self.sim):  # the daemon first: it stops the wheels
            if process.poll() is None:
                process.terminate()
                try:
                    process.wait(10)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
        for log in self._logs:
            log.close()
        shutil.rmtree(self.dir, ignore_errors=True)
