// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behavectl against the real daemon: output, exit codes, and a peer without permission.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

#include "behave/oi/recording.hpp"
#include "support/daemon_rig.hpp"
#include "support/recording_file.hpp"

namespace behave {
namespace {

using test::DaemonRig;
using test::Process;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

struct Ctl {
  explicit Ctl(const std::string& socket_mode = "0660") : rig(test::shipped_world("seed-arena")) {
    auto config = rig.write_config(test::scripted_behaviour("drive", 100, 100), "behaved.toml", "",
                                   "mode = \"" + socket_mode + "\"\n");
    rig.start_daemon(config);
    up = test::wait_for_path(rig.socket_path(), true, 10s);
    // The robot streams, in Safe and driving, before the tests look at it.
    rig.wait_for([](const test::Rx& rx) {
      return rx.op == 145 && rx.data != std::vector<int>{0, 0, 0, 0};
    });
  }
  // Runs behavectl (optionally as another user) and returns its exit status and stdout.
  std::pair<int, std::string> run(std::vector<std::string> args, const std::string& as_user = "") {
    std::vector<std::string> argv;
    if (!as_user.empty())
      argv = {"/usr/bin/setpriv", "--reuid=" + as_user, "--regid=" + as_user, "--clear-groups"};
    argv.push_back(BEHAVE_CTL_BIN);
    argv.push_back("--socket");
    argv.push_back(rig.socket_path());
    argv.insert(argv.end(), args.begin(), args.end());
    last = std::make_unique<Process>(argv);
    std::string out;
    while (auto line = last->read_line(10s))
      out += *line + "\n";
    return {last->wait_exit(10s).value_or(-1), out};
  }
  DaemonRig rig;
  bool up = false;
  std::unique_ptr<Process> last;
};

TEST(Behavectl, StatusPrintsAnAlignedTable) {
  Ctl ctl;
  ASSERT_TRUE(ctl.up);
  const auto [code, out] = ctl.run({"status"});
  EXPECT_EQ(code, 0);
  EXPECT_THAT(out, HasSubstr("mode          auto"));
  EXPECT_THAT(out, HasSubstr("oi mode       safe"));
  EXPECT_THAT(out, ::testing::ContainsRegex("link          up.*  newest frame [0-9]+ ms old"));
  EXPECT_THAT(out, ::testing::ContainsRegex("pose          x -?[0-9]+ mm  y -?[0-9]+ mm  heading"));
  EXPECT_THAT(out, HasSubstr("behaviour             enabled  state"));
  EXPECT_THAT(out, HasSubstr("drive                 yes      in control"));
}

using test::read_recording;

// The recording holds both directions of the link and a decision for every tick, each on
// the frame it was taken on.
TEST(Behavectl, RecordWritesTheLinkBothWaysAndEveryDecision) {
  Ctl ctl;
  ASSERT_TRUE(ctl.up);
  const auto file = ctl.rig.dir() + "/run.bhr";
  const auto [code, out] = ctl.run({"record", file, "--duration", "2"});
  EXPECT_EQ(code, 0) << ctl.last->stderr_text();
  EXPECT_THAT(ctl.last->stderr_text(), ::testing::ContainsRegex("recorded [0-9]+ bytes in 2"));
  std::string ended;
  const auto records = read_recording(file, ended);
  EXPECT_EQ(ended, "");  // it stops on a record boundary
  ASSERT_FALSE(records.empty());
  ASSERT_EQ(records.front().kind, oi::RecordKind::meta);
  const auto meta = nlohmann::json::parse(records.front().text());
  EXPECT_EQ(meta["source"], "behaved");
  EXPECT_EQ(meta["behaviours"], nlohmann::json::array({"drive"}));
  std::set<std::int64_t> frame_arrivals;
  std::size_t robot_bytes = 0, drives = 0, decisions = 0, on_a_frame = 0;
  for (const auto& r : records) {
    if (r.kind == oi::RecordKind::from_robot) {
      frame_arrivals.insert(r.at.count());
      robot_bytes += r.payload.size();
    }
    if (r.kind == oi::RecordKind::to_robot && r.payload.size() == 5 && r.payload[0] == 145) {
      EXPECT_EQ(r.payload, (std::vector<std::uint8_t>{145, 0, 100, 0, 100}));
      ++drives;
    }
    if (r.kind != oi::RecordKind::decision) continue;
    ++decisions;
    const std::string text(r.text());
    EXPECT_THAT(text, ::testing::StartsWith("auto drive scripted - 100.0 100.0 1 ")) << text;
    on_a_frame += frame_arrivals.count(std::stoll(text.substr(text.rfind(' ') + 1)));
  }
  // Two seconds at 66.7 Hz: some 130 ticks, a frame of about 80 bytes each (copies included).
  EXPECT_GT(decisions, 100U);
  EXPECT_GT(drives, 100U);
  EXPECT_GT(robot_bytes, 100U * 60U);
  EXPECT_GE(on_a_frame, decisions - 2);  // each names a frame recorded before it
}

TEST(Behavectl, RecordRefusesAFileItCannotWrite) {
  Ctl ctl;
  const auto [code, out] = ctl.run({"record", "/nonexistent/dir/run.bhr", "--duration", "1"});
  EXPECT_EQ(code, 1);
  EXPECT_THAT(ctl.last->stderr_text(), HasSubstr("cannot write /nonexistent/dir/run.bhr"));
}

TEST(Behavectl, JsonPrintsTheDaemonsObjectsOnePerLine) {
  Ctl ctl;
  const auto [code, out] = ctl.run({"--json", "stats"});
  EXPECT_EQ(code, 0);
  const auto stats = nlohmann::json::parse(out.substr(0, out.find('\n')));
  EXPECT_EQ(stats["class"], "STATS");
}

TEST(Behavectl, WatchStreamsStatusLines) {
  Ctl ctl;
  Process watch(
      {BEHAVE_CTL_BIN, "--socket", ctl.rig.socket_path(), "--json", "watch", "--rate", "20"});
  EXPECT_THAT(watch.read_line(10s).value_or(""), HasSubstr("\"class\":\"WATCH\""));
  for (int i = 0; i < 3; ++i)
    EXPECT_THAT(watch.read_line(10s).value_or(""), HasSubstr("\"class\":\"STATUS\""));
  watch.signal(SIGINT);
  EXPECT_EQ(watch.wait_exit(10s), 0);
}

TEST(Behavectl, ModeDriveAndTheirRefusalsHaveTheirExitCodes) {
  Ctl ctl;
  EXPECT_EQ(ctl.run({"drive", "50", "50"}).first, 1);  // not in manual mode
  EXPECT_THAT(ctl.last->stderr_text(), HasSubstr("not in manual mode"));
  EXPECT_EQ(ctl.run({"mode", "manual"}).first, 0);
  EXPECT_EQ(ctl.run({"drive", "60", "40", "--for", "0.5"}).first, 0);
  EXPECT_TRUE(ctl.rig.wait_for([](const test::Rx& rx) {
    return rx.op == 145 && rx.data == std::vector<int>{0, 40, 0, 60};
  }));
  EXPECT_EQ(ctl.run({"disable", "ghost"}).first, 1);
  EXPECT_EQ(ctl.run({"enable", "drive"}).first, 0);
  EXPECT_EQ(ctl.run({"reload"}).first, 0);
  EXPECT_EQ(ctl.run({"locate"}).first, 0);
  EXPECT_TRUE(ctl.rig.wait_for([](const test::Rx& rx) { return rx.op == 141; }));
}

TEST(Behavectl, UsageErrorsExitTwoAndAnUnreachableDaemonThree) {
  Ctl ctl;
  EXPECT_EQ(ctl.run({"mode", "warp"}).first, 2);
  EXPECT_EQ(ctl.run({}).first, 2);
  Process gone({BEHAVE_CTL_BIN, "--socket", ctl.rig.dir() + "/nobody-here.sock", "status"});
  EXPECT_EQ(gone.wait_exit(10s), 3);
  EXPECT_THAT(gone.stderr_text(), HasSubstr("cannot connect"));
  EXPECT_THAT(gone.stderr_text(), HasSubstr("Is behaved running with socket.path"));
  Process help({BEHAVE_CTL_BIN, "drive", "--help"});
  EXPECT_THAT(help.read_line(10s).value_or(""), HasSubstr("drive the wheels"));
  EXPECT_EQ(help.wait_exit(10s), 0);
}

// These switch to uid 65534 or give the socket to group nogroup: only root can.
#define BEHAVE_SKIP_UNLESS_ROOT() \
  if (::geteuid() != 0) GTEST_SKIP() << "needs root (switches to uid 65534 / chowns to nogroup)"

// Refused by the socket's mode: the error names the group to join and the socket tried.
TEST(Behavectl, APeerTheSocketRefusesIsToldWhichGroupToJoin) {
  BEHAVE_SKIP_UNLESS_ROOT();
  Ctl ctl("0660");
  ::chmod(ctl.rig.dir().c_str(), 0755);
  EXPECT_EQ(ctl.run({"status"}, "65534").first, 3);
  const auto error = ctl.last->stderr_text();
  EXPECT_THAT(error, HasSubstr(ctl.rig.socket_path()));
  EXPECT_THAT(error, HasSubstr("Permission denied"));
  EXPECT_THAT(error, HasSubstr("The socket is group root (mode 0660): join that group"));
}

TEST(Behavectl, APeerWithoutPermissionMayReadButNotChange) {
  BEHAVE_SKIP_UNLESS_ROOT();
  Ctl ctl("0666");
  ::chmod(ctl.rig.dir().c_str(), 0755);  // let the other user reach the socket
  const auto [read_code, out] = ctl.run({"status"}, "65534");
  EXPECT_EQ(read_code, 0) << ctl.last->stderr_text();
  EXPECT_THAT(out, HasSubstr("mode"));
  EXPECT_EQ(ctl.run({"mode", "idle"}, "65534").first, 1);
  EXPECT_THAT(ctl.last->stderr_text(), HasSubstr("permission denied: uid 65534"));
  EXPECT_THAT(ctl.rig.daemon().stderr_text(), HasSubstr("refused 'mode' from uid 65534"));
  EXPECT_EQ(ctl.run({"mode", "idle"}).first, 0);  // root may
}

}  // namespace
}  // namespace behave

