#pragma once
// Loads behaviour plugins (.so) through dlopen and checks their ABI version.
#include <memory>
#include <string>

#include "behave/plugin.hpp"
#include "behave/result.hpp"

namespace behave::core {

// One behaviour instance and the library that holds its code; the instance is destroyed
// before the library is closed.
class LoadedPlugin {
 public:
  LoadedPlugin(std::shared_ptr<void> library, const PluginDescriptor* descriptor);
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

// `plugin` is a name (found as <plugin_dir>/<name>.so) or a path containing '/'.
std::string resolve_plugin_path(const std::string& plugin, const std::string& plugin_dir);

Result<LoadedPlugin> load_plugin(const std::string& plugin, const std::string& plugin_dir);

}  // namespace behave::core
