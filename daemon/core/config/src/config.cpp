// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/config.hpp"

#include <grp.h>

#include <set>
#include <sstream>

#include "behave/core/modes.hpp"
#include "behave/oi/packets.hpp"
#include "behave/oi/stream_copies.hpp"
#include "behave/toml/toml_fields.hpp"

namespace behave::core {
namespace {

std::string position(const std::string& file, const toml::source_region& where) {
  std::ostringstream out;
  out << file << ':' << where.begin.line << ':' << where.begin.column;
  return out.str();
}

void read_robot(TomlFields& f, Config& c) {
  std::int64_t baud = c.baud, retries = c.stream_retries;
  f.read("device", c.device).read("baud", baud).read("oi_mode", c.oi_mode);
  f.read("latency_timer", c.set_latency_timer)
      .read_in("stream_timeout_ms", c.stream_timeout_ms, 20, 10000)
      .read_in("stream_retries", retries, 0, 100)
      .read_in("reconnect_max_s", c.reconnect_max_s, 0.1, 600)
      .read_in("keep_awake_s", c.keep_awake_s, 0, 3600);
  std::int64_t copies = c.stream_copies;
  f.read("stream_copies", copies).range("stream_copies", "1 or 2");
  if (copies != 1 && copies != 2) f.reject("stream_copies", "must be 1 or 2");
  f.range("baud", "19200, 57600 or 115200").range("oi_mode", "safe or full");
  f.range("stream_packets", "OI packet ids; the frame, copies included, within 172 bytes");
  c.stream_copies = copies == 1 ? 1 : 2;
  const auto* packets = f.array("stream_packets");
  if (packets) {
    c.stream_packets.clear();
    for (const auto& node : *packets) {
      auto id = node.value<std::int64_t>();
      if (!id || *id < 0 || *id > 255 || !oi::data_size(static_cast<std::uint8_t>(*id))) {
        f.errors().add(node.source(), f.key_path("stream_packets"), "not an OI packet or group id");
        return;
      }
      c.stream_packets.push_back(static_cast<std::uint8_t>(*id));
    }
  }
  const auto size = oi::stream_frame_size(oi::stream_request(c.stream_packets, c.stream_copies));
  if (c.stream_packets.empty() || !size || *size > oi::stream_slot_bytes) {
    const std::string limit = "the stream frame must be 1.." +
                              std::to_string(oi::stream_slot_bytes) +
                              " bytes to fit the 15 ms slot";
    const std::string sent = size ? " (it is " + std::to_string(*size) + " bytes with " +
                                        std::to_string(c.stream_copies) + " copies)"
                                  : "";
    if (packets)
      f.errors().add(packets->source(), f.key_path("stream_packets"), limit + sent);
    else
      f.reject("stream_copies", limit + sent);
  }
  const std::set<std::int64_t> bauds{19200, 57600, 115200};
  if (!bauds.contains(baud)) f.reject("baud", "must be 19200, 57600 or 115200");
  if (c.oi_mode != "safe" && c.oi_mode != "full") {
    f.reject("oi_mode", "must be \"safe\" or \"full\"");
  }
  c.baud = static_cast<int>(baud);
  c.stream_retries = static_cast<int>(retries);
}

void read_control(TomlFields& f, Config& c) {
  std::int64_t priority = c.realtime_priority, strikes = c.quarantine_after;
  std::int64_t evidence = c.evidence_frames;
  f.read_in("period_ms", c.period_ms, 5, 100)
      .read_in("frame_grace_ms", c.frame_grace_ms, 0.5, 50)
      .read_in("align_after_ms", c.align_after_ms, 0, 10)
      .read_in("realtime_priority", priority, 0, 98)  // the stop thread runs one above it
      .read("lock_memory", c.lock_memory)
      .read_in("stale_after_ms", c.stale_after_ms, 15, 2000)
      .read("start_mode", c.start_mode)
      .read_in("max_wheel_speed_mm_s", c.max_wheel_speed_mm_s, 10, 500)
      .read_in("manual_timeout_ms", c.manual_timeout_ms, 50, 10000)
      .read_in("quarantine_after", strikes, 1, 1000)
      .read_in("stuck_limit_ms", c.stuck_limit_ms, 100, 60000)
      .read_in("evidence_frames", evidence, 1, 20)
      .read_in("cliff_hold_ms", c.cliff_hold_ms, 0, 5000)
      .read_in("bump_creep_mm_s", c.bump_creep_mm_s, 0, 500)
      .read("seed", c.seed)
      .read_in("undock_speed_mm_s", c.undock_speed_mm_s, 10, 500)
      .read_in("undock_time_s", c.undock_time_s, 0.1, 30)
      .read("after_undock", c.after_undock);
  // No longer used; older configs still load.
  f.range("align_after_ms", "ignored: no longer used, older configs still load");
  f.range("start_mode", "idle, auto or manual").range("after_undock", "idle, auto or manual");
  if (!parse_start_mode(c.start_mode)) {
    f.reject("start_mode", "must be idle, auto or manual");
  }
  if (!parse_start_mode(c.after_undock)) {
    f.reject("after_undock", "must be idle, auto or manual");
  }
  c.realtime_priority = static_cast<int>(priority);
  c.quarantine_after = static_cast<int>(strikes);
  c.evidence_frames = static_cast<int>(evidence);
}

void read_socket(TomlFields& f, Config& c) {
  std::int64_t clients = c.max_clients, per_user = c.max_clients_per_user,
               reserved = c.reserved_clients;
  f.read("path", c.socket_path).read("mode", c.socket_mode).read("group", c.socket_group);
  f.read("control_group", c.control_group).read_in("max_clients", clients, 1, 1024);
  f.read_in("max_clients_per_user", per_user, 1, 1024)
      .read_in("reserved_clients", reserved, 0, 1023);
  f.range("mode", "an octal mode up to \"0777\"").range("group", "an existing group or \"\"");
  f.range("control_group", "an existing group or \"\"");
  f.read_in("idle_timeout_s", c.idle_timeout_s, 0, 86400);
  c.max_clients = static_cast<int>(clients);
  c.max_clients_per_user = static_cast<int>(per_user);
  c.reserved_clients = static_cast<int>(reserved);
  if (c.socket_mode.empty() || c.socket_mode.size() > 4 ||
      c.socket_mode.find_first_not_of("01234567") != std::string::npos ||
      std::stoul(c.socket_mode, nullptr, 8) > 0777) {
    f.reject("mode", "must be an octal mode no more than 0777, such as \"0660\"");
  }
  // Checked here, so that --check-config finds what would otherwise fail only at start.
  for (const auto& [key, group] :
       {std::pair{"group", c.socket_group}, std::pair{"control_group", c.control_group}}) {
    if (!group.empty() && !::getgrnam(group.c_str()))
      f.reject(key, "no such group '" + group + "'");
  }
}

void read_params(const toml::table& table, const std::string& prefix, TomlErrors& errors,
                 Params& params) {
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    const std::string where = position(errors.file, node.source());
    if (auto b = node.as_boolean()) {
      params.set(name, b->get(), where);
    } else if (auto i = node.as_integer()) {
      params.set(name, i->get(), where);
    } else if (auto d = node.as_floating_point()) {
      params.set(name, d->get(), where);
    } else if (auto s = node.as_string()) {
      params.set(name, s->get(), where);
    } else {
      errors.add(node.source(), prefix + "." + name, "params are numbers, booleans or strings");
    }
  }
}

void read_behaviour(TomlFields& f, BehaviourConfig& b) {
  f.read("name", b.name, true).read("plugin", b.plugin).read("enabled", b.enabled);
  f.read("preempts_manual", b.preempts_manual).read_in("step_budget_ms", b.step_budget_ms, 0, 1000);
  f.read_in("wall_budget_ms", b.wall_budget_ms, 0, 1000);
  f.read_in("step_memory_budget_kib", b.step_memory_budget_kib, 0, 1024 * 1024)
      .read_in("memory_budget_mib", b.memory_budget_mib, 0, 4096);
  f.range("name", "1 to 64 letters, digits, '_', '.' or '-'");
  // The API and behavectl name behaviours by this: a word, not empty, not a sentence.
  const bool word = !b.name.empty() && b.name.size() <= 64 &&
                    b.name.find_first_not_of(
                        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                        "0123456789_.-") == std::string::npos;
  if (f.node().get("name") && !word)
    f.reject("name", "must be 1 to 64 letters, digits, '_', '.' or '-'");
  if (b.plugin.empty()) b.plugin = b.name;
  if (const auto* params = f.table("params"))
    read_params(*params, f.key_path("params"), f.errors(), b.params);
  f.reject_unknown_keys();
}

template <class Read>
void section(TomlFields& f, std::string_view key, Read read) {
  if (const auto* table = f.table(key)) {
    TomlFields sub(*table, std::string(key), f.errors());
    read(sub);
    sub.reject_unknown_keys();
  }
}

Result<Config> config_from(const Result<toml::table>& parsed, const std::string& path,
                           std::map<std::string, std::string>* catalogue = nullptr) {
  if (!parsed) return Error{parsed.error()};
  TomlErrors errors{path, {}, catalogue};
  TomlFields top(*parsed, "", errors);
  Config c;
  c.source = path;
  section(top, "robot", [&](TomlFields& f) { read_robot(f, c); });
  section(top, "control", [&](TomlFields& f) { read_control(f, c); });
  section(top, "socket", [&](TomlFields& f) { read_socket(f, c); });
  section(top, "plugins",
          [&](TomlFields& f) { f.read("dir", c.plugin_dir).read("state_dir", c.state_dir); });
  std::set<std::string> names;
  if (const auto* entries = top.array("behaviour")) {
    std::size_t index = 0;
    for (const auto& node : *entries) {
      const std::string prefix = "behaviour[" + std::to_string(index++) + "]";
      const auto* table = node.as_table();
      if (!table) {
        errors.add(node.source(), prefix, "expected a [[behaviour]] table");
        break;
      }
      TomlFields f(*table, prefix, errors);
      BehaviourConfig b;
      b.where = position(path, table->source());
      read_behaviour(f, b);
      if (!b.name.empty() && !names.insert(b.name).second) {
        errors.add(table->source(), prefix + ".name", "behaviour '" + b.name + "' is listed twice");
      }
      c.behaviours.push_back(std::move(b));
    }
  }
  top.reject_unknown_keys();
  if (!errors.ok()) return Error{errors.first};
  return c;
}

}  // namespace

Result<Config> load_config(const std::string& path) {
  return config_from(parse_toml_file(path), path);
}

Result<Config> parse_config(std::string_view text, const std::string& source) {
  return config_from(parse_toml_text(text, source), source);
}

std::map<std::string, std::string> config_catalogue() {
  // Every table present once, so every reader runs and asks for each of its keys.
  static constexpr std::string_view every_table =
      "[robot]\n[control]\n[socket]\n[plugins]\n[[behaviour]]\nname = \"b\"\n";
  std::map<std::string, std::string> asked, keys;
  // The skeleton is not a usable config (no plugin loads here); only the keys asked count.
  [[maybe_unused]] const auto skeleton =
      config_from(parse_toml_text(every_table, "catalogue"), "catalogue", &asked);
  for (auto& [path, values] : asked) {
    std::string key = path;
    if (key.starts_with("behaviour[")) key = "behaviour" + key.substr(key.find(']') + 1);
    keys[key] = values;
  }
  return keys;
}

}  // namespace behave::core
