# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""behave-mqtt's Home Assistant discovery payloads (behave-mqtt --print-discovery) against
mqtt/schema/home-assistant-discovery.schema.json, written from Home Assistant's MQTT
documentation, and that schema against payloads Home Assistant would not take."""

import copy
import json
import os
import subprocess
import tempfile
import unittest

import jsonschema

from rig import SOURCE

SCHEMA_PATH = os.path.join(SOURCE, "mqtt", "schema", "home-assistant-discovery.schema.json")
BRIDGE = os.environ["BEHAVE_MQTT_BIN"]


def validator(part):
    with open(SCHEMA_PATH) as f:
        schema = json.load(f)
    return jsonschema.Draft202012Validator({"$ref": "#/$defs/" + part, "$defs": schema["$defs"]})


def discovery(config_text):
    """(topic, payload) for each discovery message the bridge would publish."""
    with tempfile.NamedTemporaryFile("w", suffix=".toml") as config:
        config.write(config_text)
        config.flush()
        out = subprocess.run([BRIDGE, "--print-discovery", "--config", config.name],
                             check=True, capture_output=True, text=True, timeout=30).stdout
    lines = out.splitlines()
    return [(lines[i], json.loads(lines[i + 1])) for i in range(0, len(lines), 2)]


def component_of(topic, prefix="homeassistant"):
    # <discovery_prefix>/<component>/<node_id>/<object_id>/config
    parts = topic[len(prefix) + 1:].split("/")
    assert topic.startswith(prefix + "/") and len(parts) == 4 and parts[3] == "config", topic
    return parts[0]


class DiscoveryTest(unittest.TestCase):
    def test_every_payload_is_valid_for_its_component(self):
        messages = discovery('[topics]\nrobot = "r1"\n')
        components = [component_of(t) for t, _ in messages]
        self.assertEqual(sorted(components), ["binary_sensor", "sensor", "sensor", "vacuum"])
        for topic, payload in messages:
            errors = [e.message for e in validator(component_of(topic)).iter_errors(payload)]
            self.assertEqual(errors, [], topic)
        ids = [p["unique_id"] for _, p in messages]
        self.assertEqual(len(ids), len(set(ids)))
        # All on one device, whose identifier is the robot's.
        self.assertEqual({json.dumps(p["device"], sort_keys=True) for _, p in messages},
                         {json.dumps(messages[0][1]["device"], sort_keys=True)})
        self.assertEqual(messages[0][1]["device"]["identifiers"], ["behave_r1"])

    def test_the_vacuum_takes_home_assistants_command_words_on_the_bridges_topic(self):
        vacuum = next(p for t, p in discovery('[topics]\nrobot = "r1"\n')
                      if component_of(t) == "vacuum")
        self.assertEqual(vacuum["command_topic"], "behave/r1/command")
        self.assertEqual(vacuum["state_topic"], "behave/r1/state")
        self.assertEqual(vacuum["availability_topic"], "behave/r1/availability")
        # Each feature's default payload is a word the bridge takes (MqttCommand.* there).
        self.assertLessEqual(set(vacuum["supported_features"]),
                             {"start", "stop", "pause", "return_home", "status", "locate"})

    def test_prefixes_and_names_from_the_config_are_used(self):
        messages = discovery('[topics]\nprefix = "lab/robots"\nrobot = "k-7"\n'
                             '[home_assistant]\nprefix = "ha"\nname = "Kitchen robot"\n')
        for topic, payload in messages:
            self.assertTrue(topic.startswith("ha/"), topic)
            self.assertTrue(payload["availability_topic"].startswith("lab/robots/k-7/"))
            self.assertEqual(payload["device"]["name"], "Kitchen robot")
            self.assertEqual(list(validator(component_of(topic, "ha")).iter_errors(payload)), [])

    def test_the_schema_refuses_what_home_assistant_would_not_take(self):
        vacuum = next(p for t, p in discovery('[topics]\nrobot = "r1"\n')
                      if component_of(t) == "vacuum")
        check = validator("vacuum")
        self.assertTrue(check.is_valid(vacuum))
        for change in (
                lambda p: p.pop("unique_id"),
                lambda p: p.update(comand_topic=p.pop("command_topic")),  # misspelt
                lambda p: p.update(supported_features=["start", "battery"]),  # gone in 2026.8
                lambda p: p.update(schema="legacy"),
                lambda p: p.update(state_topic="behave/+/state"),
                lambda p: p["device"].pop("identifiers")):
            bad = copy.deepcopy(vacuum)
            change(bad)
            self.assertFalse(check.is_valid(bad), bad)
        state = validator("vacuum_state")
        self.assertTrue(state.is_valid({"state": "returning"}))
        self.assertFalse(state.is_valid({"state": "charging"}))
        self.assertFalse(state.is_valid({"state": "idle", "battery_level": 50}))


if __name__ == "__main__":
    unittest.main()
