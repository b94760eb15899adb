// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A loaded behaviour: the instance and the library its code lives in, which the tick's guard
// holds. Loading (dlopen) is the plugin host's job (plugin_loader.hpp).
#include <cstdint>
#include <memory>
#include <string>

#include "behave/plugin.hpp"

namespace behave::core {

// Which file a plugin was loaded from, as the file system tells it apart: a rebuilt or
// replaced plugin has another identity, even at the same path.
struct FileIdentity {
  std::uint64_t device = 0;
  std::uint64_t inode = 0;
  std::int64_t size_bytes = 0;
  std::int64_t modified_ns = 0;
  bool operator==(const FileIdentity&) const = default;
};

// One behaviour instance and the library that holds its code; the instance is destroyed
// before the library is closed.
class LoadedPlugin {
 public:
  // `instance` comes from the descriptor's create() (the loader has checked it is not null).
  LoadedPlugin(std::shared_ptr<void> library, const PluginDescriptor* descriptor,
               Behaviour* instance);
  LoadedPlugin(LoadedPlugin&&) noexcept = default;
  LoadedPlugin& operator=(LoadedPlugin&&) noexcept = default;

  Behaviour& behaviour() { return *instance_; }
  const PluginDescriptor& descriptor() const { return *descriptor_; }
  const std::string& path() const { return path_; }
  void set_path(std::string path) { path_ = std::move(path); }
  const FileIdentity& identity() const { return identity_; }
  void set_identity(FileIdentity identity) { identity_ = identity; }

 private:
  std::shared_ptr<void> library_;  // declared first: closed after the instance is gone
  const PluginDescriptor* descriptor_;
  std::unique_ptr<Behaviour, void (*)(Behaviour*)> instance_;
  std::string path_;
  FileIdentity identity_;
};

}  // namespace behave::core
