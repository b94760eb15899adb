#include "behave/core/plugin_loader.hpp"

#include <dlfcn.h>

#include <exception>
#include <filesystem>

namespace behave::core {

std::string resolve_plugin_path(const std::string& plugin, const std::string& plugin_dir) {
  if (plugin.find('/') != std::string::npos) return plugin;
  return (std::filesystem::path(plugin_dir) / (plugin + ".so")).string();
}

Result<LoadedPlugin> load_plugin(const std::string& plugin, const std::string& plugin_dir) {
  const std::string path = resolve_plugin_path(plugin, plugin_dir);
  if (!std::filesystem::exists(path)) {
    return Error{"plugin '" + plugin + "': no such file " + path};
  }
  // (A static initialiser that throws ends the process from inside dlopen: preflight_plugin
  // finds that in a child first.)
  void* raw = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!raw) return Error{"plugin '" + plugin + "': cannot load " + path + ": " + ::dlerror()};
  std::shared_ptr<void> library(raw, [](void* handle) { ::dlclose(handle); });
  using Entry = const PluginDescriptor* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(raw, plugin_entry_symbol));
  if (!entry) {
    return Error{"plugin '" + plugin + "': " + path + " exports no " + plugin_entry_symbol +
                 "() (is it a behave plugin? see BEHAVE_PLUGIN)"};
  }
  const PluginDescriptor* descriptor = entry();
  if (!descriptor) return Error{"plugin '" + plugin + "': its descriptor is null"};
  if (descriptor->abi_version != sdk_abi_version) {
    return Error{"plugin '" + plugin + "': " + path + " was built for behave SDK ABI " +
                 std::to_string(descriptor->abi_version) + ", this daemon has ABI " +
                 std::to_string(sdk_abi_version) + "; rebuild the plugin against this SDK"};
  }
  if (!descriptor->create || !descriptor->destroy)
    return Error{"plugin '" + plugin + "': " + path + ": its descriptor has no create/destroy"};
  Behaviour* instance = nullptr;
  try {
    instance = descriptor->create();
  } catch (const std::exception& e) {
    return Error{"plugin '" + plugin + "': " + path + ": create() threw: " + e.what()};
  } catch (...) {
    return Error{"plugin '" + plugin + "': " + path + ": create() threw a non-exception"};
  }
  if (!instance) return Error{"plugin '" + plugin + "': " + path + ": create() returned null"};
  LoadedPlugin loaded(std::move(library), descriptor, instance);
  loaded.set_path(path);
  return loaded;
}

}  // namespace behave::core
