// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../../plugins/wall_following/pid.hpp"
#include "behave/geometry.hpp"
#include "support/plugin_rig.hpp"

namespace behave {
namespace {

using test::PluginRig;
using namespace std::chrono_literals;

SensorFrame side_signal(std::uint16_t right, std::uint16_t left = 0) {
  auto f = test::frame_at(TimePoint{});
  f.light_bump_right_signal = right;
  f.light_bump_left_signal = left;
  return f;
}

TEST(Pid, ProportionalIntegralAndDerivativeOnTheMeasurement) {
  plugins::Pid pid({2.0, 1.0, 0.5, 10.0, 100.0});
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0, 0.1), 2.0 + 0.1);  // no derivative on the first call
  // The setpoint jumps: no derivative kick, only P and I change.
  const double out = pid.update(5.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(out, 2.0 * 5.0 + 1.0 * (0.1 + 0.5));
  // The measurement moves by +1 in 0.1 s: the derivative opposes it by kd * 10.
  EXPECT_DOUBLE_EQ(pid.update(5.0, 1.0, 0.1), 2.0 * 4.0 + 1.0 * (0.6 + 0.4) - 0.5 * 10.0);
}

TEST(Pid, OutputAndIntegralAreClampedAndResetClearsThem) {
  plugins::Pid pid({1.0, 1.0, 0.0, 0.5, 2.0});
  for (int i = 0; i < 100; ++i)
    pid.update(100.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.5);
  EXPECT_DOUBLE_EQ(pid.update(100.0, 0.0, 0.1), 2.0);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
}

TEST(Pid, ClosedLoopOnAToyPlantSettlesAtTheSetpoint) {
  plugins::Pid pid({2.0, 1.0, 0.1, 5.0, 10.0});
  double y = 0.0;  // a first-order plant: dy/dt = u - y
  for (int i = 0; i < 2000; ++i)
    y += (pid.update(1.0, y, 0.01) - y) * 0.01;
  EXPECT_NEAR(y, 1.0, 0.01);
}

// A wall that comes and goes ahead and beside, in frames the robot sent 15 ms apart: decided
// at ticks woken 15 ms apart, and at ticks woken early, late, and once 9 ms late and then
// 6 ms after that (a loaded host), they give the same wheel speeds, as the replay into
// behaved found they must (its measured periods jitter; the lockstep's do not).
TEST(WallFollowing, TheHostsWakeJitterDoesNotReachTheWheels) {
  std::vector<SensorFrame> frames;
  for (int i = 0; i < 60; ++i) {
    auto f = side_signal(static_cast<std::uint16_t>(700 + 300 * std::sin(i * 0.3)));
    f.light_bump_centre_left_signal = static_cast<std::uint16_t>(i % 20 < 10 ? 400 + 40 * i : 0);
    f.stamp = TimePoint(100s + i * 15ms);
    frames.push_back(f);
  }
  PluginRig steady("wall_following");
  std::vector<DriveCommand> expected;
  for (const auto& f : frames)
    expected.push_back(steady.step(f).value().drive);
  const std::vector<std::vector<std::chrono::nanoseconds>> wakes = {
      {14'400us}, {15'600us}, {15ms, 24ms, 6ms, 15ms, 14ms, 16ms}};
  for (const auto& periods : wakes) {
    PluginRig woken("wall_following");
    for (std::size_t i = 0; i < frames.size(); ++i) {
      woken.tick_every(periods[i % periods.size()]);
      const auto got = woken.step(frames[i]).value().drive;
      EXPECT_EQ(got.left_mm_s, expected[i].left_mm_s) << "tick " << i;
      EXPECT_EQ(got.right_mm_s, expected[i].right_mm_s) << "tick " << i;
    }
  }
}

// Out of the running set for two seconds (idle, then auto again), the follower's first rate
// is not taken over the pause: it steers as it does after a pause of no time at all.
TEST(WallFollowing, APauseOutOfTheRunningSetIsNoRatesInterval) {
  std::vector<DriveCommand> first_after;
  for (const auto pause : {0s, 2s}) {
    PluginRig rig("wall_following");
    for (int i = 0; i < 20; ++i)
      rig.step(side_signal(700));
    rig.deactivate();
    rig.advance(pause);
    rig.activate();
    rig.step(side_signal(400));
    first_after.push_back(rig.step(side_signal(300)).value().drive);
  }
  EXPECT_EQ(first_after[0].left_mm_s, first_after[1].left_mm_s);
  EXPECT_EQ(first_after[0].right_mm_s, first_after[1].right_mm_s);
}

TEST(WallFollowing, TurnsTowardsAFarWallAndAwayFromANearOneOnTheRight) {
  PluginRig far_rig("wall_following");
  const auto toward = far_rig.step(side_signal(200));
  ASSERT_TRUE(toward);
  EXPECT_EQ(toward.value().action.view(), "follow_wall");
  EXPECT_LT(toward.value().drive.turn_rate_rad_s(), 0);  // clockwise, to the right wall
  PluginRig near_rig("wall_following");
  EXPECT_GT(near_rig.step(side_signal(2000)).value().drive.turn_rate_rad_s(), 0);
}

TEST(WallFollowing, TheLeftSideMirrorsTheRight) {
  PluginRig rig("wall_following", {{"side", std::string("left")}});
  EXPECT_GT(rig.step(side_signal(0, 200)).value().drive.turn_rate_rad_s(), 0);  // counter-clockwise
}

TEST(WallFollowing, AWallAheadTurnsAwayFromTheFollowedSide) {
  PluginRig rig("wall_following");
  auto f = side_signal(700);
  f.light_bump_centre_left_signal = 1500;
  const auto p = rig.step(f);
  EXPECT_EQ(p.value().action.view(), "turn_from_wall");
  EXPECT_GT(p.value().drive.turn_rate_rad_s(), 0);
}

// On the robot the clock is the board's uptime, far from 0: "no wall for seek_after_s" and
// "following for leave_after_s" count from the behaviour's first step, not from the epoch
// (the lockstep runner's clock once started at 0 and hid this; the replay round trip found it).
TEST(WallFollowing, ItsTimersCountFromItsFirstStepNotFromTheClocksEpoch) {
  PluginRig rig("wall_following", {{"seek_after_s", 2.0}, {"leave_after_s", 3.0}});
  rig.advance(std::chrono::hours(24));  // a board up for a day
  std::optional<Proposal> p;
  for (int i = 0; i < 100; ++i)
    p = rig.step(side_signal(0));                     // 1.5 s, never a wall
  EXPECT_EQ(p.value().action.view(), "follow_wall");  // not seeking yet
  for (int i = 0; i < 40; ++i)
    p = rig.step(side_signal(0));
  EXPECT_EQ(p.value().action.view(), "seek_wall");  // 2.1 s after its first step
  PluginRig following("wall_following", {{"leave_after_s", 3.0}});
  following.advance(std::chrono::hours(24));
  for (int i = 0; i < 100; ++i)  // a wall at the set distance from the first step, 1.5 s
    p = following.step(side_signal(700));
  EXPECT_EQ(p.value().action.view(), "follow_wall");  // it does not leave the first wall at once
}

TEST(WallFollowing, SeeksStraightAheadWhenNoWallIsSeenForLong) {
  PluginRig rig("wall_following", {{"seek_after_s", 2.0}});
  rig.step(side_signal(100));  // a wall glimpsed, never near (a near one would be rounded)
  std::optional<Proposal> p;
  for (int i = 0; i < 100; ++i)
    p = rig.step(side_signal(0));  // 1.5 s without a wall
  EXPECT_EQ(p.value().action.view(), "follow_wall");
  for (int i = 0; i < 40; ++i)
    p = rig.step(side_signal(0));
  EXPECT_EQ(p.value().action.view(), "seek_wall");
  EXPECT_TRUE(p.value().drive.left_mm_s == p.value().drive.right_mm_s &&
              p.value().drive.left_mm_s > 0);
}

TEST(WallFollowing, TurningBackAndForthIsBrokenByAnEscapeTurn) {
  PluginRig rig("wall_following");
  std::optional<Proposal> p;
  bool escaped = false;
  for (int i = 0; i < 200 && !escaped; ++i) {
    p = rig.step(side_signal(i % 6 < 3 ? 3000 : 0));  // too near, too far, near, far ...
    escaped = p.value().action.view() == "escape_corner";
  }
  EXPECT_TRUE(escaped);
  EXPECT_GT(p.value().drive.turn_rate_rad_s(), 0);  // away from the right wall
}

TEST(WallFollowing, AWallCloseAheadTurnsOnTheSpot) {
  PluginRig rig("wall_following");
  auto f = side_signal(700);
  f.light_bump_centre_right_signal = 2500;  // about 20 mm ahead
  const auto p = rig.step(f);
  EXPECT_EQ(p.value().action.view(), "turn_from_wall");
  EXPECT_EQ(p.value().drive.forward_mm_s(), 0.0);
  EXPECT_GT(p.value().drive.turn_rate_rad_s(), 0);
}

TEST(WallFollowing, WallsCloseOnBothSidesTurnOnTheSpotAwayFromTheFollowedOne) {
  PluginRig rig("wall_following");
  const auto p = rig.step(side_signal(700, 900));  // the far (left) wall is close too
  EXPECT_EQ(p.value().action.view(), "turn_in_narrows");
  EXPECT_EQ(p.value().drive.forward_mm_s(), 0.0);
  EXPECT_GT(p.value().drive.turn_rate_rad_s(), 0);
}

// Encoders that follow the proposed wheel speeds, so the behaviour's odometry moves.
struct Wheels {
  double left_mm = 0, right_mm = 0;
  SensorFrame frame(SensorFrame f) const {
    f.left_encoder_counts = test::encoder_counts(left_mm);
    f.right_encoder_counts = test::encoder_counts(right_mm);
    return f;
  }
  void drive(const std::optional<Proposal>& p) {
    if (!p) return;
    left_mm += p.value().drive.left_mm_s * 0.015;
    right_mm += p.value().drive.right_mm_s * 0.015;
  }
  double heading_deg() const {
    return (right_mm - left_mm) / create2::wheelbase_mm * 180.0 / std::numbers::pi;
  }
};

// Met while seeking (no wall beside it), a cliff is taken for a wall ahead: turn along its
// edge and a little away (cliff_clear_deg, 20), then seek.
TEST(WallFollowing, ACliffMetWhileSeekingIsTakenForAWallAheadFromTheHeadingItWasHitAt) {
  PluginRig rig("wall_following", {{"seek_after_s", 0.5}});
  Wheels wheels;
  std::optional<Proposal> p;
  for (int i = 0; i < 60; ++i)
    p = rig.step(wheels.frame(side_signal(0)));
  ASSERT_EQ(p.value().action.view(), "seek_wall");
  auto cliff = side_signal(0);
  cliff.cliff_front_left = true;
  rig.step(wheels.frame(cliff), true);  // obstacle avoidance takes over ...
  wheels.left_mm -= 20;                 // ... and turns the robot about 10° CCW
  wheels.right_mm += 20;
  rig.step(wheels.frame(side_signal(0)), true);
  rig.step(wheels.frame(side_signal(0)));  // back in control, and it won that tick
  p = rig.step(wheels.frame(side_signal(0)));
  EXPECT_EQ(p.value().action.view(), "turn_along_cliff");
  EXPECT_GT(p.value().drive.turn_rate_rad_s(), 0);  // to 110° CCW of the heading at the cliff
  for (int i = 0; i < 400 && p.value().action.view() == "turn_along_cliff"; ++i) {
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0)));
  }
  EXPECT_EQ(p.value().action.view(), "seek_wall");
  EXPECT_NEAR(wheels.heading_deg(), 110.0, 5.0);
}

