// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The socket API against the real daemon, the real socket and behave-sim on a pty.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <memory>

#include "support/api_client.hpp"
#include "support/daemon_rig.hpp"

namespace behave {
namespace {

using nlohmann::json;
using test::ApiClient;
using test::DaemonRig;
using test::Rx;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

bool drives(const Rx& rx, std::vector<int> data) {
  return rx.op == 145 && rx.data == data;
}

// The daemon up on its socket with the scripted "drive" behaviour (100, 100).
struct ApiRig {
  explicit ApiRig(const std::string& control = "", const std::string& extra = "")
      : rig(test::shipped_world("seed-arena")) {
    config = rig.write_config(extra + test::scripted_behaviour("drive", 100, 100), "behaved.toml",
                              control);
    rig.start_daemon(config);
    up = test::wait_for_path(rig.socket_path(), true, 10s);
  }
  std::unique_ptr<ApiClient> client() {
    auto c = std::make_unique<ApiClient>(rig.socket_path());
    auto version = c->receive();
    EXPECT_TRUE(version && version->value("class", "") == "VERSION");
    return c;
  }
  // A status once the robot streams.
  json streaming_status(ApiClient& c) {
    c.send({{"class", "watch"}, {"rate_hz", 20}});
    while (auto m = c.receive_class("STATUS")) {
      if (m->value("link", "") == "up" && m->value("fresh", false) &&
          m->value("oi_mode", "") == "safe") {
        c.request({{"class", "watch"}, {"enable", false}});
        return *m;
      }
    }
    return {};
  }
  DaemonRig rig;
  std::string config;
  bool up = false;
};

TEST(Api, GreetsEveryClientWithTheProtocolVersion) {
  ApiRig api;
  ASSERT_TRUE(api.up);
  ApiClient c(api.rig.socket_path());
  const auto version = c.receive();
  ASSERT_TRUE(version);
  EXPECT_EQ((*version)["class"], "VERSION");
  EXPECT_EQ((*version)["proto_major"], 1);
  EXPECT_EQ((*version)["proto_minor"],
            2);  // 1.1: record, STATUS time, frame age, pose; 1.2: locate
  EXPECT_EQ((*version)["release"], "0.1.0");
}

TEST(Api, StatusShowsModesLinkBatteryAndTheBehaviourInControl) {
  ApiRig api;
  auto c = api.client();
  const auto s = api.streaming_status(*c);
  EXPECT_EQ(s["mode"], "auto");
  EXPECT_EQ(s["oi_mode"], "safe");
  EXPECT_EQ(s["in_control"]["behaviour"], "drive");
  EXPECT_EQ(s["behaviours"][0]["name"], "drive");
  EXPECT_TRUE(s["behaviours"][0]["enabled"]);
  EXPECT_GT(s["battery"]["voltage_mv"], 10000);
  EXPECT_TRUE(s["sensors"].contains("light_bump_signals"));
  const auto again = c->request({{"class", "status"}, {"id", "q1"}});
  ASSERT_TRUE(again);
  EXPECT_EQ((*again)["id"], "q1");
}

TEST(Api, ModeChangesAreTakenAndWatchersSeeTheEvent) {
  ApiRig api;
  auto watcher = api.client();
  api.streaming_status(*watcher);
  watcher->request({{"class", "watch"}, {"rate_hz", 5}});
  auto c = api.client();
  const auto asked = DaemonRig::mark();
  const auto idle = c->request({{"class", "mode"}, {"mode", "idle"}});
  ASSERT_TRUE(idle);
  EXPECT_EQ((*idle)["class"], "OK");
  const auto event = watcher->receive_class("EVENT");
  ASSERT_TRUE(event);
  EXPECT_EQ((*event)["event"], "mode_changed");
  EXPECT_EQ((*event)["mode"], "idle");
  // The Start that puts the robot in Passive, sent after the request, not the start-up one.
  EXPECT_TRUE(api.rig.wait_for_after(
      asked, [](const Rx& rx) { return rx.op == 128 && rx.mode == "passive"; }));
  const auto status = c->request({{"class", "status"}});
  ASSERT_TRUE(status);
  EXPECT_EQ((*status)["mode"], "idle");
  const auto undock = c->request({{"class", "mode"}, {"mode", "undock"}});
  ASSERT_TRUE(undock);
  EXPECT_EQ((*undock)["class"], "ERROR");
  EXPECT_THAT((*undock)["message"].get<std::string>(), HasSubstr("not docked"));
}

// A change is answered after the control thread applied it: the status that follows an OK
// always shows it (before, about half of these statuses still said "auto").
TEST(Api, AStatusAfterAnOkAlwaysShowsTheChangeOverAThousandAlternations) {
  ApiRig api;
  auto c = api.client();
  api.streaming_status(*c);
  int stale = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::string mode = i % 2 == 0 ? "idle" : "auto";
    const auto ok = c->request({{"class", "mode"}, {"mode", mode}, {"id", std::to_string(i)}});
    ASSERT_TRUE(ok) << i;
    ASSERT_EQ((*ok)["class"], "OK") << ok->dump();
    EXPECT_EQ((*ok)["id"], std::to_string(i));
    EXPECT_EQ((*ok)["mode"], mode);  // the reply carries the resulting state
    const auto status = c->request({{"class", "status"}});
    ASSERT_TRUE(status) << i;
    stale += (*status)["mode"] != mode;
  }
  EXPECT_EQ(stale, 0);
}

TEST(Api, PipelinedRequestsAreAnsweredInOrder) {
  ApiRig api;
  auto c = api.client();
  api.streaming_status(*c);
  std::string burst;
  for (int i = 0; i < 20; ++i) {
    const json r{{"class", i % 2 ? "status" : "mode"}, {"mode", "idle"}, {"id", std::to_string(i)}};
    burst += r.dump() + "\n";
  }
  ASSERT_TRUE(c->send_raw(burst));
  for (int i = 0; i < 20; ++i) {
    std::optional<json> reply;
    while ((reply = c->receive()) && (*reply)["class"] == "EVENT") {
    }
    ASSERT_TRUE(reply) << i;
    EXPECT_EQ((*reply)["id"], std::to_string(i)) << reply->dump();
    EXPECT_EQ((*reply)["class"], i % 2 ? "STATUS" : "OK");
  }
}

TEST(Api, DisableStopsABehaviourAndEnableBringsItBack) {
  ApiRig api;
  auto c = api.client();
  api.streaming_status(*c);
  const auto disabled_at = DaemonRig::mark();
  const auto disabled = c->request({{"class", "disable"}, {"name", "drive"}});
  ASSERT_TRUE(disabled);
  EXPECT_EQ((*disabled)["class"], "OK");
  EXPECT_EQ((*disabled)["behaviour"], "drive");
  EXPECT_EQ((*disabled)["enabled"], false);
  EXPECT_EQ((*c->request({{"class", "status"}}))["behaviours"][0]["enabled"], false);
  EXPECT_TRUE(api.rig.wait_for_after(disabled_at, [](const Rx& rx) {
    return drives(rx, {0, 0, 0, 0});
  }));
  const auto enabled_at = DaemonRig::mark();
  EXPECT_EQ((*c->request({{"class", "enable"}, {"name", "drive"}}))["class"], "OK");
  EXPECT_TRUE(api.rig.wait_for_after(enabled_at, [](const Rx& rx) {
    return drives(rx, {0, 100, 0, 100});
  }));
  const auto unknown = c->request({{"class", "enable"}, {"name", "ghost"}});
  EXPECT_EQ((*unknown)["class"], "ERROR");
  EXPECT_THAT((*unknown)["message"].get<std::string>(), HasSubstr("no behaviour 'ghost' (drive)"));
}

TEST(Api, AManualDriveRunsAndLapsesWhenTheClientGoesSilent) {
  ApiRig api;
  auto c = api.client();
  api.streaming_status(*c);
  const auto refused = c->request({{"class", "drive"}, {"left_mm_s", 50}, {"right_mm_s", 60}});
  EXPECT_EQ((*refused)["class"], "ERROR");
  EXPECT_THAT((*refused)["message"].get<std::string>(), HasSubstr("not in manual mode"));
  ASSERT_EQ((*c->request({{"class", "mode"}, {"mode", "manual"}}))["class"], "OK");
  ASSERT_EQ((*c->request({{"class", "drive"}, {"left_mm_s", 50}, {"right_mm_s", 60}}))["class"],
            "OK");
  const auto driving = api.rig.wait_for([](const Rx& rx) { return drives(rx, {0, 60, 0, 50}); });
  ASSERT_TRUE(driving);
  // Silence: the dead-man timeout (500 ms) stops the wheels (after the drive, as read in order).
  const auto stopped = api.rig.wait_for([](const Rx& rx) { return drives(rx, {0, 0, 0, 0}); });
  ASSERT_TRUE(stopped);
  EXPECT_LT(stopped->t - driving->t, 0.5 + 0.1);
}

TEST(Api, LocateMakesTheRobotSingWhereItStandsInAnyMode) {
  ApiRig api;
  auto c = api.client();
  ASSERT_EQ((*c->request({{"class", "mode"}, {"mode", "idle"}}))["class"], "OK");
  const auto mark = DaemonRig::mark();
  const auto ok = c->request({{"class", "locate"}, {"id", "here"}});
  ASSERT_TRUE(ok);
  EXPECT_EQ((*ok)["class"], "OK");
  EXPECT_EQ((*ok)["request"], "locate");
  EXPECT_EQ((*ok)["mode"], "idle");
  EXPECT_EQ((*ok)["id"], "here");
  // The simulator saw the song defined, then played.
  const auto defined = api.rig.wait_for_after(mark, [](const Rx& rx) { return rx.op == 140; });
  ASSERT_TRUE(defined);
  EXPECT_EQ(defined->data, (std::vector<int>{3, 2, 79, 16, 86, 24}));
  const auto played = api.rig.wait_for_after(mark, [](const Rx& rx) { return rx.op == 141; });
  ASSERT_TRUE(played);
  EXPECT_EQ(played->data, (std::vector<int>{3}));
}

TEST(Api, ReloadSaysWhetherTheNewConfigWasTaken) {
  ApiRig api;
  auto c = api.client();
  EXPECT_EQ((*c->request({{"class", "reload"}}))["class"], "OK");
  api.rig.write_config("[[behaviour]]\nname = \"x\"\nplugin = \"nonexistent\"\n");
  const auto refused = c->request({{"class", "reload"}});
  EXPECT_EQ((*refused)["class"], "ERROR");
  EXPECT_THAT((*refused)["message"].get<std::string>(),
              HasSubstr("plugin 'nonexistent': no such file"));
  // The running set still drives, after the refusal.
  EXPECT_TRUE(api.rig.wait_for_after(DaemonRig::mark(), [](const Rx& rx) {
    return drives(rx, {0, 100, 0, 100});
  }));
}

TEST(Api, StatsCarryLoopLinkBehaviourAndApiCounters) {
  ApiRig api;
  auto c = api.client();
  api.streaming_status(*c);
  const auto s = c->request({{"class", "stats"}});
  ASSERT_TRUE(s);
  EXPECT_EQ((*s)["class"], "STATS");
  EXPECT_GT((*s)["loop"]["ticks"], 0);
  EXPECT_TRUE((*s)["loop"]["wake_lateness"].contains("p99_us"));
  EXPECT_GT((*s)["link"]["frames"], 0);
  EXPECT_EQ((*s)["behaviours"][0]["name"], "drive");
  EXPECT_GE((*s)["api"]["requests"], 1);
}

TEST(Api, MalformedRequestsAreAnsweredAndTheConnectionStays) {
  ApiRig api;
  auto c = api.client();
  for (const std::string bad : {"{\"class\":", "\x01\x02\xfe\xff", "[1]", "{\"class\":\"explode\"}",
                                "{\"class\":\"mode\",\"mode\":\"warp\"}", "{\"nope\":1}"}) {
    ASSERT_TRUE(c->send_raw(bad + "\n"));
    const auto reply = c->receive();
    ASSERT_TRUE(reply) << bad;
    EXPECT_EQ((*reply)["class"], "ERROR") << bad;
    EXPECT_FALSE((*reply)["message"].get<std::string>().empty());
  }
  EXPECT_EQ((*c->request({{"class", "status"}}))["class"], "STATUS");
}

TEST(Api, AnOversizedLineIsRefusedClosedAndHarmsNobodyElse) {
  ApiRig api;
  auto other = api.client();
  auto c = api.client();
  ASSERT_TRUE(c->send_raw(std::string(5000, 'x')));
  const auto reply = c->receive();
  ASSERT_TRUE(reply);
  EXPECT_THAT((*reply)["message"].get<std::string>(), HasSubstr("longer than 4096 bytes"));
  EXPECT_FALSE(c->receive(5s));
  EXPECT_TRUE(c->eof());
  EXPECT_EQ((*other->request({{"class", "status"}}))["class"], "STATUS");
}

TEST(Api, TwoHundredConcurrentClientsAreAllServed) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  auto config = rig.write_config(test::scripted_behaviour("drive", 100, 100), "behaved.toml", "",
                                 "max_clients = 256\n");
  rig.start_daemon(config);
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  std::vector<std::unique_ptr<ApiClient>> clients;
  for (int i = 0; i < 200; ++i)
    clients.push_back(std::make_unique<ApiClient>(rig.socket_path()));
  for (auto& c : clients)
    ASSERT_TRUE(c->send({{"class", "status"}}));
  int served = 0;
  for (auto& c : clients) {
    if (c->receive_class("VERSION") && c->receive_class("STATUS")) ++served;
  }
  EXPECT_EQ(served, 200);
}

