// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The MQTT side of behave-mqtt: one libmosquitto client driven by the bridge's own poll
// loop (no library thread), so every callback runs on the bridge's thread.
#include <mosquitto.h>

#include <functional>
#include <optional>
#include <string>

#include "behave/mqtt/bridge_config.hpp"

namespace behave::mqtt {

class Broker {
 public:
  struct Handlers {
    std::function<void()> connected;
    std::function<void(std::string why)> refused;  // CONNACK not accepted
    std::function<void(std::string topic, std::string payload)> message;
  };
  // `will_topic` gets "offline" (retained) from the broker if the bridge vanishes.
  Broker(const BrokerConfig& config, std::string will_topic, Handlers handlers);
  ~Broker();
  Broker(const Broker&) = delete;
  Broker& operator=(const Broker&) = delete;

  // Opens the TCP (or TLS) connection and sends CONNECT; the answer comes to a handler.
  std::optional<std::string> connect();
  void disconnect();
  bool open() const { return open_; }  // a connection, CONNACK or not
  int fd() const;
  bool wants_write() const;
  // Each false when the connection broke (why in error()).
  bool on_readable();
  bool on_writable();
  bool keep_alive();
  void publish(const std::string& topic, const std::string& payload, bool retain, int qos = 1);
  void subscribe(const std::string& topic);
  const std::string& error() const { return error_; }
  std::string where() const;

 private:
  bool check(int rc, const char* doing);

  BrokerConfig config_;
  Handlers handlers_;
  mosquitto* client_ = nullptr;
  bool open_ = false;
  std::string error_;
};

}  // namespace behave::mqtt