// A wall followed into a drop ends there: once back in control, turn round (away from the
// wall) and follow it back the other way, with the wall now on the left.
TEST(WallFollowing, AWallThatEndsInADropIsFollowedBackOnTheOtherSide) {
  PluginRig rig("wall_following");
  Wheels wheels;
  rig.step(wheels.frame(side_signal(700)));
  auto cliff = side_signal(700);
  cliff.cliff_front_right = true;
  rig.step(wheels.frame(cliff), true);
  rig.step(wheels.frame(side_signal(700)), true);
  rig.step(wheels.frame(side_signal(700)));
  auto p = rig.step(wheels.frame(side_signal(700)));
  ASSERT_EQ(p.value().action.view(), "reverse_along_wall");
  EXPECT_GT(p.value().drive.turn_rate_rad_s(), 0);  // counter-clockwise: away from the wall
  for (int i = 0; i < 400 && p.value().action.view() == "reverse_along_wall"; ++i) {
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0, 700)));
  }
  EXPECT_NEAR(wheels.heading_deg(), 180.0, 8.0);
  // The wall on the left, a little far: it turns towards it, counter-clockwise.
  p = rig.step(wheels.frame(side_signal(0, 200)));
  EXPECT_EQ(p.value().action.view(), "follow_wall");
  EXPECT_GT(p.value().drive.turn_rate_rad_s(), 0);
}

