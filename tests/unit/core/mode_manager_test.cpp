// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The mode manager through every dock, Passive-drop and stale-stream transition.
#include "behave/core/mode_manager.hpp"

#include <gtest/gtest.h>

#include "support/core_fixtures.hpp"

namespace behave::core {
namespace {

using test::at;
using test::frame_at;
using namespace std::chrono_literals;

// One frame is evidence enough here, so each test is about one rule; the N-frame rule has
// tests of its own below.
ModePolicy one_frame_policy() {
  ModePolicy p;
  p.evidence_frames = 1;
  return p;
}

struct Rig {
  explicit Rig(ModePolicy policy = one_frame_policy(), DaemonMode start = DaemonMode::automatic)
      : modes(policy, start) {}
  ModeManager modes;
  EventList events;
  Refusal refusal = Refusal::none;  // of the last request
  ModeDecision update(const SensorFrame& f, TimePoint now, ModeRequest r = ModeRequest::none,
                      bool fresh = true) {
    events = {};
    refusal = modes.request(r, fresh && on_dock_contacts(f), now, events);
    return modes.update(f, fresh, now, events);
  }
};

SensorFrame on_dock(TimePoint now, OiMode mode = OiMode::passive) {
  auto f = frame_at(now, mode);
  f.charging_sources.home_base = true;
  return f;
}

TEST(ModeManager, AutoInSafeMayDrive) {
  Rig rig;
  const auto d = rig.update(frame_at(at(0ms)), at(0ms));
  EXPECT_TRUE(d.may_drive);
  EXPECT_TRUE(d.behaviours_run);
  EXPECT_EQ(d.oi_command, OiCommand::none);
}

TEST(ModeManager, AnOffRobotGetsStartThenSafe) {
  Rig rig;
  EXPECT_EQ(rig.update(frame_at(at(0ms), OiMode::off), at(0ms)).oi_command, OiCommand::start);
  const auto d = rig.update(frame_at(at(300ms), OiMode::passive), at(300ms));
  EXPECT_EQ(d.oi_command, OiCommand::safe);
  EXPECT_FALSE(d.may_drive);
}

TEST(ModeManager, ModeCommandsAreRetriedNoFasterThanTheRetryPeriod) {
  Rig rig;
  EXPECT_EQ(rig.update(frame_at(at(0ms), OiMode::passive), at(0ms)).oi_command, OiCommand::safe);
  EXPECT_EQ(rig.update(frame_at(at(100ms), OiMode::passive), at(100ms)).oi_command,
            OiCommand::none);
  EXPECT_EQ(rig.update(frame_at(at(260ms), OiMode::passive), at(260ms)).oi_command,
            OiCommand::safe);
}

TEST(ModeManager, FullModeByConfigIsWhatItSteersTo) {
  ModePolicy policy = one_frame_policy();
  policy.drive_mode = OiMode::full;
  ModeManager modes(policy, DaemonMode::automatic);
  EventList events;
  EXPECT_EQ(modes.update(frame_at(at(0ms), OiMode::safe), true, at(0ms), events).oi_command,
            OiCommand::full);
}

TEST(ModeManager, AfterACliffDropItReentersSafeAtOnce) {
  Rig rig;
  auto f = frame_at(at(0ms), OiMode::passive);
  f.cliff_front_left = true;
  const auto d = rig.update(f, at(0ms));
  EXPECT_EQ(d.oi_command, OiCommand::safe);
  EXPECT_TRUE(d.behaviours_run);
}

TEST(ModeManager, AfterAWheelDropItHoldsUntilTheWheelsAreDown) {
  Rig rig;
  auto dropped = frame_at(at(0ms), OiMode::passive);
  dropped.wheel_drop_left = true;
  auto d = rig.update(dropped, at(0ms));
  EXPECT_EQ(d.oi_command, OiCommand::none);
  EXPECT_FALSE(d.may_drive);
  EXPECT_TRUE(rig.events.contains(EventKind::safety_hold));
  d = rig.update(dropped, at(500ms));
  EXPECT_EQ(d.oi_command, OiCommand::none);
  EXPECT_EQ(rig.update(frame_at(at(600ms), OiMode::passive), at(600ms)).oi_command,
            OiCommand::safe);
}

TEST(ModeManager, PoweredContactsStopAtOnceAndReportDocked) {
  Rig rig;
  const auto d = rig.update(on_dock(at(0ms)), at(0ms));
  EXPECT_EQ(d.mode, DaemonMode::docked);
  EXPECT_FALSE(d.may_drive);
  EXPECT_FALSE(d.behaviours_run);
  EXPECT_EQ(d.oi_command, OiCommand::none);  // already Passive: nothing to send
  EXPECT_TRUE(rig.events.contains(EventKind::docked));
}

TEST(ModeManager, ContactsInFullModeAreAnsweredWithStartSoTheRobotCharges) {
  Rig rig;
  EXPECT_EQ(rig.update(on_dock(at(0ms), OiMode::full), at(0ms)).oi_command, OiCommand::start);
}

TEST(ModeManager, NeverSafeOrFullWhileChargingWithoutAnUndock) {
  Rig rig;
  for (int t = 0; t < 5000; t += 15) {
    auto f = on_dock(at(std::chrono::milliseconds(t)));
    f.charging_state = ChargingState::trickle;
    const auto request = t == 1500   ? ModeRequest::automatic
                         : t == 3000 ? ModeRequest::manual
                                     : ModeRequest::none;
    const auto d = rig.update(f, at(std::chrono::milliseconds(t)), request);
    if (request != ModeRequest::none) {
      EXPECT_EQ(rig.refusal, Refusal::docked_only_undock) << t;
    }
    EXPECT_NE(d.oi_command, OiCommand::safe) << t;
    EXPECT_NE(d.oi_command, OiCommand::full) << t;
    EXPECT_EQ(d.mode, DaemonMode::docked);
  }
}

TEST(ModeManager, LosingContactUnaskedResumesDocking) {
  Rig rig;
  rig.update(on_dock(at(0ms)), at(0ms));
  const auto d = rig.update(frame_at(at(15ms), OiMode::passive), at(15ms));
  EXPECT_TRUE(rig.events.contains(EventKind::contact_lost));
  EXPECT_EQ(d.mode, DaemonMode::automatic);
  EXPECT_EQ(d.oi_command, OiCommand::safe);
}

// On powered contacts the OI drops Safe back to Passive at once, so the back-off starts in
// Full and returns to Safe once the contacts are gone.
TEST(ModeManager, UndockBacksOffInFullWhileOnTheContactsThenInSafeThenGoesIdle) {
  Rig rig;
  rig.update(on_dock(at(0ms)), at(0ms));
  auto d = rig.update(on_dock(at(15ms)), at(15ms), ModeRequest::undock);
  EXPECT_EQ(d.mode, DaemonMode::undocking);
  EXPECT_EQ(d.oi_command, OiCommand::full);
  EXPECT_FALSE(d.may_drive);  // not yet in Full
  EXPECT_TRUE(d.undock_drive);
  EXPECT_LT(d.undock.forward_mm_s(), 0);
  d = rig.update(on_dock(at(30ms), OiMode::full), at(30ms));
  EXPECT_TRUE(d.may_drive);  // in Full on the contacts: backing off
  d = rig.update(frame_at(at(500ms), OiMode::full), at(500ms));  // off the contacts
  EXPECT_EQ(d.oi_command, OiCommand::safe);
  EXPECT_FALSE(d.may_drive);
  d = rig.update(frame_at(at(600ms)), at(600ms));  // in Safe
  EXPECT_TRUE(d.may_drive);
  EXPECT_TRUE(d.undock_drive);
  d = rig.update(frame_at(at(1600ms)), at(1600ms));
  EXPECT_EQ(d.mode, DaemonMode::idle);
  EXPECT_TRUE(rig.events.contains(EventKind::undocked));
  EXPECT_FALSE(rig.events.contains(EventKind::contact_lost));
}

TEST(ModeManager, IdleSendsTheRobotToPassiveAndDoesNotDrive) {
  Rig rig;
  const auto d = rig.update(frame_at(at(0ms)), at(0ms), ModeRequest::idle);
  EXPECT_EQ(d.mode, DaemonMode::idle);
  EXPECT_EQ(d.oi_command, OiCommand::start);
  EXPECT_FALSE(d.may_drive);
  EXPECT_FALSE(d.behaviours_run);
  EXPECT_TRUE(rig.events.contains(EventKind::mode_changed));
}

TEST(ModeManager, StaleSensorsDriveNothingAndCommandNothing) {
  Rig rig;
  const auto d =
      rig.update(frame_at(at(0ms), OiMode::passive), at(500ms), ModeRequest::none, false);
  EXPECT_FALSE(d.may_drive);
  EXPECT_EQ(d.oi_command, OiCommand::none);
}

TEST(ModeManager, ManualAndDockRequestsChangeTheMode) {
  Rig rig;
  EXPECT_EQ(rig.update(frame_at(at(0ms)), at(0ms), ModeRequest::manual).mode, DaemonMode::manual);
  EXPECT_EQ(rig.update(frame_at(at(15ms)), at(15ms), ModeRequest::dock).mode,
            DaemonMode::automatic);
}

TEST(ModeManager, UndockOffTheDockIsRefusedAndChangesNothing) {
  Rig rig;
  const auto d = rig.update(frame_at(at(0ms)), at(0ms), ModeRequest::undock);
  EXPECT_EQ(rig.refusal, Refusal::not_docked);
  EXPECT_EQ(d.mode, DaemonMode::automatic);
  EXPECT_FALSE(rig.events.contains(EventKind::mode_changed));
}

TEST(ModeManager, OnTheContactsBeforeDockedShowsOnlyUndockIsTaken) {
  Rig rig;  // the very tick the contacts appear: still auto, but the charge must not stop
  rig.update(on_dock(at(0ms)), at(0ms), ModeRequest::idle);
  EXPECT_EQ(rig.refusal, Refusal::docked_only_undock);
  rig.update(on_dock(at(15ms)), at(15ms), ModeRequest::undock);
  EXPECT_EQ(rig.refusal, Refusal::none);
  EXPECT_EQ(rig.modes.mode(), DaemonMode::undocking);
}

// --- The N-frame rule (default 3) and the return to the mode before docked.

TEST(ModeManagerEvidence, OneFrameOfContactsStopsAtOnceButDocksOnlyOnTheThird) {
  Rig rig(ModePolicy{});
  for (int t = 0; t < 4; ++t)
    rig.update(frame_at(at(std::chrono::milliseconds(15 * t))),
               at(std::chrono::milliseconds(15 * t)));
  auto d = rig.update(on_dock(at(60ms), OiMode::safe), at(60ms));
  EXPECT_FALSE(d.may_drive);  // stopping never waits
  EXPECT_EQ(d.mode, DaemonMode::automatic);
  EXPECT_EQ(d.oi_command, OiCommand::none);  // no mode command on one frame
  d = rig.update(on_dock(at(75ms), OiMode::safe), at(75ms));
  EXPECT_EQ(d.mode, DaemonMode::automatic);
  d = rig.update(on_dock(at(90ms), OiMode::safe), at(90ms));
  EXPECT_EQ(d.mode, DaemonMode::docked);
  EXPECT_TRUE(rig.events.contains(EventKind::docked));
}

TEST(ModeManagerEvidence, AnIdleRobotIsNotDockedByTwoForgedFrames) {
  Rig rig(ModePolicy{}, DaemonMode::idle);
  for (int t = 0; t < 3; ++t)
    rig.update(frame_at(at(std::chrono::milliseconds(15 * t)), OiMode::passive),
               at(std::chrono::milliseconds(15 * t)));
  rig.update(on_dock(at(45ms)), at(45ms));
  rig.update(on_dock(at(60ms)), at(60ms));
  const auto d = rig.update(frame_at(at(75ms), OiMode::passive), at(75ms));
  EXPECT_EQ(d.mode, DaemonMode::idle);
  EXPECT_FALSE(d.may_drive);
  EXPECT_FALSE(d.behaviours_run);
}

TEST(ModeManagerEvidence, AnOiModeCommandNeedsThreeFramesShowingTheMode) {
  Rig rig(ModePolicy{});
  // Safe for a while, then one frame says Passive: no Safe command on its strength.
  for (int t = 0; t < 4; ++t)
    rig.update(frame_at(at(std::chrono::milliseconds(15 * t))),
               at(std::chrono::milliseconds(15 * t)));
  auto d = rig.update(frame_at(at(60ms), OiMode::passive), at(60ms));
  EXPECT_EQ(d.oi_command, OiCommand::none);
  EXPECT_FALSE(d.may_drive);  // but the tick does not drive on it either
  d = rig.update(frame_at(at(75ms)), at(75ms));
  EXPECT_TRUE(d.may_drive);
  // Three frames of Passive in a row: now Safe is asked for.
  rig.update(frame_at(at(300ms), OiMode::passive), at(300ms));
  rig.update(frame_at(at(315ms), OiMode::passive), at(315ms));
  d = rig.update(frame_at(at(330ms), OiMode::passive), at(330ms));
  EXPECT_EQ(d.oi_command, OiCommand::safe);
}

// At start the link has sent Start and Safe with the stream request: the first frame that
// shows Safe is driven on, and nothing is commanded before three frames agree on a mode
// (a guess of Off would send Start, out of Safe).
TEST(ModeManagerEvidence, AtStartTheFirstFrameShowingSafeIsDrivenOn) {
  Rig rig(ModePolicy{});
  auto d = rig.update(frame_at(at(0ms), OiMode::passive), at(0ms));
  EXPECT_EQ(d.oi_command, OiCommand::none);
  EXPECT_FALSE(d.may_drive);
  d = rig.update(frame_at(at(15ms), OiMode::safe), at(15ms));
  EXPECT_TRUE(d.may_drive);
  EXPECT_EQ(d.oi_command, OiCommand::none);
}

TEST(ModeManagerEvidence, AtStartNothingIsCommandedUntilThreeFramesAgreeOnTheMode) {
  Rig rig(ModePolicy{});
  EXPECT_EQ(rig.update(frame_at(at(0ms), OiMode::passive), at(0ms)).oi_command, OiCommand::none);
  EXPECT_EQ(rig.update(frame_at(at(15ms), OiMode::passive), at(15ms)).oi_command, OiCommand::none);
  EXPECT_EQ(rig.update(frame_at(at(30ms), OiMode::passive), at(30ms)).oi_command, OiCommand::safe);
}

TEST(ModeManagerEvidence, AWheelDropHoldsAtOnceAndReleasesAfterThreeFramesDown) {
  Rig rig(ModePolicy{});
  for (int t = 0; t < 4; ++t)
    rig.update(frame_at(at(std::chrono::milliseconds(15 * t)), OiMode::passive),
               at(std::chrono::milliseconds(15 * t)));
  auto dropped = frame_at(at(60ms), OiMode::passive);
  dropped.wheel_drop_left = true;
  for (int i = 0; i < 3; ++i) {
    dropped.stamp = at(std::chrono::milliseconds(60 + 15 * i));
    rig.update(dropped, dropped.stamp);
  }
  EXPECT_EQ(rig.update(frame_at(at(400ms), OiMode::passive), at(400ms)).oi_command,
            OiCommand::none);
  EXPECT_EQ(rig.update(frame_at(at(415ms), OiMode::passive), at(415ms)).oi_command,
            OiCommand::none);
  EXPECT_EQ(rig.update(frame_at(at(430ms), OiMode::passive), at(430ms)).oi_command,
            OiCommand::safe);
}

void dock_from(Rig& rig, OiMode mode) {
  for (int t = 0; t < 3; ++t)
    rig.update(frame_at(at(std::chrono::milliseconds(15 * t)), mode),
               at(std::chrono::milliseconds(15 * t)));
  for (int t = 3; t < 6; ++t)
    rig.update(on_dock(at(std::chrono::milliseconds(15 * t))),
               at(std::chrono::milliseconds(15 * t)));
  ASSERT_EQ(rig.modes.mode(), DaemonMode::docked);
}

TEST(ModeManagerEvidence, ContactLostGoesBackToIdleWhenItWasIdle) {
  Rig rig(ModePolicy{}, DaemonMode::idle);
  dock_from(rig, OiMode::passive);
  ModeDecision d;
  for (int t = 6; t < 10; ++t)
    d = rig.update(frame_at(at(std::chrono::milliseconds(15 * t)), OiMode::passive),
                   at(std::chrono::milliseconds(15 * t)));
  EXPECT_EQ(d.mode, DaemonMode::idle);
  EXPECT_FALSE(d.may_drive);
  EXPECT_FALSE(d.behaviours_run);
  EXPECT_NE(d.oi_command, OiCommand::safe);
}

TEST(ModeManagerEvidence, ContactLostGoesBackToAutoSoDockingResumes) {
  Rig rig(ModePolicy{});
  dock_from(rig, OiMode::safe);
  rig.update(frame_at(at(90ms), OiMode::passive), at(90ms));
  EXPECT_EQ(rig.modes.mode(), DaemonMode::docked);  // one frame off the contacts: still docked
  rig.update(frame_at(at(105ms), OiMode::passive), at(105ms));
  const auto d = rig.update(frame_at(at(120ms), OiMode::passive), at(120ms));
  EXPECT_EQ(d.mode, DaemonMode::automatic);
  EXPECT_TRUE(rig.events.contains(EventKind::contact_lost));
}

}  // namespace
}  // namespace behave::core
