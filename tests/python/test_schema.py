# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""api/schema/protocol.schema.json against what the real daemon sends: every message of a
session that makes every kind (each reply, watched STATUS, each EVENT it can be led to, and
ERRORs), every request the client sends, and messages the schema must refuse."""

import copy
import json
import os
import socket
import unittest

import jsonschema

import behave
from rig import Rig, SOURCE, wait_for

SCHEMA_PATH = os.path.join(SOURCE, "api", "schema", "protocol.schema.json")


def load_schema():
    with open(SCHEMA_PATH) as f:
        return json.load(f)


def validator(schema, part=None):
    if part:
        schema = {"$ref": "#/$defs/" + part, "$defs": schema["$defs"]}
    return jsonschema.Draft202012Validator(schema)


class Recording(behave.Client):
    """A client that keeps every message it received and every request it sent."""

    def __init__(self, path):
        self.received, self.sent = [], []
        super().__init__(path)

    def _receive(self, timeout=None):
        message = super()._receive(timeout)
        self.received.append(message)
        return message

    def _send(self, message):
        self.sent.append(message)
        super()._send(message)


def kind(message):
    return (message["class"], message.get("request") or message.get("event"))


class SchemaTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.schema = load_schema()
        jsonschema.Draft202012Validator.check_schema(cls.schema)
        cls.messages = validator(cls.schema)
        cls.requests = validator(cls.schema, "request")
        cls.rig = Rig()
        try:
            cls.robot = Recording(cls.rig.socket)
            try:
                cls.session(cls.robot, cls.rig)
            finally:
                cls.robot.close()
        finally:
            cls.rig.close()

    @staticmethod
    def session(robot, rig):
        wait_for(lambda: robot.status()["link"] == "up", 15, "the link to come up")
        watched = robot.watch(rate_hz=20, timeout=5)
        next(watched)
        robot.stats()
        robot.mode("auto")
        robot.disable("wall_following")
        robot.enable("wall_following")
        robot.mode("manual")
        robot.drive(50, 50, for_s=0.2)
        robot.reload()
        robot.locate()
        for refused in (lambda: robot.drive(900, 0), lambda: robot.mode("sideways"),
                        lambda: robot.enable("ghost"), lambda: robot.request({"class": "nope"})):
            try:
                refused()
            except behave.RequestError:
                pass
        robot.mode("idle")
        # A recording's reply and its REC lines, then the recording stopped.
        robot.request({"class": "record"})
        while robot._receive()["class"] != "REC":  # its header follows the reply
            pass
        robot.request({"class": "record", "enable": False})
        # The link drops and comes back: link_down and link_up, stale and fresh sensors.
        rig.sim.send_signal(19)  # SIGSTOP: the robot stops streaming
        seen = set()
        try:
            for message in watched:
                seen.add(kind(message))
                if ("EVENT", "stale_sensors") in seen:
                    break
        finally:
            rig.sim.send_signal(18)  # SIGCONT
        for message in watched:
            if kind(message) == ("EVENT", "sensors_fresh"):
                break
        watched.close()
        robot.status()

    def test_every_message_the_daemon_sent_is_valid(self):
        for message in self.robot.received:
            errors = sorted(self.messages.iter_errors(message), key=str)
            self.assertFalse(errors, "%s: %s" % (json.dumps(message)[:300], errors[:1]))

    def test_the_session_made_every_kind_of_message(self):
        kinds = {kind(m) for m in self.robot.received}
        for expected in [("VERSION", None), ("STATUS", None), ("STATS", None), ("WATCH", None),
                         ("ERROR", None), ("OK", "mode"), ("OK", "enable"), ("OK", "disable"),
                         ("OK", "drive"), ("OK", "reload"), ("OK", "locate"), ("RECORD", None), ("REC", None),
                         ("EVENT", "mode_changed"),
                         ("EVENT", "stale_sensors"), ("EVENT", "sensors_fresh")]:
            self.assertIn(expected, kinds)
        watch_replies = {m["enable"] for m in self.robot.received if m["class"] == "WATCH"}
        self.assertEqual(watch_replies, {True, False})

    def test_every_request_the_client_sent_is_valid_and_the_bad_ones_are_not(self):
        good = [m for m in self.robot.sent if m.get("class") != "nope"
                and not (m.get("class") == "drive" and abs(m["left_mm_s"]) > 500)
                and m.get("mode") != "sideways"]
        for request in good:
            self.assertTrue(self.requests.is_valid(request), request)
        for bad in [{"class": "nope"}, {"class": "drive", "left_mm_s": 900, "right_mm_s": 0},
                    {"class": "mode", "mode": "sideways"}, {"class": "drive", "left_mm_s": 1},
                    {"class": "watch", "rate_hz": 0}, {"class": "status", "id": "x" * 65}]:
            self.assertFalse(self.requests.is_valid(bad), bad)

    def test_the_schema_refuses_what_the_daemon_must_not_send(self):
        status = next(m for m in self.robot.received if m["class"] == "STATUS" and m["time"])
        broken = []
        for path, value in [(("mode",), "flying"), (("pose", "heading_deg"), 270.0),
                            (("drive", "left_mm_s"), 900.0), (("time",), "yesterday"),
                            (("sensors", "light_bump_signals"), [1, 2]), (("surprise",), 1)]:
            message = copy.deepcopy(status)
            target = message
            for key in path[:-1]:
                target = target[key]
            target[path[-1]] = value
            broken.append(message)
        missing = copy.deepcopy(status)
        del missing["pose"]
        broken.append(missing)
        broken.append({"class": "EVENT", "event": "exploded", "mode": "auto"})
        broken.append({"class": "OK", "request": "mode"})
        for message in broken:
            self.assertFalse(self.messages.is_valid(message), json.dumps(message)[:200])


class RawSocketTest(unittest.TestCase):
    """The raw socket, with no client library: the greeting and an oversize line's ERROR."""

    def test_raw_lines_are_valid_too(self):
        schema = validator(load_schema())
        rig = Rig()
        try:
            with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
                s.settimeout(10)
                s.connect(rig.socket)
                stream = s.makefile("rwb")
                greeting = json.loads(stream.readline())
                stream.write(b"not json\n" + b"[1]\n" + b'{"class":"x"' + b" " * 5000 + b"}\n")
                stream.flush()
                replies = []
                try:
                    for line in stream:  # until the daemon closes
                        replies.append(json.loads(line))
                except ConnectionResetError:
                    pass  # it closed with our unread bytes in its buffer
                stream.close()
            for message in [greeting] + replies:
                self.assertTrue(schema.is_valid(message), message)
            self.assertEqual([m["class"] for m in replies], ["ERROR"] * 3)
            self.assertIn("longer than 4096 bytes", replies[-1]["message"])
        finally:
            rig.close()


if __name__ == "__main__":
    unittest.main()