// Along a wall on the right for 9 s, then three bumps: how far the escape after them turns.
void escape_a_corner(PluginRig& rig, Wheels& wheels, double& turned_deg) {
  std::optional<Proposal> p;
  for (int i = 0; i < 600; ++i) {  // 9 s along the wall, about 2.7 m
    p = rig.step(wheels.frame(side_signal(700)));
    wheels.drive(p);
  }
  const double along_deg = wheels.heading_deg();
  auto bumped = side_signal(700);
  bumped.bump_right = true;
  for (int bump = 0; bump < 3; ++bump) {  // obstacle avoidance takes each bump
    rig.step(wheels.frame(bumped), true);
    rig.step(wheels.frame(side_signal(700)), true);
  }
  rig.step(wheels.frame(side_signal(700)));  // back in control, and it won that tick
  p = rig.step(wheels.frame(side_signal(700)));
  ASSERT_EQ(p.value().action.view(), "leave_wall");
  for (int i = 0; i < 400 && p.value().action.view() == "leave_wall"; ++i) {
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0)));
  }
  EXPECT_EQ(p.value().action.view(), "seek_wall");
  turned_deg = wheels.heading_deg() - along_deg;
}

// Three bumps in a corner: the escape turns away from the wall towards ground the path has
// not covered, as leaving a wall does. A fixed 150° turned the robot back over the wall it
// came along: in a pocket between a wall and a cot's leg it went round the corner beside it
// and into the pocket again, until the trial ran out (nursery, bench/RESULTS.md session 18).
TEST(WallFollowing, ACornerEscapeTurnsTowardsGroundNotCoveredNotBackAlongTheWall) {
  PluginRig rig("wall_following");
  Wheels wheels;
  double turned_deg = 0.0;
  escape_a_corner(rig, wheels, turned_deg);
  EXPECT_GE(turned_deg, 55.0);   // away from the wall (counter-clockwise), at least leave_min_deg
  EXPECT_LE(turned_deg, 120.0);  // and not back over the path it came along
}

