// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/mqtt/bridge_config.hpp"

#include <unistd.h>

#include <fstream>

#include "behave/toml/toml_fields.hpp"

namespace behave::mqtt {
namespace {

template <class Read>
void section(TomlFields& top, std::string_view key, Read read) {
  if (const auto* table = top.table(key)) {
    TomlFields sub(*table, std::string(key), top.errors());
    read(sub);
    sub.reject_unknown_keys();
  }
}

void read_broker(TomlFields& f, BrokerConfig& b) {
  f.read("host", b.host)
      .read_in("port", b.port, 1, 65535)
      .read("username", b.username)
      .read("password", b.password)
      .read("password_file", b.password_file)
      .read("client_id", b.client_id)
      .read_in("keepalive_s", b.keepalive_s, 5, 3600)
      .read("tls", b.tls)
      .read("ca_file", b.ca_file)
      .read("cert_file", b.cert_file)
      .read("key_file", b.key_file)
      .read_in("reconnect_min_s", b.reconnect_min_s, 0.1, 600)
      .read_in("reconnect_max_s", b.reconnect_max_s, 0.1, 3600);
  if (b.host.empty()) f.reject("host", "must name the broker");
  if (!b.password.empty() && !b.password_file.empty())
    f.reject("password_file", "give password or password_file, not both");
  if ((!b.password.empty() || !b.password_file.empty()) && b.username.empty())
    f.reject("username", "a password needs a username");
  if (b.cert_file.empty() != b.key_file.empty())
    f.reject(b.cert_file.empty() ? "key_file" : "cert_file", "cert_file and key_file go together");
  if (!b.tls && (!b.ca_file.empty() || !b.cert_file.empty()))
    f.reject(!b.ca_file.empty() ? "ca_file" : "cert_file", "needs tls = true");
  if (b.reconnect_min_s > b.reconnect_max_s)
    f.reject("reconnect_min_s", "must be <= reconnect_max_s");
  if (b.client_id.size() > 128) f.reject("client_id", "must be at most 128 characters");
}

void read_behaved(TomlFields& f, BridgeConfig& c) {
  f.read("socket", c.socket)
      .read_in("rate_hz", c.rate_hz, 0.1, 66.7)
      .read_in("reconnect_max_s", c.behaved_reconnect_max_s, 0.1, 600);
}

void read_topics(TomlFields& f, BridgeConfig& c) {
  f.read("prefix", c.prefix).read("robot", c.robot);
  f.range("robot", "1 to 64 letters, digits, '_' or '-'; \"\" = the hostname");
  if (!valid_topic_prefix(c.prefix))
    f.reject("prefix", "must be topic levels without '+', '#' or empty levels");
  if (f.node().get("robot") && !c.robot.empty() && !valid_robot_name(c.robot))
    f.reject("robot", "must be 1 to 64 letters, digits, '_' or '-'");
}

void read_home_assistant(TomlFields& f, BridgeConfig& c) {
  f.read("discovery", c.discovery).read("prefix", c.discovery_prefix).read("name", c.device_name);
  if (!valid_topic_prefix(c.discovery_prefix))
    f.reject("prefix", "must be topic levels without '+', '#' or empty levels");
}

std::string hostname_robot() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) return "create2";
  std::string name;
  for (const char* p = host; *p && *p != '.'; ++p)
    name += valid_robot_name(std::string_view(p, 1)) ? *p : '_';
  return name.empty() || name.size() > 64 ? "create2" : name;
}

Result<BridgeConfig> config_from(const Result<toml::table>& parsed, const std::string& path) {
  if (!parsed) return Error{parsed.error()};
  TomlErrors errors{path, {}, nullptr};
  TomlFields top(*parsed, "", errors);
  BridgeConfig c;
  c.source = path;
  section(top, "behaved", [&](TomlFields& f) { read_behaved(f, c); });
  section(top, "broker", [&](TomlFields& f) { read_broker(f, c.broker); });
  section(top, "topics", [&](TomlFields& f) { read_topics(f, c); });
  section(top, "home_assistant", [&](TomlFields& f) { read_home_assistant(f, c); });
  top.reject_unknown_keys();
  if (!errors.ok()) return Error{errors.first};
  if (c.robot.empty()) c.robot = hostname_robot();
  if (c.broker.client_id.empty()) c.broker.client_id = "behave-mqtt-" + c.robot;
  if (c.device_name.empty()) c.device_name = "Create 2 " + c.robot;
  if (!c.broker.password_file.empty()) {
    std::ifstream in(c.broker.password_file);
    if (!in || !std::getline(in, c.broker.password))
      return Error{path + ": broker.password_file: cannot read " + c.broker.password_file};
  }
  return c;
}

}  // namespace

bool valid_robot_name(std::string_view name) {
  return !name.empty() && name.size() <= 64 &&
         name.find_first_not_of(
             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
             "0123456789_-") == std::string_view::npos;
}

bool valid_topic_prefix(std::string_view prefix) {
  if (prefix.empty() || prefix.front() == '/' || prefix.back() == '/') return false;
  if (prefix.find_first_of("+#") != std::string_view::npos) return false;
  if (prefix.find("//") != std::string_view::npos) return false;
  return prefix.find('\0') == std::string_view::npos;
}

Result<BridgeConfig> load_bridge_config(const std::string& path) {
  return config_from(parse_toml_file(path), path);
}

Result<BridgeConfig> parse_bridge_config(std::string_view text, const std::string& source) {
  return config_from(parse_toml_text(text, source), source);
}

}  // namespace behave::mqtt
