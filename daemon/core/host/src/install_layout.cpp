// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/install_layout.hpp"

namespace behave::core {

namespace fs = std::filesystem;

InstallLayout install_layout(const fs::path& exe, const LayoutRules& rules) {
  // build/daemon/behaved, build/sim/behave-sim: the plugins are in build/plugins.
  if (exe.parent_path().parent_path() == rules.build_root)
    return {(rules.build_root / "plugins").string(), "/etc/behaved/behaved.toml"};
  const auto prefix = exe.parent_path().parent_path();
  // GNUInstallDirs: the /usr prefix keeps its configuration in /etc, any other in <prefix>/etc.
  const bool system = prefix == "/usr";
  const auto etc = system ? fs::path("/etc") : prefix / "etc";
  std::string path = (etc / "behaved/plugins.d").string() + ":";
  if (system) path += (fs::path("/usr/local") / rules.plugin_subdir).string() + ":";
  path += (prefix / rules.plugin_subdir).string();
  return {path, etc / "behaved/behaved.toml"};
}

InstallLayout this_install_layout() {
  const LayoutRules rules{BEHAVE_BUILD_ROOT, BEHAVE_PLUGIN_SUBDIR};
  std::error_code ec;
  const auto exe = fs::canonical("/proc/self/exe", ec);
  return install_layout(ec ? fs::path("/usr/bin/behave") : exe, rules);
}

}  // namespace behave::core
