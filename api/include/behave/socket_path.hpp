// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Where the daemon's API socket is when the config names none: systemd's RuntimeDirectory
// (/run/behaved), else the user's runtime directory, else /tmp. behavectl looks in the same
// places in the same order.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace behave {

inline constexpr const char* system_socket_path = "/run/behaved/behaved.sock";

// For the daemon: the path to create.
inline std::string default_socket_path_to_create() {
  if (const char* runtime = std::getenv("RUNTIME_DIRECTORY"))
    return std::string(runtime) + "/behaved.sock";
  if (::access("/run/behaved", W_OK) == 0) return system_socket_path;
  if (const char* xdg = std::getenv("XDG_RUNTIME_DIR")) return std::string(xdg) + "/behaved.sock";
  return "/tmp/behaved-" + std::to_string(::getuid()) + ".sock";
}

// For clients: the first of the default places where a socket exists.
inline std::string default_socket_path_to_connect() {
  std::error_code ec;
  if (std::filesystem::exists(system_socket_path, ec)) return system_socket_path;
  if (const char* xdg = std::getenv("XDG_RUNTIME_DIR")) {
    const std::string path = std::string(xdg) + "/behaved.sock";
    if (std::filesystem::exists(path, ec)) return path;
  }
  return "/tmp/behaved-" + std::to_string(::getuid()) + ".sock";
}

}  // namespace behave