namespace behave {
namespace {

TEST(Behavectl, MembersOfTheControlGroupMayChange) {
  BEHAVE_SKIP_UNLESS_ROOT();
  DaemonRig rig(test::shipped_world("seed-arena"));
  auto config = rig.write_config(test::scripted_behaviour("drive", 100, 100), "behaved.toml", "",
                                 "mode = \"0666\"\ncontrol_group = \"nogroup\"\n");
  rig.start_daemon(config);
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  ::chmod(rig.dir().c_str(), 0755);
  // nobody's primary group is nogroup: a member, so it may change the mode.
  Process as_member({"/usr/bin/setpriv", "--reuid=65534", "--regid=65534", "--clear-groups",
                     BEHAVE_CTL_BIN, "--socket", rig.socket_path(), "mode", "idle"});
  EXPECT_EQ(as_member.wait_exit(10s), 0) << as_member.stderr_text();
}

TEST(Behavectl, TheSocketHasTheConfiguredModeAndGroup) {
  BEHAVE_SKIP_UNLESS_ROOT();
  DaemonRig rig(test::shipped_world("seed-arena"));
  auto config = rig.write_config(test::scripted_behaviour("drive", 100, 100), "behaved.toml", "",
                                 "mode = \"0640\"\ngroup = \"nogroup\"\n");
  rig.start_daemon(config);
  ASSERT_TRUE(test::wait_for_path(rig.socket_path(), true, 10s));
  struct stat st {};
  ASSERT_EQ(::stat(rig.socket_path().c_str(), &st), 0);
  EXPECT_TRUE(S_ISSOCK(st.st_mode));
  EXPECT_EQ(st.st_mode & 0777, 0640U);
  EXPECT_EQ(st.st_gid, 65534U);
}

}  // namespace
}  // namespace behave
