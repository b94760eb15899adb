// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A reload, prepared off both hot threads. First the new config is checked by a fresh
// `behaved --check-config` process (each plugin loaded and configured there first, so a
// plugin that crashes, exits or never returns in its static initialisers or configure takes
// that process down, not this one); then the set is loaded and configured on a worker
// thread. A slow configure never delays a command to the robot. The result is handed back
// on the I/O thread.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "behave/core/config.hpp"
#include "behave/core/guarded_behaviour.hpp"
#include "behave/io/asio.hpp"
#include "behave/io/thread.hpp"

namespace behave::io {

struct ReloadSettings {
  std::string config_path;
  std::string default_plugin_dir;   // where plugins are when the config names no dir
  std::string plugin_dir_override;  // --plugin-dir, which outranks the config's
  std::string check_program = "/proc/self/exe";
  std::chrono::milliseconds check_timeout{std::chrono::seconds(30)};
};

struct PreparedReload {
  std::string error;  // empty: `config` and `behaviours` are ready
  std::optional<core::Config> config;
  std::vector<core::GuardedBehaviour> behaviours;
};

class ReloadWorker {
 public:
  ReloadWorker(asio::io_context& io, ReloadSettings settings);
  ~ReloadWorker();

  bool busy() const { return busy_.load(); }
  // Starts preparing; `done` runs on the I/O thread. False if one is already under way.
  bool start(std::function<void(PreparedReload)> done);

 private:
  PreparedReload prepare() const;

  asio::io_context& io_;
  ReloadSettings settings_;
  Thread thread_;
  std::atomic<bool> busy_{false};
};

// Runs `program --check-config FILE [--plugin-dir DIR]`; its last error line if it fails.
Status run_config_check(const ReloadSettings& settings);

}  // namespace behave::io
