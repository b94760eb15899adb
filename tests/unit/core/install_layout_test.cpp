// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/install_layout.hpp"

#include <gtest/gtest.h>

namespace {

using behave::core::install_layout;
using behave::core::LayoutRules;

const LayoutRules rules{"/home/me/behave/build", "lib/behave/plugins"};

TEST(InstallLayout, InTheBuildTreeThePluginsAreTheBuildsOwn) {
  const auto layout = install_layout("/home/me/behave/build/daemon/behaved", rules);
  EXPECT_EQ(layout.plugin_path, "/home/me/behave/build/plugins");
  EXPECT_EQ(layout.config_file, "/etc/behaved/behaved.toml");
}

// The administrator's and the local plugins come before the package's, which owns only its
// own directory.
TEST(InstallLayout, TheUsrPrefixKeepsItsConfigInEtcAndSearchesLocalPluginsFirst) {
  const auto layout = install_layout("/usr/bin/behaved", rules);
  EXPECT_EQ(layout.plugin_path,
            "/etc/behaved/plugins.d:/usr/local/lib/behave/plugins:/usr/lib/behave/plugins");
  EXPECT_EQ(layout.config_file, "/etc/behaved/behaved.toml");
}

TEST(InstallLayout, AnyOtherPrefixHasItsOwnEtc) {
  const auto layout = install_layout("/opt/behave/bin/behaved", rules);
  EXPECT_EQ(layout.plugin_path, "/opt/behave/etc/behaved/plugins.d:/opt/behave/lib/behave/plugins");
  EXPECT_EQ(layout.config_file, "/opt/behave/etc/behaved/behaved.toml");
}

TEST(InstallLayout, AnInstallInsideTheBuildTreeIsStillAnInstall) {
  const auto layout = install_layout("/home/me/behave/build/install-test/bin/behaved", rules);
  EXPECT_EQ(layout.plugin_path,
            "/home/me/behave/build/install-test/etc/behaved/plugins.d:"
            "/home/me/behave/build/install-test/lib/behave/plugins");
}

}  // namespace