// A corner_escape_deg under leave_min_deg is the turn itself (the draw's range is never empty).
TEST(WallFollowing, ACornerEscapeBelowTheLeavesLeastTurnsThatFar) {
  PluginRig rig("wall_following", {{"corner_escape_deg", 30.0}});
  Wheels wheels;
  double turned_deg = 0.0;
  escape_a_corner(rig, wheels, turned_deg);
  EXPECT_NEAR(turned_deg, 30.0, 4.0);
}

// The wall ends beside the robot (a door jamb): it drives on past the end, then arcs round
// it at round_radius_mm and round_mm_s, not spinning on the spot, until the wall is back.
// (With through_deg 0: no doorway is gone straight through.)
TEST(WallFollowing, TheEndOfAWallIsRoundedOnAnArc) {
  PluginRig rig("wall_following", {{"through_deg", 0.0}});
  Wheels wheels;
  for (int i = 0; i < 10; ++i)
    rig.step(wheels.frame(side_signal(700)));
  auto p = rig.step(wheels.frame(side_signal(0)));
  for (int i = 0; i < 10 && p.value().action.view() != "round_corner"; ++i) {
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0)));  // the filtered signal fading
  }
  ASSERT_EQ(p.value().action.view(), "round_corner");
  EXPECT_DOUBLE_EQ(p.value().drive.turn_rate_rad_s(), 0.0);  // on past the end first
  for (int i = 0; i < 60 && p.value().drive.turn_rate_rad_s() == 0.0; ++i) {
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0)));
  }
  EXPECT_EQ(p.value().action.view(), "round_corner");
  EXPECT_NEAR(p.value().drive.forward_mm_s(), 150.0, 1e-9);
  EXPECT_NEAR(p.value().drive.turn_rate_rad_s(), -150.0 / 240.0, 1e-9);  // clockwise
  // Half way round (a jamb's other face) the wall is back, and it follows again.
  for (int i = 0; i < 1000 && wheels.heading_deg() > -180.0; ++i) {
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0)));
    ASSERT_EQ(p.value().action.view(), "round_corner") << "at " << wheels.heading_deg() << "°";
  }
  p = rig.step(wheels.frame(side_signal(600)));
  EXPECT_EQ(p.value().action.view(), "follow_wall");
}

