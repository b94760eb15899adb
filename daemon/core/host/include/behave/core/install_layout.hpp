// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Where behave's files are, found from where a behave binary is: in the build tree the
// plugins are built beside it, in an install they are under its prefix (<prefix>/bin/x).
// Relocatable, so a .deb, /usr/local and a scratch prefix in the tests all work.
#include <filesystem>

namespace behave::core {

struct InstallLayout {
  // Where plugins are found by name, a ':'-separated search path, first match wins: the
  // administrator's <etc>/behaved/plugins.d, then (for the /usr prefix) /usr/local/lib/
  // behave/plugins, then the install's own. In the build tree, the built plugins only.
  std::string plugin_path;
  std::filesystem::path config_file;  // behaved's default --config
};

struct LayoutRules {
  std::filesystem::path build_root;     // CMAKE_BINARY_DIR; binaries are one level below
  std::filesystem::path plugin_subdir;  // under the prefix, e.g. lib/behave/plugins
};

// exe: the binary's canonical path.
InstallLayout install_layout(const std::filesystem::path& exe, const LayoutRules& rules);

// The layout of the running binary (/proc/self/exe), with this build's rules.
InstallLayout this_install_layout();

}  // namespace behave::core
