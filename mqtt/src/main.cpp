// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behave-mqtt: behaved's state on an MQTT broker, with Home Assistant discovery, and
// commands from the broker to behaved (docs/mqtt.md).
#include <signal.h>
#include <sys/signalfd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "behave/mqtt/bridge_config.hpp"
#include "behave/mqtt/messages.hpp"
#include "bridge.hpp"

namespace {

constexpr const char* default_config = "/etc/behaved/behave-mqtt.toml";

int stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigprocmask(SIG_BLOCK, &set, nullptr);
  signal(SIGPIPE, SIG_IGN);
  return signalfd(-1, &set, SFD_CLOEXEC);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"behave-mqtt: behaved's state and commands on an MQTT broker"};
  std::string config_path = default_config;
  bool check = false, print_discovery = false;
  app.add_option("-c,--config", config_path, "the bridge's TOML config")->capture_default_str();
  app.add_flag("--check-config", check, "check the config and exit (0: good)");
  app.add_flag("--print-discovery", print_discovery,
               "print the Home Assistant discovery messages (topic, then payload) and exit");
  app.set_version_flag("--version", std::string("behave-mqtt ") + BEHAVE_VERSION);
  CLI11_PARSE(app, argc, argv);

  auto config = behave::mqtt::load_bridge_config(config_path);
  if (!config) {
    std::cerr << "behave-mqtt: " << config.error() << "\n";
    return 78;  // EX_CONFIG: systemd does not restart it into the same error
  }
  if (check) {
    std::cout << config_path << ": ok\n";
    return 0;
  }
  if (print_discovery) {
    const behave::mqtt::Topics topics(config->prefix, config->robot);
    for (const auto& p : behave::mqtt::discovery_publications(*config, topics, BEHAVE_VERSION))
      std::cout << p.topic << "\n" << p.payload << "\n";
    return 0;
  }
  const int stop_fd = stop_signals();
  try {
    behave::mqtt::Bridge bridge(std::move(*config), BEHAVE_VERSION);
    return bridge.run(stop_fd);
  } catch (const std::exception& e) {
    std::cerr << "behave-mqtt: " << e.what() << "\n";
    return 1;
  }
}
