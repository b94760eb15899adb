#pragma once
// A loaded behaviour: the instance and the library its code lives in, which the tick's guard
// holds. Loading (dlopen) is the plugin host's job (plugin_loader.hpp).
#include <memory>
#include <string>

#include "behave/plugin.hpp"

namespace behave::core {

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

 private:
  std::shared_ptr<void> library_;  // declared first: closed after the instance is gone
  const PluginDescriptor* descriptor_;
  std::unique_ptr<Behaviour, void (*)(Behaviour*)> instance_;
  std::string path_;
};

}  // namespace behave::core
