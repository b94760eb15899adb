// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// behave-mqtt's loop: behaved's socket on one side, the broker on the other, one thread,
// one poll. Either side may be down; each is retried with a doubling wait, and neither
// waits for the other. A broker that is down changes nothing for behaved: the bridge is
// one more client of its socket, watching at a few hertz.
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "behave/mqtt/bridge_config.hpp"
#include "behave/mqtt/messages.hpp"
#include "behaved_link.hpp"
#include "broker.hpp"

namespace behave::mqtt {

class Bridge {
 public:
  Bridge(BridgeConfig config, std::string version);
  // Runs until `stop_fd` (a signalfd) is readable; returns the exit status.
  int run(int stop_fd);

 private:
  using Clock = std::chrono::steady_clock;
  struct Pending {
    std::string id, command;
    bool returning = false;
    Clock::time_point asked;
  };
  // A doubling wait between attempts, from `min_s` to `max_s`.
  struct Backoff {
    double min_s, max_s, now_s;
    Clock::time_point next{};
    void failed(Clock::time_point now);
    void succeeded() { now_s = min_s; }
  };

  void try_behaved(Clock::time_point now);
  void try_broker(Clock::time_point now);
  void behaved_lost(const std::string& why, Clock::time_point now);
  void broker_lost(const std::string& why, Clock::time_point now);
  void on_broker_up();
  void on_behaved_message(const nlohmann::json& message);
  void on_status(const nlohmann::json& status);
  void on_command(const std::string& payload);
  void expire_pending(Clock::time_point now);
  void publish_availability();
  void publish_state();
  void log(const std::string& line);

  BridgeConfig config_;
  std::string version_;
  std::string socket_path_;
  Topics topics_;
  BehavedLink behaved_;
  Broker broker_;
  bool broker_up_ = false;  // CONNACK accepted
  std::string refused_;     // the broker's reason, when it refused us
  Backoff behaved_backoff_, broker_backoff_;
  std::string behaved_error_, broker_error_;  // the last logged, to log changes only
  nlohmann::json status_;
  bool returning_ = false;
  std::map<std::string, std::string> published_;  // retained topic -> payload sent
  std::string availability_sent_;
  std::map<std::uint64_t, Pending> pending_;
  std::uint64_t next_request_ = 1;
};

}  // namespace behave::mqtt