TEST(Api, ClientsBeyondTheLimitAreTurnedAway) {
  DaemonRig rig(test::shipped_world("seed-arena"));
  auto config = rig.write_config(test::scripted_behaviour("drive", 100, 100), "behaved.toml", "",
                                 "max_clients = 4\n");
  rig.start_daemon(config);
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  std::vector<std::unique_ptr<ApiClient>> clients;
  for (int i = 0; i < 4; ++i) {
    clients.push_back(std::make_unique<ApiClient>(rig.socket_path()));
    ASSERT_TRUE(clients.back()->receive_class("VERSION"));
  }
  ApiClient fifth(rig.socket_path());
  const auto reply = fifth.receive();
  ASSERT_TRUE(reply);
  EXPECT_EQ((*reply)["class"], "ERROR");
  EXPECT_THAT((*reply)["message"].get<std::string>(), HasSubstr("too many clients"));
}

// PROTOCOL.md promises the id back on every reply, errors included.
TEST(Api, ErrorRepliesEchoTheIdOfTheirRequest) {
  ApiRig api;
  auto c = api.client();
  for (const std::string bad :
       {R"({"class":"launch","id":"a1"})", R"({"class":"drive","left_mm_s":"fast","id":"a1"})",
        R"({"class":"watch","rate_hz":-5,"id":"a1"})"}) {
    ASSERT_TRUE(c->send_raw(bad + "\n"));
    const auto reply = c->receive();
    ASSERT_TRUE(reply) << bad;
    EXPECT_EQ((*reply)["class"], "ERROR") << bad;
    EXPECT_EQ(reply->value("id", ""), "a1") << reply->dump();
  }
}

