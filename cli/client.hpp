// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// behavectl's connection to the daemon: one Unix stream socket, newline-delimited JSON.
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace behave::cli {

class Client {
 public:
  ~Client();
  // Connects and reads the VERSION greeting; the error says what failed.
  // `defaulted`: the path is behavectl's default (for the error's advice).
  std::optional<std::string> connect(const std::string& path, bool defaulted = false);
  bool send(const nlohmann::json& request);
  // The next message, or nullopt on timeout, EOF or a malformed line (see error()).
  std::optional<nlohmann::json> receive(std::chrono::milliseconds timeout);
  const nlohmann::json& version() const { return version_; }
  const std::string& error() const { return error_; }

 private:
  int fd_ = -1;
  std::string buffer_;
  nlohmann::json version_;
  std::string error_;
};

}  // namespace behave::cli
