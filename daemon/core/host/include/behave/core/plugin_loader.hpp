// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Loads behaviour plugins (.so) through dlopen and checks their ABI version.
#include <memory>
#include <optional>
#include <string>

#include "behave/core/loaded_plugin.hpp"
#include "behave/plugin.hpp"
#include "behave/result.hpp"

namespace behave::core {

// `plugin` is a name, found as <dir>/<name>.so in the first directory of `plugin_path` (one
// directory, or several separated by ':') that has it, or a path containing '/'. When no
// directory has it: every place looked, separated by ", ".
std::string resolve_plugin_path(const std::string& plugin, const std::string& plugin_path);

// The file's identity now; nullopt if it cannot be read.
std::optional<FileIdentity> file_identity(const std::string& path);

Result<LoadedPlugin> load_plugin(const std::string& plugin, const std::string& plugin_path);

}  // namespace behave::core
