// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// What behave-mqtt publishes and takes, as pure functions of behaved's STATUS and of the
// payloads that arrive: the retained state topics, Home Assistant's discovery messages,
// and commands turned into behaved's socket requests (docs/mqtt.md). No sockets here.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "behave/mqtt/bridge_config.hpp"
#include "behave/result.hpp"

namespace behave::mqtt {

struct Publication {
  std::string topic;
  std::string payload;
  bool retain = true;
  bool operator==(const Publication&) const = default;
};

// The topic names under <prefix>/<robot>/.
class Topics {
 public:
  Topics(std::string prefix, std::string robot);
  std::string of(std::string_view leaf) const { return base_ + "/" + std::string(leaf); }
  std::string availability() const { return of("availability"); }
  std::string command() const { return of("command"); }
  std::string result() const { return of("result"); }
  const std::string& robot() const { return robot_; }

 private:
  std::string base_, robot_;
};

// Home Assistant's vacuum state for a STATUS: docked, cleaning (auto), returning (the
// docking behaviour in control, or a dock asked for and not yet reached), idle, or error
// (no link to the robot).
std::string vacuum_state(const nlohmann::json& status, bool returning);

// Every retained state topic for a STATUS, each with its payload.
std::vector<Publication> state_publications(const nlohmann::json& status, const Topics& topics,
                                            bool returning);

// Home Assistant MQTT discovery: the vacuum and its sensors (battery, charging, the
// behaviour in control), all on one device. `version` is behave's.
std::vector<Publication> discovery_publications(const BridgeConfig& config, const Topics& topics,
                                                std::string_view version);

// A command as it arrives on <robot>/command: Home Assistant's plain words (start, stop,
// pause, return_to_base) or a JSON object {"id": "...", "command": "mode"|"start"|"stop"|
// "dock"|"enable"|"disable", "mode": ..., "name": ...}.
struct Command {
  std::string id;          // the sender's, echoed in the result ("" for plain words)
  std::string name;        // the command as named
  nlohmann::json request;  // behaved's request line, without its id
  bool returning = false;  // a dock (go home) asked for
};
// Errors say what was wrong, for the refusal published back (with the id when one parsed).
struct CommandError {
  std::string id;
  std::string message;
};
std::variant<Command, CommandError> parse_command(std::string_view payload);

// The result published on <robot>/result for a command's reply from behaved (its OK or
// ERROR object), or for a refusal here.
std::string command_result(const std::string& id, const std::string& command,
                           const nlohmann::json& reply);
std::string command_refusal(const std::string& id, const std::string& command,
                            const std::string& message);

}  // namespace behave::mqtt
