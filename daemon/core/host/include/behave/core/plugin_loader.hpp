#pragma once
// Loads behaviour plugins (.so) through dlopen and checks their ABI version.
#include <memory>
#include <optional>
#include <string>

#include "behave/core/loaded_plugin.hpp"
#include "behave/plugin.hpp"
#include "behave/result.hpp"

namespace behave::core {

// `plugin` is a name (found as <plugin_dir>/<name>.so) or a path containing '/'.
std::string resolve_plugin_path(const std::string& plugin, const std::string& plugin_dir);

// The file's identity now; nullopt if it cannot be read.
std::optional<FileIdentity> file_identity(const std::string& path);

Result<LoadedPlugin> load_plugin(const std::string& plugin, const std::string& plugin_dir);

}  // namespace behave::core
