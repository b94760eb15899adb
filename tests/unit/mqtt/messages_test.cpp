// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// What behave-mqtt publishes for a STATUS, and what it makes of a command.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "behave/mqtt/messages.hpp"

namespace behave::mqtt {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

json status_driving() {
  return json::parse(R"({"class":"STATUS","mode":"auto","oi_mode":"safe","link":"up",
    "on_dock":false,"charging":false,
    "battery":{"voltage_mv":16560,"current_ma":-243,"charge_mah":1888,"capacity_mah":2068,
               "temperature_c":21,"percent":91.3},
    "in_control":{"behaviour":"wall_following","action":"follow_wall"},"action":"follow_wall",
    "pose":{"x_mm":-412.5,"y_mm":1030.8,"heading_deg":87.2,"origin":"dock"}})");
}

std::map<std::string, std::string> by_topic(const std::vector<Publication>& ps) {
  std::map<std::string, std::string> out;
  for (const auto& p : ps) {
    EXPECT_TRUE(p.retain) << p.topic;
    out[p.topic] = p.payload;
  }
  return out;
}

TEST(MqttState, EveryStateTopicCarriesItsPartOfTheStatus) {
  const auto t = by_topic(state_publications(status_driving(), Topics("behave", "r1"), false));
  EXPECT_EQ(json::parse(t.at("behave/r1/state")), json::parse(R"({"state":"cleaning"})"));
  EXPECT_EQ(t.at("behave/r1/mode"), "auto");
  EXPECT_EQ(t.at("behave/r1/oi_mode"), "safe");
  EXPECT_EQ(t.at("behave/r1/link"), "up");
  EXPECT_EQ(t.at("behave/r1/charging"), "OFF");
  EXPECT_EQ(t.at("behave/r1/docked"), "OFF");
  EXPECT_EQ(t.at("behave/r1/behaviour"), "wall_following");
  EXPECT_EQ(t.at("behave/r1/action"), "follow_wall");
  EXPECT_EQ(json::parse(t.at("behave/r1/pose"))["x_mm"], -412.5);
  EXPECT_EQ(json::parse(t.at("behave/r1/battery"))["voltage_mv"], 16560);
}

TEST(MqttState, TheVacuumStateFollowsTheModeTheLinkAndTheDock) {
  auto s = status_driving();
  EXPECT_EQ(vacuum_state(s, false), "cleaning");
  EXPECT_EQ(vacuum_state(s, true), "returning");  // a dock asked for, not reached
  s["in_control"]["behaviour"] = "docking";
  EXPECT_EQ(vacuum_state(s, false), "returning");
  s["mode"] = "docked";
  s["on_dock"] = true;
  EXPECT_EQ(vacuum_state(s, false), "docked");
  s = status_driving();
  s["mode"] = "idle";
  EXPECT_EQ(vacuum_state(s, false), "idle");
  s["link"] = "down";
  EXPECT_EQ(vacuum_state(s, false), "error");
}

TEST(MqttState, AStatusWithoutABatteryOrPoseYetLeavesThemOut) {
  const json s =
      json::parse(R"({"class":"STATUS","mode":"idle","link":"opening","in_control":null})");
  const auto t = by_topic(state_publications(s, Topics("behave", "r1"), false));
  EXPECT_EQ(json::parse(t.at("behave/r1/state")), json::parse(R"({"state":"error"})"));
  EXPECT_EQ(t.at("behave/r1/behaviour"), "none");
  EXPECT_FALSE(t.contains("behave/r1/battery"));
  EXPECT_FALSE(t.contains("behave/r1/pose"));
}

