// Controller::step: the whole tick, with scripted behaviours and an injected clock.
#include "behave/core/controller.hpp"

#include <gtest/gtest.h>

#include "support/core_fixtures.hpp"

namespace behave::core {
namespace {

using test::at;
using test::frame_at;
using test::scripted;
using namespace std::chrono_literals;

Controller make(std::vector<GuardedBehaviour> behaviours,
                DaemonMode start = DaemonMode::automatic) {
  ControllerConfig config;
  config.start_mode = start;
  return Controller(config, std::move(behaviours), test::fake_now);
}

std::vector<GuardedBehaviour> two_behaviours() {
  std::vector<GuardedBehaviour> v;
  v.push_back(scripted("avoid",
                       {{"propose", std::string("on_bump")},
                        {"action", std::string("back_off")},
                        {"left_mm_s", -100.0},
                        {"right_mm_s", -100.0}},
                       true));
  v.push_back(scripted(
      "follow", {{"action", std::string("follow")}, {"left_mm_s", 200.0}, {"right_mm_s", 200.0}}));
  return v;
}

TEST(Controller, DrivesTheWinnersProposal) {
  auto c = make(two_behaviours());
  const auto out = c.step(frame_at(at(0ms)), at(0ms));
  EXPECT_TRUE(out.send_drive);
  EXPECT_EQ(out.winner, 1);
  EXPECT_EQ(out.action.view(), "follow");
  EXPECT_EQ(out.drive, DriveCommand::straight(200));
}

TEST(Controller, ClampsEveryWheelToTheConfiguredLimit) {
  std::vector<GuardedBehaviour> v;
  v.push_back(scripted("fast", {{"left_mm_s", 480.0}, {"right_mm_s", -480.0}}));
  auto c = make(std::move(v));
  const auto out = c.step(frame_at(at(0ms)), at(0ms));
  EXPECT_EQ(out.drive, (DriveCommand{350, -350}));
}

TEST(Controller, NoProposalMeansStop) {
  std::vector<GuardedBehaviour> v;
  v.push_back(scripted("quiet", {{"propose", std::string("never")}}));
  auto c = make(std::move(v));
  const auto out = c.step(frame_at(at(0ms)), at(0ms));
  EXPECT_TRUE(out.send_drive);
  EXPECT_TRUE(out.drive.is_stop());
  EXPECT_EQ(out.action.view(), "stop");
}

TEST(Controller, AStaleFrameStopsTheRobotAndSaysSo) {
  auto c = make(two_behaviours());
  c.step(frame_at(at(0ms)), at(0ms));
  const auto out = c.step(frame_at(at(0ms)), at(75ms));
  EXPECT_FALSE(out.fresh);
  EXPECT_FALSE(out.send_drive);
  EXPECT_TRUE(out.drive.is_stop());
  EXPECT_TRUE(out.events.contains(EventKind::stale_sensors));
  EXPECT_TRUE(c.step(frame_at(at(90ms)), at(90ms)).events.contains(EventKind::sensors_fresh));
}

TEST(Controller, ANeverReceivedFrameIsStale) {
  auto c = make(two_behaviours());
  EXPECT_FALSE(c.step(SensorFrame{}, at(10ms)).send_drive);
}

TEST(Controller, ManualDriveRunsUntilItsDeadManDeadline) {
  auto c = make(two_behaviours(), DaemonMode::manual);
  ControlRequest drive{ControlRequest::Kind::drive, ModeRequest::none, -1, {150, 50}, at(500ms)};
  auto out = c.step(frame_at(at(0ms)), at(0ms), std::span(&drive, 1));
  EXPECT_EQ(out.action.view(), "manual");
  EXPECT_EQ(out.drive, (DriveCommand{150, 50}));
  out = c.step(frame_at(at(490ms)), at(490ms));
  EXPECT_EQ(out.drive, (DriveCommand{150, 50}));
  out = c.step(frame_at(at(510ms)), at(510ms));
  EXPECT_TRUE(out.drive.is_stop());
}

TEST(Controller, ObstacleAvoidancePreemptsManualDriving) {
  auto c = make(two_behaviours(), DaemonMode::manual);
  ControlRequest drive{ControlRequest::Kind::drive, ModeRequest::none, -1, {150, 150}, at(5s)};
  c.step(frame_at(at(0ms)), at(0ms), std::span(&drive, 1));
  auto bumped = frame_at(at(15ms));
  bumped.bump_right = true;
  const auto out = c.step(bumped, at(15ms));
  EXPECT_EQ(out.winner, 0);
  EXPECT_EQ(out.drive, DriveCommand::straight(-100));
}

TEST(Controller, FollowingDoesNotPreemptManualDriving) {
  auto c = make(two_behaviours(), DaemonMode::manual);
  const auto out = c.step(frame_at(at(0ms)), at(0ms));
  EXPECT_EQ(out.winner, -1);
  EXPECT_TRUE(out.drive.is_stop());
}

TEST(Controller, DisableAndEnableABehaviourByIndex) {
  auto c = make(two_behaviours());
  ControlRequest off{ControlRequest::Kind::disable, ModeRequest::none, 1, {}, {}};
  EXPECT_EQ(c.step(frame_at(at(0ms)), at(0ms), std::span(&off, 1)).winner, -1);
  ControlRequest on{ControlRequest::Kind::enable, ModeRequest::none, 1, {}, {}};
  EXPECT_EQ(c.step(frame_at(at(15ms)), at(15ms), std::span(&on, 1)).winner, 1);
}

TEST(Controller, IdleModeDrivesNothing) {
  auto c = make(two_behaviours(), DaemonMode::idle);
  const auto out = c.step(frame_at(at(0ms), OiMode::passive), at(0ms));
  EXPECT_FALSE(out.send_drive);
  EXPECT_EQ(out.winner, -1);
  EXPECT_EQ(c.behaviours()[1].stats().steps, 0U);
}

TEST(Controller, AQuarantineIsReportedOnceWithTheBehavioursIndex) {
  std::vector<GuardedBehaviour> v;
  v.push_back(scripted("bad", {{"fault", std::string("throw")}}));
  auto c = make(std::move(v));
  int reported = 0;
  for (int t = 0; t < 10; ++t) {
    for (const auto& e : c.step(frame_at(at(std::chrono::milliseconds(15 * t))),
                                at(std::chrono::milliseconds(15 * t)))
                             .events) {
      if (e.kind == EventKind::quarantined) {
        ++reported;
        EXPECT_EQ(e.index, 0);
      }
    }
  }
  EXPECT_EQ(reported, 1);
}

TEST(Controller, ReplacingTheBehavioursSwapsAtATickBoundary) {
  auto c = make(two_behaviours());
  c.step(frame_at(at(0ms)), at(0ms));
  std::vector<GuardedBehaviour> next;
  next.push_back(scripted("only", {{"action", std::string("new")}}));
  auto old = c.replace_behaviours(std::move(next));
  EXPECT_EQ(old.size(), 2U);
  EXPECT_EQ(c.step(frame_at(at(15ms)), at(15ms)).action.view(), "new");
}

TEST(Controller, SameFramesSameClockSameSeedSameOutputs) {
  auto run = [] {
    auto c = make(two_behaviours());
    std::vector<DriveCommand> drives;
    for (int t = 0; t < 100; ++t) {
      auto f = frame_at(at(std::chrono::milliseconds(15 * t)));
      f.bump_left = t % 7 == 0;
      drives.push_back(c.step(f, f.stamp).drive);
    }
    return drives;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace behave::core
