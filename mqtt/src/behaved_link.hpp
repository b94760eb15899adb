// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// behave-mqtt's connection to behaved: the socket API as any client uses it, non-blocking
// for the bridge's poll loop. It watches STATUS at the bridge's rate and sends requests.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace behave::mqtt {

class BehavedLink {
 public:
  ~BehavedLink() { close(); }
  // Connects, reads the greeting and asks for STATUS at `rate_hz`; the error says why not.
  std::optional<std::string> open(const std::string& path, double rate_hz);
  void close();
  bool connected() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  bool wants_write() const { return !outbox_.empty(); }

  // Queues a request line; false when not connected or the queue is too long.
  bool send(const nlohmann::json& request);
  // Reads what has come and parses its whole lines; false when the daemon hung up (the
  // reason in error()).
  bool read(std::vector<nlohmann::json>& messages);
  bool flush();
  const std::string& error() const { return error_; }

 private:
  int fd_ = -1;
  std::string inbox_, outbox_;
  std::string error_;
};

}  // namespace behave::mqtt