// 1e-12 Hz once overflowed the timer's period: thousands of STATUS lines a second.
TEST(Api, ATinyWatchRateIsClampedToTheSlowestTheDaemonServes) {
  ApiRig api;
  auto c = api.client();
  const auto watch = c->request({{"class", "watch"}, {"rate_hz", 1e-12}});
  ASSERT_TRUE(watch);
  EXPECT_EQ((*watch)["class"], "WATCH") << watch->dump();
  EXPECT_DOUBLE_EQ((*watch)["rate_hz"].get<double>(), 0.1);
  int statuses = 0;
  while (c->receive_class("STATUS", 2s))
    ++statuses;
  EXPECT_LE(statuses, 1);
}

// A client that says nothing and watches nothing is closed; a watcher is left alone.
TEST(Api, SilentClientsAreClosedAfterTheIdleTimeoutButWatchersStay) {
  ApiRig api("", "");
  DaemonRig& rig = api.rig;
  rig.daemon().signal(SIGTERM);
  ASSERT_TRUE(rig.daemon().wait_exit(10s));
  rig.start_daemon(rig.write_config(test::scripted_behaviour("drive", 100, 100), "idle.toml", "",
                                    "idle_timeout_s = 1\n"));
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  auto silent = api.client();
  auto watcher = api.client();
  ASSERT_TRUE(watcher->send({{"class", "watch"}, {"rate_hz", 2}}));
  const auto closing = silent->receive(10s);
  ASSERT_TRUE(closing);
  EXPECT_THAT(closing->value("message", ""), HasSubstr("idle for 1 s"));
  EXPECT_FALSE(silent->receive(5s));
  EXPECT_TRUE(silent->eof());
  EXPECT_TRUE(watcher->receive_class("STATUS", 5s));
  EXPECT_TRUE(watcher->receive_class("STATUS", 5s)) << "the watcher was closed too";
  EXPECT_FALSE(watcher->eof());
}