// Follows a wall on the right along +x, loses it, and rounds its end until `done` says so
// or the rounding has turned 200°; the last proposal.
template <typename Done>
std::optional<Proposal> round_a_walls_end(PluginRig& rig, Wheels& wheels, Done done) {
  std::optional<Proposal> p;
  for (int i = 0; i < 10; ++i) {
    p = rig.step(wheels.frame(side_signal(700)));
    wheels.drive(p);
  }
  const double from_deg = wheels.heading_deg();
  for (int i = 0; i < 2000 && from_deg - wheels.heading_deg() < 200.0; ++i) {
    p = rig.step(wheels.frame(side_signal(0)));
    if (done(p)) break;
    wheels.drive(p);
  }
  return p;
}
bool through(const std::optional<Proposal>& p) {
  return p && p.value().action.view() == "through_doorway";
}
// Nothing beside, a wall close ahead: the end of a crossing.
SensorFrame wall_ahead() {
  auto f = side_signal(0);
  f.light_bump_centre_left_signal = f.light_bump_centre_right_signal = 900;
  return f;
}

// A wall's end rounded a quarter turn with nothing in sight is a doorway (or a partition's
// end): the first time, it goes straight on through, across what lies beyond, rather than
// round into the wall on the other side.
TEST(WallFollowing, ADoorwayIsGoneStraightThroughAfterAQuarterTurnRound) {
  PluginRig rig("wall_following");
  Wheels wheels;
  auto p = round_a_walls_end(rig, wheels, through);
  ASSERT_TRUE(through(p)) << "still " << p.value().action.view() << " at " << wheels.heading_deg()
                          << "°";
  EXPECT_NEAR(wheels.heading_deg(), -90.0, 3.0);  // a quarter turn clockwise: into the door
  EXPECT_DOUBLE_EQ(p.value().drive.turn_rate_rad_s(), 0.0);
  EXPECT_NEAR(p.value().drive.forward_mm_s(), 300.0, 1e-9);
  for (int i = 0; i < 200; ++i) {  // 900 mm across the room beyond, until a wall
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0)));
    ASSERT_EQ(p.value().drive.turn_rate_rad_s(), 0.0) << "step " << i;
  }
  p = rig.step(wheels.frame(wall_ahead()));
  EXPECT_EQ(p.value().action.view(), "turn_from_wall");
}

// Something ahead within passage_mm (600) of the doorway (a bed beside the door) makes the
// room beyond a passage: turning away from the followed side there would lead back out
// through the doorway, so it stops, turns on the spot the other way, along the passage, as
// the rounding would have gone (a quarter turn and 15° more: towards the wall rounded), and
// seeks along it.
TEST(WallFollowing, ACrossingStoppedShortTurnsIntoThePassageTowardsTheFollowedSide) {
  PluginRig rig("wall_following");
  Wheels wheels;
  auto p = round_a_walls_end(rig, wheels, through);
  ASSERT_TRUE(through(p));
  for (int i = 0; i < 60; ++i) {  // 270 mm beyond the doorway
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0)));
  }
  p = rig.step(wheels.frame(wall_ahead()));
  EXPECT_EQ(p.value().action.view(), "turn_into_passage");  // a stop first
  EXPECT_DOUBLE_EQ(p.value().drive.left_mm_s, 0.0);
  EXPECT_DOUBLE_EQ(p.value().drive.right_mm_s, 0.0);
  wheels.drive(p);
  p = rig.step(wheels.frame(side_signal(0)));
  EXPECT_EQ(p.value().action.view(), "turn_into_passage");
  EXPECT_LT(p.value().drive.turn_rate_rad_s(), 0.0);  // clockwise: the right side followed
  EXPECT_DOUBLE_EQ(p.value().drive.forward_mm_s(), 0.0);
  for (int i = 0; i < 400 && p.value().action.view() == "turn_into_passage"; ++i) {
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0)));
  }
  EXPECT_NEAR(wheels.heading_deg(), -90.0 - 105.0, 3.0);
  EXPECT_EQ(p.value().action.view(), "seek_wall");
  EXPECT_DOUBLE_EQ(p.value().drive.turn_rate_rad_s(), 0.0);
}

