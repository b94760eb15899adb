// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behave-mqtt against a real mosquitto started here, and the real behaved on the simulator's
// pty: the retained state, commands and their results, the broker going away and coming
// back, bad credentials, and the last will.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/api_client.hpp"
#include "support/daemon_rig.hpp"
#include "support/mqtt_rig.hpp"

namespace behave {
namespace {

using nlohmann::json;
using test::Broker;
using test::DaemonRig;
using test::Process;
using test::Subscriber;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

// behaved (the scripted drive behaviour, idle at start) on the simulator, a broker, and
// behave-mqtt between them as robot "r1".
struct Rig {
  explicit Rig(const std::string& broker_user = "", const std::string& broker_password = "")
      : daemon(test::shipped_world("seed-arena")),
        broker(daemon.dir(), broker_user, broker_password) {
    daemon.start_daemon(daemon.write_config(test::scripted_behaviour("drive", 100, 100),
                                            "behaved.toml", "start_mode = \"idle\"\n"));
    up = broker.up() && test::wait_for_path(daemon.socket_path(), true, 10s);
  }
  std::string bridge_config(const std::string& broker_extra = "",
                            const std::string& host = "127.0.0.1") {
    const auto path = daemon.dir() + "/behave-mqtt.toml";
    std::ofstream(path) << "[behaved]\nsocket = \"" << daemon.socket_path() << "\"\nrate_hz = 10\n"
                        << "[broker]\nhost = \"" << host << "\"\nport = " << broker.port()
                        << "\nreconnect_min_s = 0.2\nreconnect_max_s = 0.5\n"
                        << broker_extra << "[topics]\nrobot = \"r1\"\n";
    return path;
  }
  void start_bridge(const std::string& broker_extra = "", const std::string& host = "127.0.0.1") {
    bridge = std::make_unique<Process>(
        std::vector<std::string>{BEHAVE_MQTT_BIN, "--config", bridge_config(broker_extra, host)});
  }
  DaemonRig daemon;
  Broker broker;
  std::unique_ptr<Process> bridge;
  bool up = false;
};

// A result's id; a command without one (Home Assistant's plain words) has a null id.
std::string id_of(const std::string& payload) {
  const auto id = json::parse(payload)["id"];
  return id.is_string() ? id.get<std::string>() : "";
}

json stats_of(const std::string& socket) {
  test::ApiClient api(socket);
  api.receive();  // VERSION
  api.send({{"class", "stats"}});
  const auto reply = api.receive();
  return reply ? *reply : json();
}

TEST(MqttBridge, PublishesTheDaemonsStateRetainedWithItsDiscovery) {
  Rig rig;
  ASSERT_TRUE(rig.up);
  rig.start_bridge();
  ASSERT_TRUE(rig.bridge->wait_for_stderr("connected to the broker", 15s))
      << rig.bridge->stderr_text();
  ASSERT_TRUE(rig.bridge->wait_for_stderr("watching behaved", 15s)) << rig.bridge->stderr_text();
  // Once the state is out, a client that comes later gets it from the broker, retained (the
  // broker clears the flag on what it forwards to a subscription that was already there).
  Subscriber early(rig.broker.port(), "behave/r1/pose");
  ASSERT_TRUE(early.wait_for("behave/r1/pose", [](const auto&) { return true; }));
  Subscriber late(rig.broker.port(), "#");
  ASSERT_TRUE(late.connected());
  const auto online = late.wait_for("behave/r1/availability", "online");
  ASSERT_TRUE(online);
  EXPECT_TRUE(online->retained);
  const auto state = late.wait_for("behave/r1/state", [](const auto& m) { return m.retained; });
  ASSERT_TRUE(state);
  const auto s = json::parse(state->payload);
  EXPECT_EQ(s["state"], "idle");
  EXPECT_FALSE(s.contains("battery_level"));  // the battery sensor carries it
  const auto battery = late.wait_for("behave/r1/battery", [](const auto&) { return true; });
  ASSERT_TRUE(battery);
  EXPECT_GT(json::parse(battery->payload)["percent"].get<double>(), 0);
  EXPECT_TRUE(late.wait_for("behave/r1/mode", "idle"));
  EXPECT_TRUE(late.wait_for("behave/r1/link", "up"));
  EXPECT_TRUE(late.wait_for("behave/r1/behaviour", "none"));
  EXPECT_TRUE(late.wait_for("behave/r1/charging", "OFF"));
  const auto pose = late.wait_for("behave/r1/pose", [](const auto&) { return true; });
  ASSERT_TRUE(pose);
  EXPECT_EQ(json::parse(pose->payload)["origin"], "start");
  // The daemon's own STATUS says the same.
  test::ApiClient api(rig.daemon.socket_path());
  api.receive();
  api.send({{"class", "status"}});
  const auto status = api.receive();
  ASSERT_TRUE(status);
  EXPECT_EQ((*status)["mode"], "idle");
  EXPECT_TRUE(late.wait_for("behave/r1/oi_mode", (*status)["oi_mode"].get<std::string>()));
  const auto vacuum = late.wait_for("homeassistant/vacuum/behave_r1/vacuum/config",
                                    [](const auto& m) { return m.retained; });
  ASSERT_TRUE(vacuum);
  EXPECT_EQ(json::parse(vacuum->payload)["command_topic"], "behave/r1/command");
  EXPECT_TRUE(late.wait_for("homeassistant/sensor/behave_r1/battery/config",
                            [](const auto& m) { return m.retained; }));
}

TEST(MqttBridge, ACommandAndARefusalEachComeBackWithTheirId) {
  Rig rig;
  ASSERT_TRUE(rig.up);
  rig.start_bridge();
  Subscriber client(rig.broker.port(), "behave/r1/#");
  ASSERT_TRUE(client.connected());
  ASSERT_TRUE(client.wait_for("behave/r1/availability", "online"));
  ASSERT_TRUE(client.wait_for("behave/r1/mode", "idle"));
  client.publish("behave/r1/command", R"({"id":"c-1","command":"mode","mode":"auto"})");
  const auto done =
      client.wait_for("behave/r1/result", [](const auto& m) { return id_of(m.payload) == "c-1"; });
  ASSERT_TRUE(done);
  const auto result = json::parse(done->payload);
  EXPECT_TRUE(result["ok"].get<bool>()) << done->payload;
  EXPECT_EQ(result["mode"], "auto");
  EXPECT_FALSE(done->retained);
  // The robot drives, and the state says so.
  EXPECT_TRUE(
      rig.daemon.wait_for([](const test::Rx& rx) { return rx.op == 145 && rx.data[1] == 100; }));
  EXPECT_TRUE(client.wait_for("behave/r1/mode", "auto"));
  EXPECT_TRUE(client.wait_for("behave/r1/behaviour", "drive"));
  EXPECT_TRUE(client.wait_for("behave/r1/state", [](const auto& m) {
    return json::parse(m.payload)["state"] == "cleaning";
  }));
  // behaved refuses this one; the refusal carries the id and behaved's reason.
  client.publish("behave/r1/command", R"({"id":"c-2","command":"disable","name":"ghost"})");
  const auto refused =
      client.wait_for("behave/r1/result", [](const auto& m) { return id_of(m.payload) == "c-2"; });
  ASSERT_TRUE(refused);
  EXPECT_FALSE(json::parse(refused->payload)["ok"].get<bool>());
  EXPECT_THAT(json::parse(refused->payload)["error"].get<std::string>(),
              HasSubstr("no behaviour 'ghost'"));
  // The bridge refuses this one itself.
  client.publish("behave/r1/command", R"({"id":"c-3","command":"mode"})");
  const auto malformed =
      client.wait_for("behave/r1/result", [](const auto& m) { return id_of(m.payload) == "c-3"; });
  ASSERT_TRUE(malformed);
  EXPECT_THAT(json::parse(malformed->payload)["error"].get<std::string>(),
              HasSubstr("needs \"mode\""));
  // Home Assistant's plain stop, then locate: the robot sings where it stands.
  client.publish("behave/r1/command", "stop");
  EXPECT_TRUE(client.wait_for("behave/r1/mode", "idle"));
  client.publish("behave/r1/command", R"({"id":"c-4","command":"locate"})");
  const auto located =
      client.wait_for("behave/r1/result", [](const auto& m) { return id_of(m.payload) == "c-4"; });
  ASSERT_TRUE(located);
  EXPECT_TRUE(json::parse(located->payload)["ok"].get<bool>()) << located->payload;
  EXPECT_TRUE(rig.daemon.wait_for([](const test::Rx& rx) { return rx.op == 141; }));
}

TEST(MqttBridge, ABrokerKilledAndRestartedIsRejoinedAndBehavedMissesNoTickForIt) {
  Rig rig;
  ASSERT_TRUE(rig.up);
  rig.start_bridge();
  ASSERT_TRUE(rig.bridge->wait_for_stderr("connected to the broker", 15s))
      << rig.bridge->stderr_text();
  const auto window = [&](auto during) {
    const auto before = stats_of(rig.daemon.socket_path());
    during();
    const auto after = stats_of(rig.daemon.socket_path());
    const auto count = [](const json& stats, const char* key) {
      return stats["loop"][key].get<long>();
    };
    return std::pair{count(after, "missed_cycles") - count(before, "missed_cycles"),
                     count(after, "ticks") - count(before, "ticks")};
  };
  // The same stretch with the broker up, then down and brought back.
  const auto [missed_up, ticks_up] = window([&] {
    Subscriber watch(rig.broker.port(), "behave/r1/availability");
    EXPECT_TRUE(watch.wait_for("behave/r1/availability", "online"));
  });
  const auto [missed_outage, ticks_outage] = window([&] {
    rig.broker.kill();
    ASSERT_TRUE(rig.bridge->wait_for_stderr("lost the broker", 15s)) << rig.bridge->stderr_text();
    ASSERT_TRUE(rig.broker.start());
    Subscriber again(rig.broker.port(), "behave/r1/#");
    // A fresh broker keeps nothing: what it holds now the bridge published again.
    EXPECT_TRUE(again.wait_for("behave/r1/availability", "online"));
    EXPECT_TRUE(again.wait_for("behave/r1/mode", "idle"));
  });
  EXPECT_GT(ticks_outage, 0);
  EXPECT_LE(missed_outage, missed_up + 2)
      << "over " << ticks_outage << " ticks, against " << ticks_up;
  EXPECT_EQ(rig.daemon.daemon().wait_exit(0ms), std::nullopt);  // behaved ran on throughout
}

TEST(MqttBridge, ABrokerDownAtStartIsWaitedForAndOneThatNeverAnswersHoldsNothingUp) {
  Rig rig;
  ASSERT_TRUE(rig.up);
  rig.broker.kill();
  rig.start_bridge();
  EXPECT_TRUE(rig.bridge->wait_for_stderr("cannot connect to the broker at mqtt://127.0.0.1", 15s))
      << rig.bridge->stderr_text();
  ASSERT_TRUE(rig.broker.start());
  EXPECT_TRUE(rig.bridge->wait_for_stderr("connected to the broker", 15s))
      << rig.bridge->stderr_text();
  // TEST-NET-1, which a real network swallows: the connect goes on in the poll loop, so a
  // stop is still taken at once rather than after the kernel's connect timeout. (A sandbox
  // may refuse it at once instead; the stop must be prompt either way.)
  rig.bridge.reset();
  rig.start_bridge("", "192.0.2.1");
  ASSERT_TRUE(rig.bridge->wait_for_stderr("watching behaved", 15s)) << rig.bridge->stderr_text();
  rig.bridge->signal(SIGTERM);
  EXPECT_EQ(rig.bridge->wait_exit(3s), 0) << rig.bridge->stderr_text();
}

TEST(MqttBridge, OverTlsTheBrokersCertificateIsCheckedAndTheStateArrives) {
  DaemonRig daemon(test::shipped_world("seed-arena"));
  const std::string certs = daemon.dir() + "/certs";
  std::filesystem::create_directory(certs);
  ASSERT_TRUE(test::make_test_certificates(certs));
  daemon.start_daemon(daemon.write_config(test::scripted_behaviour("drive", 100, 100),
                                          "behaved.toml", "start_mode = \"idle\"\n"));
  Broker broker(daemon.dir(), "", "", certs);
  ASSERT_TRUE(broker.up());
  ASSERT_TRUE(test::wait_for_path(daemon.socket_path(), true, 10s));
  const auto bridge_with = [&](const std::string& ca) {
    const auto path = daemon.dir() + "/behave-mqtt.toml";
    std::ofstream(path) << "[behaved]\nsocket = \"" << daemon.socket_path() << "\"\n"
                        << "[broker]\nhost = \"127.0.0.1\"\nport = " << broker.tls_port()
                        << "\ntls = true\nca_file = \"" << ca
                        << "\"\nreconnect_min_s = 0.2\nreconnect_max_s = 0.5\n"
                        << "[topics]\nrobot = \"r1\"\n";
    return std::make_unique<Process>(std::vector<std::string>{BEHAVE_MQTT_BIN, "--config", path});
  };
  // A CA that did not sign the broker's certificate: refused, and the error says where to look.
  auto bridge = bridge_with(certs + "/other-ca.crt");
  EXPECT_TRUE(bridge->wait_for_stderr("check broker.ca_file", 15s)) << bridge->stderr_text();
  EXPECT_THAT(bridge->stderr_text(), HasSubstr("mqtts://127.0.0.1"));
  bridge.reset();
  // The right CA: connected over TLS, and what it publishes reaches a plain subscriber.
  bridge = bridge_with(certs + "/ca.crt");
  EXPECT_TRUE(bridge->wait_for_stderr("connected to the broker at mqtts://127.0.0.1", 15s))
      << bridge->stderr_text();
  Subscriber client(broker.port(), "behave/r1/#");
  EXPECT_TRUE(client.wait_for("behave/r1/availability", "online"));
  EXPECT_TRUE(client.wait_for("behave/r1/mode", "idle"));
}

TEST(MqttBridge, BadCredentialsSayWhatIsWrongAndTheRightOnesConnect) {
  Rig rig("robot", "right-password");
  ASSERT_TRUE(rig.up);
  rig.start_bridge("username = \"robot\"\npassword = \"wrong\"\n");
  EXPECT_TRUE(rig.bridge->wait_for_stderr(
      "refused the connection: Connection Refused: not authorised", 15s))
      << rig.bridge->stderr_text();
  EXPECT_THAT(rig.bridge->stderr_text(), HasSubstr("broker.username and broker.password"));
  rig.bridge.reset();
  std::ofstream(rig.daemon.dir() + "/password") << "right-password\n";
  rig.start_bridge("username = \"robot\"\npassword_file = \"" + rig.daemon.dir() + "/password\"\n");
  EXPECT_TRUE(rig.bridge->wait_for_stderr("connected to the broker", 15s))
      << rig.bridge->stderr_text();
}

TEST(MqttBridge, ABridgeThatVanishesIsOfflineByItsWillAndAStoppedOneSaysSoItself) {
  Rig rig;
  ASSERT_TRUE(rig.up);
  rig.start_bridge();
  Subscriber client(rig.broker.port(), "behave/r1/availability");
  ASSERT_TRUE(client.wait_for("behave/r1/availability", "online"));
  const auto mark = client.count();
  rig.bridge->signal(SIGKILL);
  // The broker sends the will once the keep-alive lapses or the socket closes.
  EXPECT_TRUE(client.wait_for("behave/r1/availability", "offline", 60s, mark));
  rig.start_bridge();
  const auto back = client.count();
  ASSERT_TRUE(client.wait_for("behave/r1/availability", "online", 15s, back));
  const auto stopping = client.count();
  rig.bridge->signal(SIGTERM);
  EXPECT_EQ(rig.bridge->wait_exit(10s), 0);
  EXPECT_TRUE(client.wait_for("behave/r1/availability", "offline", 15s, stopping));
}

TEST(MqttBridge, WithBehavedGoneTheRobotIsOfflineAndACommandIsRefusedSayingWhy) {
  Rig rig;
  ASSERT_TRUE(rig.up);
  rig.start_bridge();
  Subscriber client(rig.broker.port(), "behave/r1/#");
  ASSERT_TRUE(client.wait_for("behave/r1/availability", "online"));
  const auto mark = client.count();
  rig.daemon.daemon().signal(SIGTERM);
  ASSERT_TRUE(rig.daemon.daemon().wait_exit(10s));
  ASSERT_TRUE(client.wait_for("behave/r1/availability", "offline", 15s, mark));
  ASSERT_TRUE(rig.bridge->wait_for_stderr("lost behaved", 15s));
  ASSERT_TRUE(rig.bridge->wait_for_stderr("cannot connect to", 15s)) << rig.bridge->stderr_text();
  client.publish("behave/r1/command", R"({"id":"c-9","command":"start"})");
  const auto refused =
      client.wait_for("behave/r1/result", [](const auto& m) { return id_of(m.payload) == "c-9"; });
  ASSERT_TRUE(refused);
  EXPECT_THAT(json::parse(refused->payload)["error"].get<std::string>(),
              HasSubstr("cannot connect to"));
}

}  // namespace
}  // namespace behave
