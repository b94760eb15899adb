# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""scripts/fleet stopped as a terminal's Ctrl-C stops it: SIGINT to its whole process group.
Every behaved stops its robot, and nothing of the run is left.
Usage: fleet_ctrl_c_test.py SOURCE_DIR BUILD_DIR"""

import os
import signal
import socket
import subprocess
import sys
import tempfile
import time


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def main():
    source, build = sys.argv[1], os.path.realpath(sys.argv[2])
    run = tempfile.mkdtemp(prefix="fleet-ctrl-c-")
    env = dict(os.environ, FLEET_DIR=run, FLEET_SKIP_BUILD="1", BUILD_DIR=build,
               FLEET_PORT=str(free_port()), FLEET_WS_PORT=str(free_port()))
    # Its own session, as a shell's foreground job has its own group.
    fleet = subprocess.Popen([source + "/scripts/fleet", "2"], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, start_new_session=True)
    seen = []
    deadline = time.monotonic() + 90
    for line in fleet.stdout:
        seen.append(line)
        if "2 robots in auto" in line or time.monotonic() > deadline:
            break
    assert any("2 robots in auto" in l for l in seen), "".join(seen)
    os.killpg(fleet.pid, signal.SIGINT)
    rest, _ = fleet.communicate(timeout=60)
    assert "fleet: stopped (2 robots)" in rest, rest
    left = subprocess.run(["pgrep", "-af", run], capture_output=True, text=True).stdout
    assert not left.strip(), "left running: " + left
    for robot in ("r01", "r02"):
        log = open(os.path.join(run, robot, "behaved.log")).read()
        assert "stopping the robot and exiting" in log, log[-500:]
    subprocess.run(["rm", "-rf", run], check=False)
    print("Ctrl-C: the fleet stopped, each behaved stopped its robot, nothing left running")


if __name__ == "__main__":
    main()