// passage_mm 0: every crossing that meets a wall turns away from the followed side.
TEST(WallFollowing, WithPassageMmZeroACrossingStoppedShortTurnsFromTheWall) {
  PluginRig rig("wall_following", {{"passage_mm", 0.0}});
  Wheels wheels;
  auto p = round_a_walls_end(rig, wheels, through);
  ASSERT_TRUE(through(p));
  wheels.drive(p);
  p = rig.step(wheels.frame(wall_ahead()));
  EXPECT_EQ(p.value().action.view(), "turn_from_wall");
}

// Back at a doorway it went through (here from the same side; odometry a few centimetres
// off), it rounds the jamb as it did before doorways were crossed: once through each is
// enough, and crossing back and forth between the same rooms would be a loop.
TEST(WallFollowing, ADoorwayGoneThroughBeforeIsRoundedAsAWallsEnd) {
  PluginRig rig("wall_following");
  Wheels wheels;
  ASSERT_TRUE(through(round_a_walls_end(rig, wheels, through)));
  // Back to where the wall was first lost, heading along it again, in moves odometry takes
  // exactly: turn on the spot, straight, turn on the spot.
  const double quarter_mm = std::numbers::pi / 4.0 * create2::wheelbase_mm;
  wheels.left_mm -= quarter_mm;  // to face +x
  wheels.right_mm += quarter_mm;
  rig.step(wheels.frame(side_signal(0)));
  ASSERT_NEAR(wheels.heading_deg(), 0.0, 3.0);
  for (const auto& [left_mm, right_mm] :
       {std::pair{-380.0, -380.0}, std::pair{-quarter_mm, quarter_mm}, std::pair{240.0, 240.0},
        std::pair{quarter_mm, -quarter_mm}}) {
    wheels.left_mm += left_mm;
    wheels.right_mm += right_mm;
    rig.step(wheels.frame(side_signal(0)));
  }
  const auto p = round_a_walls_end(rig, wheels, through);
  EXPECT_FALSE(through(p));
  EXPECT_EQ(p.value().action.view(), "round_corner");
  EXPECT_LT(wheels.heading_deg(), -190.0);  // on round, past the quarter turn
}

// Off, every wall's end is rounded.
TEST(WallFollowing, WithThroughDegZeroNoDoorwayIsGoneThrough) {
  PluginRig rig("wall_following", {{"through_deg", 0.0}});
  Wheels wheels;
  const auto p = round_a_walls_end(rig, wheels, through);
  EXPECT_EQ(p.value().action.view(), "round_corner");
}

TEST(WallFollowing, BumpsComingFastLeaveTheCornerOnceBackInControl) {
  PluginRig rig("wall_following");
  auto bumped = side_signal(700);
  bumped.bump_left = true;
  std::optional<Proposal> p;
  for (int hit = 0; hit < 3; ++hit) {
    p = rig.step(side_signal(700));
    EXPECT_NE(p.value().action.view(), "leave_wall");
    for (int i = 0; i < 10; ++i)
      rig.step(bumped, true);  // obstacle avoidance backs off and turns
    for (int i = 0; i < 60; ++i)
      rig.step(side_signal(700), true);
  }
  rig.step(side_signal(700));
  p = rig.step(side_signal(700));
  EXPECT_EQ(p.value().action.view(), "leave_wall");
  EXPECT_GT(p.value().drive.turn_rate_rad_s(), 0);  // away from the right wall
}

TEST(WallFollowing, OnceRoundAnIslandItLeavesIt) {
  PluginRig rig("wall_following");
  Wheels wheels;
  // Round a 700 mm-radius island clockwise (the wall on the right) at 200 mm/s.
  const double v = 200, omega = -200.0 / 700.0;
  double travelled_mm = 0;
  std::optional<Proposal> p;
  while (travelled_mm < 5000) {
    p = rig.step(wheels.frame(side_signal(700)));
    ASSERT_TRUE(p) << "no proposal after " << travelled_mm << " mm";
    if (p.value().action.view() == "leave_wall") break;
    wheels.left_mm += (v - omega * create2::wheelbase_mm / 2) * 0.015;
    wheels.right_mm += (v + omega * create2::wheelbase_mm / 2) * 0.015;
    travelled_mm += v * 0.015;
  }
  EXPECT_EQ(p.value().action.view(), "leave_wall");
  // Back within island_closes_mm (400) of where it started following, and not before.
  const double round_mm = 2 * std::numbers::pi * 700;
  EXPECT_GT(travelled_mm, round_mm - 450);
  EXPECT_LT(travelled_mm, round_mm);
}