// 200 connections held by an unprivileged peer (uid nobody) do not lock out the operators:
// a privileged client is still served, and the peer's own are capped.
TEST(Api, TwoHundredConnectionsFromAnUnprivilegedPeerLeaveRoomForTheOperators) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to connect as another uid";
  ApiRig api;
  ASSERT_TRUE(api.up);
  // Any local user may connect (and read) here.
  ASSERT_EQ(::chmod(api.rig.dir().c_str(), 0711), 0);
  ASSERT_EQ(::chmod(api.rig.socket_path().c_str(), 0666), 0);
  int ready[2], done[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(done), 0);
  const pid_t peer = ::fork();
  if (peer == 0) {
    ::close(ready[0]);
    ::close(done[1]);
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(2);
    std::vector<std::unique_ptr<ApiClient>> held;
    for (int i = 0; i < 200; ++i) {
      held.push_back(std::make_unique<ApiClient>(api.rig.socket_path()));
      held.back()->receive(5s);  // VERSION, or the ERROR that turns it away
    }
    // And a flood of changes it may not make: each refused, the log told once.
    for (int i = 0; i < 100; ++i)
      held.front()->request({{"class", "mode"}, {"mode", "idle"}});
    [[maybe_unused]] const auto n = ::write(ready[1], "x", 1);
    char hold;
    [[maybe_unused]] const auto m = ::read(done[0], &hold, 1);  // until the parent is done
    ::_exit(0);
  }
  ::close(ready[1]);
  ::close(done[0]);
  char ok = 0;
  ASSERT_EQ(::read(ready[0], &ok, 1), 1) << "the unprivileged peer could not connect";
  auto c = api.client();
  const auto status = c->request({{"class", "status"}});
  ASSERT_TRUE(status);
  EXPECT_EQ((*status)["class"], "STATUS");
  const auto stats = c->request({{"class", "stats"}});
  ASSERT_TRUE(stats);
  EXPECT_LE((*stats)["api"]["clients"].get<int>(), 8 + 1) << stats->dump();
  EXPECT_GE((*stats)["api"]["refused_per_user"].get<int>(), 190);
  EXPECT_TRUE((*c->request({{"class", "mode"}, {"mode", "idle"}}))["class"] == "OK");
  EXPECT_EQ((*stats)["api"]["denied"].get<int>(), 100);
  // The refusals' log: one line for the first, the rest held back (10 s interval).
  std::string log;
  for (int i = 0; i < 50 && log.find("refused 'mode' from uid 65534") == std::string::npos; ++i) {
    log += api.rig.daemon().stderr_text();
    c->receive(100ms);  // a bounded wait for the logging thread
  }
  std::size_t lines = 0;
  for (auto at = log.find("refused 'mode'"); at != std::string::npos;
       at = log.find("refused 'mode'", at + 1))
    ++lines;
  EXPECT_EQ(lines, 1U) << log;
  ::close(done[1]);
  int child_status = 0;
  ::waitpid(peer, &child_status, 0);
}

