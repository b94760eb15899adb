// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Controller::step: the whole tick, with scripted behaviours and an injected clock.
#include "behave/core/controller.hpp"

#include <gtest/gtest.h>

#include <array>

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
  config.modes.evidence_frames = 1;  // the N-frame rule is the mode manager's tests' subject
  return Controller(config, std::move(behaviours), test::fake_now);
}

ControlRequest drive_for(DriveCommand drive, std::chrono::nanoseconds lasts,
                         std::uint32_t ticket = 1) {
  ControlRequest r;
  r.kind = ControlRequest::Kind::drive;
  r.drive = drive;
  r.drive_for = lasts;
  r.ticket = ticket;
  return r;
}

ControlRequest mode_request(ModeRequest mode, std::uint32_t ticket = 1) {
  ControlRequest r;
  r.kind = ControlRequest::Kind::mode;
  r.mode = mode;
  r.ticket = ticket;
  return r;
}

ControlRequest enable_request(bool enable, int behaviour, std::uint32_t ticket = 1) {
  ControlRequest r;
  r.kind = enable ? ControlRequest::Kind::enable : ControlRequest::Kind::disable;
  r.behaviour = behaviour;
  r.ticket = ticket;
  return r;
}

oi::Command drive_direct(DriveCommand d) {
  return oi::drive_direct_command(d);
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

// A tick without a new frame (the loop's deadline fallback when a frame is late) does not
// step the behaviours again: each frame is stepped on once, as in the lockstep runner, so a
// filter or a debounce does not count it twice; the drive is their last proposal. The next
// frame's step is told the period since the step before it.
TEST(Controller, ATickWithoutANewFrameDrivesTheLastProposalsWithoutASecondStep) {
  std::vector<GuardedBehaviour> v;
  v.push_back(scripted(
      "timed", {{"report", std::string("period")}, {"left_mm_s", 120.0}, {"right_mm_s", 80.0}}));
  auto c = make(std::move(v));
  c.step(frame_at(at(0ms)), at(0ms));
  auto out = c.step(frame_at(at(15ms)), at(15ms));
  EXPECT_EQ(out.action.view(), "period_15_ms");
  out = c.step(frame_at(at(15ms)), at(34ms));  // the next frame is late
  EXPECT_EQ(c.behaviours()[0].stats().steps, 2U);
  EXPECT_TRUE(out.send_drive);
  EXPECT_EQ(out.drive, (DriveCommand{120, 80}));
  EXPECT_EQ(out.action.view(), "period_15_ms");
  out = c.step(frame_at(at(36ms)), at(36ms));
  EXPECT_EQ(c.behaviours()[0].stats().steps, 3U);
  EXPECT_EQ(out.action.view(), "period_21_ms");
}

// Repeated, a proposal still goes through the safety filter and the staleness check.
TEST(Controller, ARepeatedProposalIsStillStoppedWhenTheFrameGoesStale) {
  auto c = make(two_behaviours());
  c.step(frame_at(at(0ms)), at(0ms));
  EXPECT_EQ(c.step(frame_at(at(0ms)), at(30ms)).drive, DriveCommand::straight(200));
  const auto out = c.step(frame_at(at(0ms)), at(75ms));
  EXPECT_FALSE(out.send_drive);
  EXPECT_TRUE(out.drive.is_stop());
  EXPECT_EQ(c.behaviours()[1].stats().steps, 1U);
}

TEST(Controller, ANeverReceivedFrameIsStale) {
  auto c = make(two_behaviours());
  EXPECT_FALSE(c.step(SensorFrame{}, at(10ms)).send_drive);
}

TEST(Controller, ManualDriveRunsUntilItsDeadManDeadline) {
  auto c = make(two_behaviours(), DaemonMode::manual);
  const auto drive = drive_for({150, 50}, 500ms);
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
  const auto drive = drive_for({150, 150}, 5s);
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
  const auto off = enable_request(false, 1, 7);
  const auto out = c.step(frame_at(at(0ms)), at(0ms), std::span(&off, 1));
  EXPECT_EQ(out.winner, -1);
  ASSERT_EQ(out.replies.size(), 1U);
  EXPECT_EQ(out.replies.begin()->ticket, 7U);
  EXPECT_EQ(out.replies.begin()->behaviour, 1);
  EXPECT_FALSE(out.replies.begin()->enabled);
  const auto on = enable_request(true, 1);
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
  const auto out = c.step(frame_at(at(15ms)), at(15ms));
  EXPECT_EQ(out.action.view(), "new");
  EXPECT_TRUE(out.new_behaviour_set);  // the reload is answered from this tick
  EXPECT_FALSE(c.step(frame_at(at(30ms)), at(30ms)).new_behaviour_set);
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

TEST(Controller, ADriveOutsideManualIsRefusedWithTheMode) {
  auto c = make(two_behaviours());
  const auto drive = drive_for({100, 100}, 1s, 3);
  const auto out = c.step(frame_at(at(0ms)), at(0ms), std::span(&drive, 1));
  ASSERT_EQ(out.replies.size(), 1U);
  EXPECT_EQ(out.replies.begin()->ticket, 3U);
  EXPECT_EQ(out.replies.begin()->refusal, Refusal::not_manual);
  EXPECT_EQ(out.replies.begin()->mode, DaemonMode::automatic);
  EXPECT_NE(out.action.view(), "manual");
}

TEST(Controller, ManualThenDriveInOneTickIsTakenInOrder) {
  auto c = make(two_behaviours());
  const std::array requests{mode_request(ModeRequest::manual, 1), drive_for({80, 80}, 1s, 2)};
  const auto out = c.step(frame_at(at(0ms)), at(0ms), requests);
  ASSERT_EQ(out.replies.size(), 2U);
  for (const auto& reply : out.replies) {
    EXPECT_EQ(reply.refusal, Refusal::none);
    EXPECT_EQ(reply.mode, DaemonMode::manual);
  }
  EXPECT_EQ(out.drive, DriveCommand::straight(80));
}

TEST(Controller, TheDeadManCapsALongerDrive) {
  auto c = make(two_behaviours(), DaemonMode::manual);  // manual_timeout is 500 ms
  const auto drive = drive_for({150, 50}, 10s);
  c.step(frame_at(at(0ms)), at(0ms), std::span(&drive, 1));
  EXPECT_EQ(c.step(frame_at(at(495ms)), at(495ms)).drive, (DriveCommand{150, 50}));
  EXPECT_TRUE(c.step(frame_at(at(505ms)), at(505ms)).drive.is_stop());
}

TEST(Controller, ARefusedModeRequestSaysWhyAndChangesNothing) {
  auto c = make(two_behaviours());
  const auto undock = mode_request(ModeRequest::undock, 9);
  const auto out = c.step(frame_at(at(0ms)), at(0ms), std::span(&undock, 1));
  ASSERT_EQ(out.replies.size(), 1U);
  EXPECT_EQ(out.replies.begin()->refusal, Refusal::not_docked);
  EXPECT_EQ(out.mode, DaemonMode::automatic);
}

TEST(Controller, ADrivingTickSendsExactlyItsDrive) {
  auto c = make(two_behaviours());
  const auto out = c.step(frame_at(at(0ms)), at(0ms));
  ASSERT_EQ(out.commands.size(), 1U);
  EXPECT_EQ(out.commands[0], drive_direct(DriveCommand::straight(200)));
}

TEST(Controller, TheModeCommandComesBeforeTheDrive) {
  auto c = make(two_behaviours());
  const auto out = c.step(frame_at(at(0ms), OiMode::off), at(0ms));
  ASSERT_GE(out.commands.size(), 1U);
  EXPECT_EQ(out.commands[0], oi::start_command());
  EXPECT_FALSE(out.send_drive);
}

TEST(Controller, NotDrivingStopsOnceAtOnceThenRepeatsTheStopEvery16Ticks) {
  auto c = make(two_behaviours());
  c.step(frame_at(at(0ms)), at(0ms));  // driving at 200 mm/s
  const auto idle = mode_request(ModeRequest::idle);
  auto out = c.step(frame_at(at(15ms)), at(15ms), std::span(&idle, 1));
  EXPECT_TRUE(out.commands.contains_opcode(145));  // the stop right after driving
  std::vector<int> stop_ticks;
  for (int t = 2; t < 40; ++t) {
    const auto now = at(std::chrono::milliseconds(15 * t));
    out = c.step(frame_at(now, OiMode::passive), now);
    for (const auto& command : out.commands) {
      if (command.opcode() == 145) {
        EXPECT_EQ(command, drive_direct(DriveCommand::stop()));
        stop_ticks.push_back(t);
      }
    }
  }
  EXPECT_EQ(stop_ticks, (std::vector<int>{17, 33}));
}

ControlRequest locate_request(std::uint32_t ticket = 1) {
  ControlRequest r;
  r.kind = ControlRequest::Kind::locate;
  r.ticket = ticket;
  return r;
}

std::vector<std::vector<std::uint8_t>> song_commands(const ControlOutput& out) {
  std::vector<std::vector<std::uint8_t>> songs;
  for (const auto& command : out.commands)
    if (command.opcode() == 140 || command.opcode() == 141)
      songs.emplace_back(command.view().begin(), command.view().end());
  return songs;
}

TEST(Controller, LocateSingsOnceBesideTheDriveAndMovesNothing) {
  auto c = make(two_behaviours());
  const auto locate = locate_request(7);
  auto out = c.step(frame_at(at(0ms)), at(0ms), std::span(&locate, 1));
  ASSERT_EQ(out.replies.size(), 1U);
  EXPECT_EQ(out.replies.begin()->ticket, 7U);
  EXPECT_EQ(out.replies.begin()->refusal, Refusal::none);
  // The drive is the behaviours' as ever, and comes first; then song 3 defined and played.
  EXPECT_EQ(out.commands[0], drive_direct(DriveCommand::straight(200)));
  EXPECT_EQ(song_commands(out),
            (std::vector<std::vector<std::uint8_t>>{{140, 3, 2, 79, 16, 86, 24}, {141, 3}}));
  out = c.step(frame_at(at(15ms)), at(15ms));
  EXPECT_TRUE(song_commands(out).empty());  // once per request
}

TEST(Controller, LocateSingsInIdleTooAndTheWheelsStayStopped) {
  auto c = make(two_behaviours(), DaemonMode::idle);
  c.step(frame_at(at(0ms), OiMode::passive), at(0ms));
  const auto locate = locate_request();
  const auto out = c.step(frame_at(at(15ms), OiMode::passive), at(15ms), std::span(&locate, 1));
  EXPECT_EQ(song_commands(out).size(), 2U);
  EXPECT_FALSE(out.send_drive);
  for (const auto& command : out.commands) {
    if (command.opcode() == 145) {
      EXPECT_EQ(command, drive_direct(DriveCommand::stop()));
    }
  }
}

TEST(Controller, AtMostMaxRequestsPerTickAreAnswered) {
  auto c = make(two_behaviours());
  std::vector<ControlRequest> many(max_requests_per_tick + 4, mode_request(ModeRequest::automatic));
  const auto out = c.step(frame_at(at(0ms)), at(0ms), many);
  EXPECT_EQ(out.replies.size(), max_requests_per_tick);
}

TEST(Controller, TheSafetyFilterVetoesTheHighestPriorityToo) {
  std::vector<GuardedBehaviour> v;
  v.push_back(scripted("reckless", {{"left_mm_s", 200.0}, {"right_mm_s", 200.0}}));
  auto c = make(std::move(v));
  auto f = frame_at(at(0ms));
  f.cliff_front_right = true;
  const auto out = c.step(f, at(0ms));
  EXPECT_EQ(out.winner, 0);
  EXPECT_EQ(out.vetoed_by, Veto::cliff);
  EXPECT_TRUE(out.drive.is_stop());
  EXPECT_EQ(out.commands[0], drive_direct(DriveCommand::stop()));
}

TEST(Controller, AManualDriveIsFilteredLikeAnyProposal) {
  auto c = make({}, DaemonMode::manual);
  const auto drive = drive_for({150, 150}, 1s);
  auto f = frame_at(at(0ms));
  f.wheel_drop_left = true;
  f.oi_mode = OiMode::safe;
  const auto out = c.step(f, at(0ms), std::span(&drive, 1));
  EXPECT_TRUE(out.drive.is_stop());
}

}  // namespace
}  // namespace behave::core
