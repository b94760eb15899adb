// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// What the behaviours remember of where the robot has been: the visit map, the turn
// history, the trail and the doorways gone through (plugins/common).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "../../plugins/common/doorways.hpp"
#include "../../plugins/common/trail.hpp"
#include "../../plugins/common/turn_history.hpp"
#include "../../plugins/common/visit_map.hpp"
#include "../../plugins/common/wall_marks.hpp"

namespace behave::plugins {
namespace {

constexpr double pi = std::numbers::pi;

TEST(VisitMap, SamplesThePathEveryCellDrivenNotEveryCall) {
  VisitMap map(400.0);
  for (int i = 0; i < 100; ++i)
    map.visit(10.0 * (i % 3), 0.0);  // jitter on one spot
  EXPECT_EQ(map.samples(), 1U);
  map.visit(450.0, 0.0);
  EXPECT_EQ(map.samples(), 2U);
  EXPECT_EQ(map.visits(0.0, 0.0), 1);
  EXPECT_EQ(map.visits(450.0, 0.0), 1);
  EXPECT_EQ(map.visits(2000.0, 0.0), 0);
}

// Twice along the same 8 m: the second time every sample falls where it had been.
TEST(VisitMap, GoingOverTheSameGroundAgainIsARevisitNewGroundIsNot) {
  VisitMap map(400.0);
  for (double x = 0; x <= 8000; x += 100)
    map.visit(x, 0.0);
  EXPECT_DOUBLE_EQ(map.revisit_share(), 0.0);
  for (double x = 8000; x >= 0; x -= 100)
    map.visit(x, 0.0);
  EXPECT_DOUBLE_EQ(map.revisit_share(), 1.0);
  for (double y = 400; y <= 8000; y += 100)
    map.visit(0.0, y);
  EXPECT_DOUBLE_EQ(map.revisit_share(), 0.0);
}

TEST(VisitMap, KnownAlongARayCountsTheVisitsThatWay) {
  VisitMap map(400.0);
  for (double x = 0; x <= 3000; x += 100)
    map.visit(x, 0.0);
  EXPECT_GT(map.known_along(0, 0, 0.0, 2400), 4);  // east: where it has been
  EXPECT_EQ(map.known_along(0, 0, pi / 2, 2400), 0);
  EXPECT_EQ(map.known_along(0, 0, pi, 2400), 0);
}

// Hours of running: the counts halve every so many samples, so old ground fades.
TEST(VisitMap, OldVisitsFade) {
  VisitMap map(400.0, 8);
  map.visit(0, 0);
  map.visit(0, 0);
  for (int i = 1; i <= 7; ++i)
    map.visit(1000.0 * i, 5000.0);
  EXPECT_EQ(map.visits(0, 0), 0);  // 1, halved once at the eighth sample
  EXPECT_EQ(map.visits(7000, 5000), 0);
}

// A wall marked along y = 1000 from x = 0 to 3000: a way out north from below stops at it,
// one south or past its end does not; the ground beside the robot is not looked at.
TEST(WallMarks, AWayOutEndsAtAWallFollowedBefore) {
  WallMarks walls(100.0);
  for (double x = 0; x <= 3000; x += 50)
    walls.mark(x, 1000.0);
  EXPECT_EQ(walls.marks(), 31U);  // once per cell of travel
  EXPECT_TRUE(walls.wall_at(1500, 1000));
  EXPECT_FALSE(walls.wall_at(1500, 800));
  EXPECT_NEAR(walls.free_mm(1500, 0, pi / 2, 2400, 180), 1000, 60);
  EXPECT_EQ(walls.free_mm(1500, 0, -pi / 2, 2400, 180), 2400);
  EXPECT_EQ(walls.free_mm(4000, 0, pi / 2, 2400, 180), 2400);
  EXPECT_EQ(walls.free_mm(1500, 950, pi / 2, 2400, 180), 2400);  // within from_mm: not seen
}

// Odometry drifts over hours: old marks halve away.
TEST(WallMarks, OdometryThatIsNotFiniteOrBeyondAnyRoomFallsInOneCellAndMarksNothingElse) {
  WallMarks walls(100.0);
  walls.mark(std::nan(""), 500.0);
  walls.mark(1e300, -1e300);
  walls.mark(500.0, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(walls.wall_at(0, 0));  // cell 0 took them
  EXPECT_FALSE(walls.wall_at(500, 500));
  EXPECT_EQ(walls.free_mm(std::nan(""), 0, 0, 2400, 180), 180);  // a wall at once: stay put
}

TEST(WallMarks, OldWallsFade) {
  WallMarks walls(100.0, 4);
  walls.mark(0, 0);
  for (int i = 1; i <= 3; ++i)
    walls.mark(1000.0 * i, 0);
  EXPECT_FALSE(walls.wall_at(0, 0));
  EXPECT_FALSE(walls.wall_at(3000, 0));
}

TEST(TurnHistory, AFullTurnOneWayWithinTheDistanceIsSeenTheOtherWayIsNot) {
  TurnHistory turns(200.0);
  double driven = 0, heading = 0;
  // Round a 700 mm circle clockwise.
  for (int i = 0; i <= 220; ++i) {
    turns.update(driven, heading);
    driven += 20.0;
    heading -= 20.0 / 700.0;
  }
  EXPECT_TRUE(turns.turned(-1.0, 0.9, 20000, driven, heading));
  EXPECT_FALSE(turns.turned(+1.0, 0.9, 20000, driven, heading));
  EXPECT_FALSE(turns.turned(-1.0, 0.9, 2000, driven, heading));  // not within 2 m
  turns.clear();
  EXPECT_FALSE(turns.turned(-1.0, 0.9, 20000, driven, heading));
}

TEST(Trail, KeepsAPointEverySpacingAndFindsWhereItLeftAPlace) {
  Trail trail(100.0);
  for (double x = 0; x <= 2000; x += 10)
    trail.add(x, 0.0);
  EXPECT_EQ(trail.size(), 21U);
  EXPECT_DOUBLE_EQ(trail.at(0).x_mm, 2000.0);
  EXPECT_DOUBLE_EQ(trail.at(3).x_mm, 1700.0);
  const auto out = trail.first_beyond(2000.0, 0.0, 800.0);
  ASSERT_TRUE(out);
  EXPECT_EQ(*out, 8U);
  EXPECT_FALSE(trail.first_beyond(1000.0, 0.0, 1500.0));
  for (int i = 0; i < 500; ++i)
    trail.add(3000.0 + 100.0 * i, 0.0);
  EXPECT_EQ(trail.size(), Trail::capacity);  // bounded
}

// A doorway is new once: again within known_mm (from its other side, or with odometry a
// little off) it is the same one; further off it is another.
TEST(Doorways, EachIsNewOnceAndOneWithinKnownMmIsTheSame) {
  Doorways doorways(600.0);
  EXPECT_TRUE(doorways.first_time_at(1000.0, 2000.0));
  EXPECT_FALSE(doorways.first_time_at(1000.0, 2000.0));
  EXPECT_FALSE(doorways.first_time_at(1320.0, 2000.0));  // the jamb's other side, 800 mm door
  EXPECT_FALSE(doorways.first_time_at(1400.0, 2400.0));  // 566 mm off
  EXPECT_TRUE(doorways.first_time_at(1000.0, 2700.0));   // 700 mm off: another
  EXPECT_EQ(doorways.size(), 2U);
}

TEST(Doorways, APositionNotFiniteIsNeverNewAndTheOldestAreForgotten) {
  Doorways doorways(600.0);
  EXPECT_FALSE(doorways.first_time_at(std::numeric_limits<double>::quiet_NaN(), 0.0));
  EXPECT_FALSE(doorways.first_time_at(0.0, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(doorways.size(), 0U);
  for (std::size_t i = 0; i < Doorways::capacity + 1; ++i)
    EXPECT_TRUE(doorways.first_time_at(1000.0 * static_cast<double>(i), 0.0));
  EXPECT_EQ(doorways.size(), Doorways::capacity);
  EXPECT_TRUE(doorways.first_time_at(0.0, 0.0));  // the first, forgotten
  EXPECT_FALSE(doorways.first_time_at(2000.0, 0.0));
}

}  // namespace
}  // namespace behave::plugins
