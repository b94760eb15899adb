#include "behave/core/install_layout.hpp"

#include <gtest/gtest.h>

namespace {

using behave::core::install_layout;
using behave::core::LayoutRules;

const LayoutRules rules{"/home/me/behave/build", "lib/behave/plugins"};

TEST(InstallLayout, InTheBuildTreeThePluginsAreTheBuildsOwn) {
  const auto layout = install_layout("/home/me/behave/build/daemon/behaved", rules);
  EXPECT_EQ(layout.plugin_dir, "/home/me/behave/build/plugins");
  EXPECT_EQ(layout.config_file, "/etc/behaved/behaved.toml");
}

TEST(InstallLayout, TheUsrPrefixKeepsItsConfigInEtc) {
  const auto layout = install_layout("/usr/bin/behaved", rules);
  EXPECT_EQ(layout.plugin_dir, "/usr/lib/behave/plugins");
  EXPECT_EQ(layout.config_file, "/etc/behaved/behaved.toml");
}

TEST(InstallLayout, AnyOtherPrefixHasItsOwnEtc) {
  const auto layout = install_layout("/opt/behave/bin/behaved", rules);
  EXPECT_EQ(layout.plugin_dir, "/opt/behave/lib/behave/plugins");
  EXPECT_EQ(layout.config_file, "/opt/behave/etc/behaved/behaved.toml");
}

TEST(InstallLayout, AnInstallInsideTheBuildTreeIsStillAnInstall) {
  const auto layout = install_layout("/home/me/behave/build/install-test/bin/behaved", rules);
  EXPECT_EQ(layout.plugin_dir, "/home/me/behave/build/install-test/lib/behave/plugins");
}

}  // namespace