TEST(MqttDiscovery, OneVacuumAndItsSensorsOnOneDevice) {
  BridgeConfig c;
  c.robot = "r1";
  c.device_name = "Create 2 r1";
  const auto ps = discovery_publications(c, Topics("behave", "r1"), "0.3.0");
  ASSERT_EQ(ps.size(), 4U);
  EXPECT_EQ(ps[0].topic, "homeassistant/vacuum/behave_r1/vacuum/config");
  const auto vacuum = json::parse(ps[0].payload);
  EXPECT_EQ(vacuum["schema"], "state");
  EXPECT_EQ(vacuum["state_topic"], "behave/r1/state");
  EXPECT_EQ(vacuum["command_topic"], "behave/r1/command");
  EXPECT_EQ(vacuum["availability_topic"], "behave/r1/availability");
  std::set<std::string> unique;
  for (const auto& p : ps) {
    const auto j = json::parse(p.payload);
    EXPECT_TRUE(p.retain);
    EXPECT_EQ(j["device"]["identifiers"][0], "behave_r1") << p.topic;
    EXPECT_TRUE(unique.insert(j["unique_id"].get<std::string>()).second) << p.topic;
  }
  EXPECT_EQ(json::parse(ps[1].payload)["device_class"], "battery");
  EXPECT_EQ(ps[2].topic, "homeassistant/binary_sensor/behave_r1/charging/config");
}

TEST(MqttCommand, HomeAssistantsWordsBecomeModes) {
  const auto mode_of = [](std::string_view word) {
    return std::get<Command>(parse_command(word)).request["mode"].get<std::string>();
  };
  EXPECT_EQ(mode_of("start"), "auto");
  EXPECT_EQ(mode_of("stop"), "idle");
  EXPECT_EQ(mode_of("pause"), "idle");
  EXPECT_EQ(mode_of("return_to_base\n"), "dock");
  EXPECT_TRUE(std::get<Command>(parse_command("return_to_base")).returning);
  // locate plays the robot's chirp, as Home Assistant's locate asks.
  EXPECT_EQ(std::get<Command>(parse_command("locate")).request, json({{"class", "locate"}}));
  EXPECT_EQ(std::get<Command>(parse_command(R"({"id":"l","command":"locate"})")).request,
            json({{"class", "locate"}}));
  EXPECT_THAT(std::get<CommandError>(parse_command("fly")).message,
              HasSubstr("unknown command 'fly'"));
}

TEST(MqttCommand, AJsonCommandKeepsItsId) {
  const auto c =
      std::get<Command>(parse_command(R"({"id":"k1","command":"mode","mode":"manual"})"));
  EXPECT_EQ(c.id, "k1");
  EXPECT_EQ(c.request, json::parse(R"({"class":"mode","mode":"manual"})"));
  const auto off = std::get<Command>(
      parse_command(R"({"id":"k2","command":"disable","name":"wall_following"})"));
  EXPECT_EQ(off.request, json::parse(R"({"class":"disable","name":"wall_following"})"));
  const auto home = std::get<Command>(parse_command(R"({"id":"k3","command":"dock"})"));
  EXPECT_EQ(home.id, "k3");
  EXPECT_TRUE(home.returning);
}

TEST(MqttCommand, AMalformedCommandIsRefusedWithItsIdWhenItHasOne) {
  const auto error = [](std::string_view payload) {
    return std::get<CommandError>(parse_command(payload));
  };
  EXPECT_EQ(error(R"({"id":"k4","command":"mode"})").id, "k4");
  EXPECT_THAT(error(R"({"id":"k4","command":"mode"})").message, HasSubstr("needs \"mode\""));
  EXPECT_THAT(error(R"({"id":"k5","command":"launch"})").message,
              HasSubstr("unknown command 'launch'"));
  EXPECT_THAT(error(R"({"id":5,"command":"stop"})").message, HasSubstr("\"id\" must be a string"));
  EXPECT_THAT(error("{not json").message, HasSubstr("a word or a JSON object"));
  EXPECT_THAT(error(R"({"id":"k6"})").message, HasSubstr("needs a \"command\""));
}

TEST(MqttCommand, ResultsCarryTheIdAndWhatBehavedSaid) {
  EXPECT_EQ(json::parse(command_result(
                "k1", "mode",
                json::parse(R"({"class":"OK","request":"mode","mode":"auto","id":"mqtt-3"})"))),
            json::parse(R"({"id":"k1","command":"mode","ok":true,"mode":"auto"})"));
  EXPECT_EQ(
      json::parse(command_result(
          "", "start", json::parse(R"({"class":"ERROR","message":"mode: the robot is docked"})"))),
      json::parse(
          R"({"id":null,"command":"start","ok":false,"error":"mode: the robot is docked"})"));
  EXPECT_EQ(json::parse(command_refusal("k9", "stop", "behaved is not connected"))["error"],
            "behaved is not connected");
}

}  // namespace
}  // namespace behave::mqtt
