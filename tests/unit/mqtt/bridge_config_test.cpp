// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behave-mqtt's config: checked as behaved's is, every error at file:line:column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "behave/mqtt/bridge_config.hpp"

namespace behave::mqtt {
namespace {

using ::testing::HasSubstr;

std::string error_of(std::string_view text) {
  const auto c = parse_bridge_config(text, "bridge.toml");
  EXPECT_FALSE(c) << text;
  return c ? "" : c.error();
}

TEST(BridgeConfig, AnEmptyFileIsEveryDefault) {
  const auto c = parse_bridge_config("", "bridge.toml");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->broker.host, "localhost");
  EXPECT_EQ(c->broker.port, 1883);
  EXPECT_EQ(c->prefix, "behave");
  EXPECT_TRUE(valid_robot_name(c->robot));  // the hostname, made a valid name
  EXPECT_EQ(c->broker.client_id, "behave-mqtt-" + c->robot);
  EXPECT_EQ(c->device_name, "Create 2 " + c->robot);
  EXPECT_TRUE(c->discovery);
}

TEST(BridgeConfig, EveryKeyIsRead) {
  const auto c = parse_bridge_config(R"(
[behaved]
socket = "/run/behaved/behaved.sock"
rate_hz = 5
[broker]
host = "broker.lan"
port = 8883
username = "robot"
password = "secret"
tls = true
ca_file = "/etc/ssl/lab-ca.pem"
reconnect_max_s = 30
[topics]
prefix = "lab/robots"
robot = "create-7"
[home_assistant]
discovery = false
name = "Kitchen robot"
)",
                                     "bridge.toml");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->socket, "/run/behaved/behaved.sock");
  EXPECT_EQ(c->rate_hz, 5);
  EXPECT_EQ(c->broker.port, 8883);
  EXPECT_EQ(c->broker.password, "secret");
  EXPECT_TRUE(c->broker.tls);
  EXPECT_EQ(c->prefix, "lab/robots");
  EXPECT_EQ(c->robot, "create-7");
  EXPECT_EQ(c->broker.client_id, "behave-mqtt-create-7");
  EXPECT_FALSE(c->discovery);
  EXPECT_EQ(c->device_name, "Kitchen robot");
}

TEST(BridgeConfig, EveryErrorSaysWhereAndWhat) {
  EXPECT_EQ(error_of("[broker]\nport = 0\n"), "bridge.toml:2:8: broker.port: must be 1..65535");
  EXPECT_THAT(error_of("[behaved]\nrate_hz = nan\n"),
              HasSubstr("bridge.toml:2:11: behaved.rate_hz"));
  EXPECT_THAT(error_of("[broker]\nhots = \"x\"\n"), HasSubstr("bridge.toml:2:1: broker.hots"));
  EXPECT_THAT(error_of("[topics]\nrobot = \"a/b\"\n"),
              HasSubstr("bridge.toml:2:9: topics.robot: must be 1 to 64 letters"));
  EXPECT_THAT(error_of("[topics]\nprefix = \"behave/#\"\n"), HasSubstr("topics.prefix"));
  EXPECT_THAT(error_of("[broker]\npassword = \"x\"\n"),
              HasSubstr("broker.username: a password needs a username"));
  EXPECT_THAT(error_of("[broker]\nusername = \"u\"\npassword = \"x\"\npassword_file = \"/p\"\n"),
              HasSubstr("bridge.toml:4:17: broker.password_file: give password or"));
  EXPECT_THAT(error_of("[broker]\nca_file = \"/ca.pem\"\n"),
              HasSubstr("broker.ca_file: needs tls = true"));
  EXPECT_THAT(error_of("[broker]\ntls = true\ncert_file = \"/c.pem\"\n"),
              HasSubstr("cert_file and key_file go together"));
  EXPECT_THAT(error_of("[broker]\nreconnect_min_s = 10\nreconnect_max_s = 5\n"),
              HasSubstr("must be <= reconnect_max_s"));
  EXPECT_THAT(error_of("[broker\n"), HasSubstr("bridge.toml:1:"));
}

TEST(BridgeConfig, APasswordFileThatCannotBeReadIsAnError) {
  EXPECT_THAT(error_of("[broker]\nusername = \"u\"\npassword_file = \"/nonexistent/pw\"\n"),
              HasSubstr("cannot read /nonexistent/pw"));
}

TEST(BridgeConfig, RobotNamesAndPrefixesAreWhatTopicsAndIdsTake) {
  EXPECT_TRUE(valid_robot_name("create-7_b"));
  EXPECT_FALSE(valid_robot_name(""));
  EXPECT_FALSE(valid_robot_name("a+b"));
  EXPECT_FALSE(valid_robot_name(std::string(65, 'a')));
  EXPECT_TRUE(valid_topic_prefix("lab/robots"));
  EXPECT_FALSE(valid_topic_prefix("/lab"));
  EXPECT_FALSE(valid_topic_prefix("lab//robots"));
  EXPECT_FALSE(valid_topic_prefix("lab/+"));
  EXPECT_FALSE(valid_topic_prefix(""));
}

}  // namespace
}  // namespace behave::mqtt