// Round something that is no circle (the path ends 800 mm out from where it began, as a
// table and its chairs, or odometry that drifted, would make it): a full turn towards the
// wall is an island all the same.
TEST(WallFollowing, AFullTurnTowardsTheWallIsAnIslandWhereverThePathEnds) {
  PluginRig rig("wall_following");
  Wheels wheels;
  const double v = 200;
  double travelled_mm = 0, turned_rad = 0;
  std::optional<Proposal> p;
  while (turned_rad < 2.2 * std::numbers::pi) {
    p = rig.step(wheels.frame(side_signal(700)));
    ASSERT_TRUE(p);
    if (p.value().action.view() == "leave_wall") break;
    const double radius = 700.0 + 800.0 * turned_rad / (2 * std::numbers::pi);  // a spiral
    const double omega = -v / radius;
    wheels.left_mm += (v - omega * create2::wheelbase_mm / 2) * 0.015;
    wheels.right_mm += (v + omega * create2::wheelbase_mm / 2) * 0.015;
    travelled_mm += v * 0.015;
    turned_rad += -omega * 0.015;
  }
  EXPECT_EQ(p.value().action.view(), "leave_wall");
  EXPECT_GT(turned_rad, 0.85 * 2 * std::numbers::pi);
  EXPECT_LT(turned_rad, 2 * std::numbers::pi);
}

// A pocket between a wall and a sofa: the robot came down the wall on its right, turned at
// the pocket's end and came back up the sofa's face. Leaving as it rounds the sofa's end,
// away from the sofa is back to the wall it came down (which would lead into the pocket
// again); it turns on round the end instead, towards open ground.
TEST(WallFollowing, LeavingAsItRoundsAWallsEndItTurnsOnRoundRatherThanBackToAWallItHeld) {
  PluginRig rig("wall_following", {{"leave_after_s", 4.0}});
  Wheels wheels;
  const auto started = rig.now();
  std::optional<Proposal> p;
  for (int i = 0; i < 150; ++i) {  // down the wall (on the right, along +x): it is marked
    p = rig.step(wheels.frame(side_signal(700)));
    wheels.drive(p);
  }
  const double quarter_mm = std::numbers::pi / 4.0 * create2::wheelbase_mm;
  for (const auto& [left_mm, right_mm] :
       {std::pair{-quarter_mm, quarter_mm}, std::pair{400.0, 400.0},
        std::pair{-quarter_mm, quarter_mm}}) {
    wheels.left_mm += left_mm;  // the pocket's end: round to face back, 400 mm over
    wheels.right_mm += right_mm;
    rig.step(wheels.frame(side_signal(700)));
  }
  ASSERT_NEAR(wheels.heading_deg(), 180.0, 1.0);
  while (rig.now() - started < 3700ms) {  // up the sofa's face, on the right again
    p = rig.step(wheels.frame(side_signal(700)));
    wheels.drive(p);
  }
  for (int i = 0; i < 100 && p.value().action.view() != "leave_wall"; ++i) {
    wheels.drive(p);
    p = rig.step(wheels.frame(side_signal(0)));  // the sofa's end
  }
  ASSERT_EQ(p.value().action.view(), "leave_wall");
  EXPECT_LT(p.value().drive.turn_rate_rad_s(), 0.0);  // clockwise: on round, towards the right
}

TEST(WallFollowing, TurningForALostWallThatNeverComesBackGivesWayToSeeking) {
  PluginRig rig("wall_following");
  Wheels wheels;
  std::optional<Proposal> p;
  for (int i = 0; i < 2000; ++i) {
    p = rig.step(wheels.frame(side_signal(100)));  // a glimpse, never near
    ASSERT_TRUE(p) << "no proposal at step " << i;
    if (p.value().action.view() == "seek_wall") break;
    wheels.drive(p);
  }
  EXPECT_EQ(p.value().action.view(), "seek_wall");
  EXPECT_LT(wheels.heading_deg(), -250.0);  // most of a clockwise turn first
}

TEST(WallFollowing, RefusesAnUnknownSide) {
  PluginRig rig("wall_following", {{"side", std::string("up")}});
  EXPECT_FALSE(rig.status());
}

}  // namespace
}  // namespace behave