// Out of descriptors, accept fails (EMFILE); it pauses and resumes once clients go, instead
// of never accepting again.
TEST(Api, AcceptingResumesAfterTheDaemonRanOutOfDescriptors) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // The sanitizer runtimes need descriptors of their own (UBSan probes memory through a
  // pipe): out of them, they report errors that are theirs. The plain build runs this.
  GTEST_SKIP() << "not under a sanitizer runtime";
#endif
  DaemonRig rig(test::shipped_world("seed-arena"));
  const auto config = rig.write_config(test::scripted_behaviour("drive", 100, 100), "behaved.toml",
                                       "", "max_clients = 1024\n");
  rlimit saved{};
  ::getrlimit(RLIMIT_NOFILE, &saved);
  rlimit low = saved;
  low.rlim_cur = 48;  // the daemon inherits it
  ::setrlimit(RLIMIT_NOFILE, &low);
  rig.start_daemon(config);
  ::setrlimit(RLIMIT_NOFILE, &saved);
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  {
    std::vector<std::unique_ptr<ApiClient>> flood;
    for (int i = 0; i < 80; ++i)
      flood.push_back(std::make_unique<ApiClient>(rig.socket_path()));
    int served = 0;
    for (auto& f : flood)
      served += f->receive_class("VERSION", 200ms).has_value();
    EXPECT_LT(served, 80) << "the limit was never reached";
  }
  ApiClient late(rig.socket_path());
  ASSERT_TRUE(late.receive_class("VERSION", 10s)) << rig.daemon().stderr_text();
  const auto stats = late.request({{"class", "stats"}});
  ASSERT_TRUE(stats);
  EXPECT_GE((*stats)["api"]["accept_errors"].get<int>(), 1);
  EXPECT_THAT(rig.daemon().stderr_text(), HasSubstr("accept failed"));
}

