// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/mqtt/messages.hpp"

namespace behave::mqtt {
namespace {

using nlohmann::json;

std::string text_of(const json& status, const char* key, const char* otherwise) {
  const auto it = status.find(key);
  return it != status.end() && it->is_string() ? it->get<std::string>() : otherwise;
}

bool flag_of(const json& status, const char* key) {
  const auto it = status.find(key);
  return it != status.end() && it->is_boolean() && it->get<bool>();
}

const char* on_off(bool on) {
  return on ? "ON" : "OFF";
}

std::string behaviour_in_control(const json& status) {
  const auto it = status.find("in_control");
  if (it == status.end() || !it->is_object()) return "none";
  return text_of(*it, "behaviour", "none");
}

json device(const BridgeConfig& config, const Topics& topics, std::string_view version) {
  return {{"identifiers", json::array({"behave_" + topics.robot()})},
          {"name", config.device_name},
          {"manufacturer", "iRobot"},
          {"model", "Create 2 (behave)"},
          {"sw_version", std::string(version)}};
}

// The keys every entity of the device shares.
json entity(const BridgeConfig& config, const Topics& topics, std::string_view version,
            const std::string& object, const std::string& name) {
  return {{"name", name},
          {"unique_id", "behave_" + topics.robot() + "_" + object},
          {"availability_topic", topics.availability()},
          {"payload_available", "online"},
          {"payload_not_available", "offline"},
          {"device", device(config, topics, version)}};
}

Publication discovery(const BridgeConfig& config, const Topics& topics, const char* component,
                      const std::string& object, const json& payload) {
  return {config.discovery_prefix + "/" + component + "/behave_" + topics.robot() + "/" + object +
              "/config",
          payload.dump(), true};
}

// A plain Home Assistant command word as behaved's request.
std::optional<Command> word_command(std::string_view word) {
  Command c;
  c.name = std::string(word);
  if (word == "start") {
    c.request = {{"class", "mode"}, {"mode", "auto"}};
  } else if (word == "stop" || word == "pause") {
    c.request = {{"class", "mode"}, {"mode", "idle"}};
  } else if (word == "locate") {
    c.request = {{"class", "locate"}};
  } else if (word == "return_to_base" || word == "dock") {
    c.request = {{"class", "mode"}, {"mode", "dock"}};
    c.returning = true;
  } else {
    return std::nullopt;
  }
  return c;
}

}  // namespace

Topics::Topics(std::string prefix, std::string robot)
    : base_(std::move(prefix) + "/" + robot), robot_(std::move(robot)) {}

std::string vacuum_state(const json& status, bool returning) {
  const std::string mode = text_of(status, "mode", "idle");
  if (mode == "docked" || flag_of(status, "on_dock")) return "docked";
  if (text_of(status, "link", "down") != "up") return "error";
  if (mode == "auto") {
    if (returning || behaviour_in_control(status) == "docking") return "returning";
    return "cleaning";
  }
  return "idle";
}

std::vector<Publication> state_publications(const json& status, const Topics& topics,
                                            bool returning) {
  std::vector<Publication> out;
  // The battery is its own sensor: Home Assistant deprecated the vacuum's battery_level in
  // 2025.8 and stopped reading it in 2026.8.
  const json state{{"state", vacuum_state(status, returning)}};
  out.push_back({topics.of("state"), state.dump(), true});
  out.push_back({topics.of("mode"), text_of(status, "mode", "idle"), true});
  out.push_back({topics.of("oi_mode"), text_of(status, "oi_mode", "off"), true});
  out.push_back({topics.of("link"), text_of(status, "link", "down"), true});
  out.push_back({topics.of("charging"), on_off(flag_of(status, "charging")), true});
  out.push_back({topics.of("docked"), on_off(flag_of(status, "on_dock")), true});
  out.push_back({topics.of("behaviour"), behaviour_in_control(status), true});
  out.push_back({topics.of("action"), text_of(status, "action", "stop"), true});
  if (const auto b = status.find("battery"); b != status.end() && b->is_object())
    out.push_back({topics.of("battery"), b->dump(), true});
  if (const auto p = status.find("pose"); p != status.end() && p->is_object())
    out.push_back({topics.of("pose"), p->dump(), true});
  return out;
}

std::vector<Publication> discovery_publications(const BridgeConfig& config, const Topics& topics,
                                                std::string_view version) {
  std::vector<Publication> out;
  auto vacuum = entity(config, topics, version, "vacuum", config.device_name);
  vacuum["schema"] = "state";
  vacuum["state_topic"] = topics.of("state");
  vacuum["command_topic"] = topics.command();
  vacuum["supported_features"] =
      json::array({"start", "stop", "pause", "return_home", "status", "locate"});
  out.push_back(discovery(config, topics, "vacuum", "vacuum", vacuum));

  auto battery = entity(config, topics, version, "battery", "Battery");
  battery["state_topic"] = topics.of("battery");
  battery["value_template"] = "{{ value_json.percent | round(0) }}";
  battery["device_class"] = "battery";
  battery["unit_of_measurement"] = "%";
  battery["state_class"] = "measurement";
  out.push_back(discovery(config, topics, "sensor", "battery", battery));

  auto charging = entity(config, topics, version, "charging", "Charging");
  charging["state_topic"] = topics.of("charging");
  charging["device_class"] = "battery_charging";
  charging["payload_on"] = "ON";
  charging["payload_off"] = "OFF";
  out.push_back(discovery(config, topics, "binary_sensor", "charging", charging));

  auto behaviour = entity(config, topics, version, "behaviour", "Behaviour in control");
  behaviour["state_topic"] = topics.of("behaviour");
  behaviour["icon"] = "mdi:robot-vacuum";
  out.push_back(discovery(config, topics, "sensor", "behaviour", behaviour));
  return out;
}

std::variant<Command, CommandError> parse_command(std::string_view payload) {
  while (!payload.empty() &&
         (payload.back() == '\n' || payload.back() == '\r' || payload.back() == ' '))
    payload.remove_suffix(1);
  if (payload.empty() || payload.front() != '{') {
    if (auto c = word_command(payload)) return *c;
    return CommandError{"", "unknown command '" + std::string(payload.substr(0, 64)) +
                                "' (start, stop, pause, return_to_base, locate, or a JSON object)"};
  }
  const json j = json::parse(payload, nullptr, false);
  if (!j.is_object()) return CommandError{"", "a command is a word or a JSON object"};
  std::string id;
  if (const auto it = j.find("id"); it != j.end()) {
    if (!it->is_string() || it->get<std::string>().size() > 64)
      return CommandError{"", "\"id\" must be a string of at most 64 characters"};
    id = it->get<std::string>();
  }
  const auto name = j.find("command");
  if (name == j.end() || !name->is_string())
    return CommandError{id, "a command needs a \"command\" string"};
  const std::string word = name->get<std::string>();
  const auto text = [&](const char* key) -> std::optional<std::string> {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_string()) return std::nullopt;
    return it->get<std::string>();
  };
  Command c;
  c.id = id;
  c.name = word;
  if (word == "mode") {
    const auto mode = text("mode");
    if (!mode) return CommandError{id, "mode: needs \"mode\" (idle, auto, manual, dock, undock)"};
    c.request = {{"class", "mode"}, {"mode", *mode}};
    c.returning = *mode == "dock";
  } else if (word == "enable" || word == "disable") {
    const auto behaviour = text("name");
    if (!behaviour) return CommandError{id, word + ": needs \"name\", the behaviour's"};
    c.request = {{"class", word}, {"name", *behaviour}};
  } else if (auto plain = word_command(word)) {
    plain->id = id;
    return *plain;
  } else {
    return CommandError{id, "unknown command '" + word.substr(0, 64) +
                                "' (mode, start, stop, pause, dock, locate, enable, disable)"};
  }
  return c;
}

std::string command_result(const std::string& id, const std::string& command, const json& reply) {
  json out{{"id", id.empty() ? json(nullptr) : json(id)}, {"command", command}};
  if (reply.value("class", "") == "OK") {
    out["ok"] = true;
    for (const char* key : {"mode", "behaviour", "enabled"})
      if (reply.contains(key)) out[key] = reply[key];
  } else {
    out["ok"] = false;
    out["error"] = reply.value("message", "refused");
  }
  return out.dump();
}

std::string command_refusal(const std::string& id, const std::string& command,
                            const std::string& message) {
  return json{{"id", id.empty() ? json(nullptr) : json(id)},
              {"command", command},
              {"ok", false},
              {"error", message}}
      .dump();
}

}  // namespace behave::mqtt
