// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// behave-mqtt's TOML config (docs/mqtt.md), checked as behaved's is: every error is
// file:line:column, unknown keys are errors, numbers are bounded (nan included).
#include <cstdint>
#include <string>
#include <string_view>

#include "behave/result.hpp"

namespace behave::mqtt {

struct BrokerConfig {
  std::string host = "localhost";
  std::int64_t port = 1883;
  std::string username;
  std::string password;       // or password_file: its first line
  std::string password_file;  // read at start, so the config may stay world-readable
  std::string client_id;      // "" = behave-mqtt-<robot>
  std::int64_t keepalive_s = 30;
  bool tls = false;
  std::string ca_file;    // TLS: the CA of the broker's certificate ("" = the system's)
  std::string cert_file;  // TLS: a client certificate and its key, when the broker asks
  std::string key_file;
  double reconnect_min_s = 1.0;  // the wait after a failed connection, doubling to
  double reconnect_max_s = 60.0;
};

struct BridgeConfig {
  std::string source;    // the file read
  std::string socket;    // behaved's socket; "" = behavectl's default search
  double rate_hz = 2.0;  // state published at most this often (changes only)
  double behaved_reconnect_max_s = 5.0;
  BrokerConfig broker;
  std::string prefix = "behave";  // topics: <prefix>/<robot>/...
  std::string robot;              // "" = this machine's hostname
  bool discovery = true;          // Home Assistant MQTT discovery
  std::string discovery_prefix = "homeassistant";
  std::string device_name;  // as Home Assistant shows it; "" = "Create 2 <robot>"
};

Result<BridgeConfig> load_bridge_config(const std::string& path);
Result<BridgeConfig> parse_bridge_config(std::string_view text, const std::string& source);

// A robot name as topics and Home Assistant's ids take it: 1..64 of [A-Za-z0-9_-].
bool valid_robot_name(std::string_view name);
// An MQTT topic level prefix: non-empty, no wildcards, no empty levels at its ends.
bool valid_topic_prefix(std::string_view prefix);

}  // namespace behave::mqtt