// More replies than the socket holds (STATUS lines, about 240 kB; here the kernel takes about
// 90 of them): the daemon writes straight into the socket while it takes them and queues the
// rest. Read only after every request was handled, each reply arrives whole and in order, and
// nobody is dropped (the queue stays under its 256 kB).
TEST(Api, RepliesBeyondWhatTheSocketHoldsArriveWholeAndInOrder) {
  ApiRig api;
  auto c = api.client();
  api.streaming_status(*c);
  auto asker = api.client();
  // As many as make about 240 kB, whatever this config's STATUS weighs.
  const auto one = asker->request({{"class", "status"}});
  ASSERT_TRUE(one);
  const int replies = static_cast<int>(240'000 / (one->dump().size() + 10));
  const auto before = (*asker->request({{"class", "stats"}}))["api"]["requests"].get<int>();
  std::string burst;
  for (int i = 0; i < replies; ++i)
    burst += json{{"class", "status"}, {"id", std::to_string(i)}}.dump() + "\n";
  ASSERT_TRUE(c->send_raw(burst));
  bool handled = false;
  for (int i = 0; i < 400 && !handled; ++i) {
    const auto s = asker->request({{"class", "stats"}});
    ASSERT_TRUE(s);
    // The asker's own polls count as requests too: i + 1 of them since `before`.
    handled = (*s)["api"]["requests"].get<int>() >= before + (i + 1) + replies;
    if (!handled) asker->receive(25ms);  // a bounded wait between polls
  }
  ASSERT_TRUE(handled);
  for (int i = 0; i < replies; ++i) {
    std::optional<json> reply;
    while ((reply = c->receive()) && reply->is_object() && (*reply)["class"] == "EVENT") {
    }
    ASSERT_TRUE(reply && reply->is_object()) << "reply " << i << " missing or torn";
    ASSERT_EQ((*reply)["class"], "STATUS") << reply->dump();
    ASSERT_EQ((*reply)["id"], std::to_string(i));
  }
  EXPECT_EQ((*asker->request({{"class", "stats"}}))["api"]["dropped_slow"], 0);
}

TEST(Api, AWatcherThatNeverReadsIsDroppedAndTheLoopGoesOn) {
  ApiRig api;
  auto c = api.client();
  api.streaming_status(*c);
  ApiClient deaf(api.rig.socket_path(), 4096);
  ASSERT_TRUE(deaf.send({{"class", "watch"}, {"rate_hz", 1000}}));
  // Never read `deaf`. Poll the stats until the daemon has dropped it.
  bool dropped = false;
  for (int i = 0; i < 200 && !dropped; ++i) {
    const auto s = c->request({{"class", "stats"}});
    ASSERT_TRUE(s);
    dropped = (*s)["api"]["dropped_slow"] >= 1;
    if (!dropped) c->receive(50ms);  // bounded wait on the socket between polls
  }
  EXPECT_TRUE(dropped);
  EXPECT_TRUE(api.rig.wait_for_after(DaemonRig::mark(), [](const Rx& rx) {
    return drives(rx, {0, 100, 0, 100});
  }));
  EXPECT_THAT(api.rig.daemon().stderr_text(), HasSubstr("it is not reading"));
}

}  // namespace
}  // namespace behave
