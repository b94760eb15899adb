// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The docking sweep's record on its own: a spin on the spot logged tick by tick, with the
// body turning `grip` of what the encoders count, and a receiver that sees the dock over a
// fixed arc of true headings.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "docking/sweep_record.hpp"

namespace behave::plugins {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double encoder_step_rad = 0.015;  // a tick at the sweep's ~1 rad/s

double deg(double rad) {
  return rad * 180.0 / pi;
}

// Whether true heading `h` lies within `half` of `middle`.
bool within(double h, double middle, double half) {
  return std::abs(std::remainder(h - middle, 2.0 * pi)) <= half;
}

struct Spin {
  double grip = 1.0;            // true turn per encoder turn
  double arc_middle_rad = 0.0;  // where the left receiver sees the dock (true)
  double arc_half_rad = 0.4;
  int flicker_every = 0;          // drop the sighting one tick in this many (0: never)
  bool glimpse_at_start = false;  // the left receiver sees the dock on the first tick only
  // The turn to the dock the record gives after one turn (positive: on past the start).
  double forward_turn_rad = pi / 2;

  // Spins from true and encoder heading 0 until the record is done; the encoder heading then.
  double run(SweepRecord& r) const {
    r.start(0.0);
    double encoder = 0.0;
    for (int tick = 0; tick < 4000; ++tick) {
      const bool seen = within(encoder * grip, arc_middle_rad, arc_half_rad) &&
                        !(flicker_every > 0 && tick % flicker_every == 0);
      const bool glimpse = glimpse_at_start && tick == 0;
      r.add(encoder, {.left = seen || glimpse});
      if (r.turned_once(encoder)) {
        // The bearing that lies forward_turn_rad on from here, by the record's scale.
        if (!r.decided()) r.decide(encoder, r.true_heading(encoder) + forward_turn_rad * r.scale());
        if (!r.waiting(encoder)) return encoder;
      }
      encoder += encoder_step_rad;
    }
    return encoder;
  }
};

TEST(SweepRecord, OnAFloorThatGripsTheScaleIsOneAndTheArcsMiddleIsTrue) {
  SweepRecord r;
  const double end = Spin{.grip = 1.0, .arc_middle_rad = 1.0}.run(r);
  EXPECT_NEAR(r.scale(), 1.0, 0.01);
  const auto arcs = r.arcs();
  EXPECT_NEAR(deg(std::atan2(arcs.left_y, arcs.left_x)), deg(1.0), 1.0);
  // It waited for the arc's first edge (at 1.0 - 0.4 rad) to come round: a turn and a bit.
  EXPECT_GT(end, 2.0 * pi + 0.6);
  EXPECT_LT(end, 2.0 * pi + 1.0);
}

TEST(SweepRecord, OnARugTheEdgesReturnMeasuresTheSlipAndTheTurnToTheDockAllowsForIt) {
  for (const double grip : {0.9, 0.8, 0.7}) {
    SweepRecord r;
    const double end = Spin{.grip = grip, .arc_middle_rad = 1.0}.run(r);
    EXPECT_NEAR(r.scale(), grip, 0.01) << grip;
    const auto arcs = r.arcs();
    const double middle = std::atan2(arcs.left_y, arcs.left_x);
    EXPECT_NEAR(deg(middle), deg(1.0), 1.5) << grip;
    // Turning by what the record says lands the body on the arc's middle.
    const double landed = (end + r.encoder_turn_to(end, middle)) * grip;
    EXPECT_NEAR(deg(std::remainder(landed - 1.0, 2.0 * pi)), 0.0, 1.5) << grip;
  }
}

TEST(SweepRecord, WithTheDockBehindAndTheReceiversAsTheyBeganItEndsAfterOneTurn) {
  SweepRecord r;
  const double end = Spin{.grip = 1.0, .arc_middle_rad = 1.0, .forward_turn_rad = -1.0}.run(r);
  EXPECT_NEAR(end, 2.0 * pi, 2 * encoder_step_rad);
  EXPECT_EQ(r.scale(), 1.0);
}

// A one-tick glimpse on the first tick is no sighting (the receivers' states are the
// debounced ones at both ends of the turn): nothing changed, so no time is added.
TEST(SweepRecord, AGlimpseOnTheFirstTickIsNotHowTheReceiversBegan) {
  SweepRecord r;
  const double end =
      Spin{.grip = 1.0, .arc_middle_rad = 1.0, .glimpse_at_start = true, .forward_turn_rad = -1.0}
          .run(r);
  EXPECT_NEAR(end, 2.0 * pi, 2 * encoder_step_rad);
}

// Seeing the dock at the start but not at the end of an encoder turn: it was not a true one.
TEST(SweepRecord, ReceiversEndingOtherwiseThanTheyBeganWaitForTheEdgeEvenWithTheDockBehind) {
  SweepRecord r;
  Spin{.grip = 0.8, .arc_middle_rad = 0.1, .arc_half_rad = 0.5, .forward_turn_rad = -1.0}.run(r);
  EXPECT_NEAR(r.scale(), 0.8, 0.01);
}

TEST(SweepRecord, AnArcAcrossTheStartIsWholeInTheTrueTurn) {
  SweepRecord r;
  Spin{.grip = 0.8, .arc_middle_rad = 0.1, .arc_half_rad = 0.5}.run(r);
  const auto arcs = r.arcs();
  EXPECT_NEAR(deg(std::atan2(arcs.left_y, arcs.left_x)), deg(0.1), 1.5);
}

TEST(SweepRecord, ABeamsFlickerIsNoEdge) {
  SweepRecord r;
  Spin{.grip = 0.8, .arc_middle_rad = 2.0, .arc_half_rad = 0.6, .flicker_every = 7}.run(r);
  EXPECT_NEAR(r.scale(), 0.8, 0.01);
}

TEST(SweepRecord, ADockSeenAllRoundOrNeverEndsAfterOneEncoderTurnUnscaled) {
  for (const double half : {0.0, 4.0}) {
    SweepRecord r;
    const double end = Spin{.grip = 0.8, .arc_half_rad = half}.run(r);
    EXPECT_NEAR(end, 2.0 * pi, 2 * encoder_step_rad) << half;
    EXPECT_EQ(r.scale(), 1.0) << half;
  }
}

TEST(SweepRecord, AnEdgeThatNeverComesBackWithinHalfATurnMoreIsNotWaitedForLonger) {
  SweepRecord r;
  const double grip = 0.5;  // beyond any rug: the edge comes back after two encoder turns
  const double end = Spin{.grip = grip, .arc_middle_rad = 1.0}.run(r);
  EXPECT_EQ(r.scale(), 1.0);
  const double first_edge = (1.0 - 0.4) / grip;
  EXPECT_LT(end, first_edge + 1.5 * 2.0 * pi + 0.5);
}

// Both side receivers over arcs of true heading (left: middle 1.2 rad, right: 2.4, each
// ±0.8), spun until they are whole; the encoder heading then (or -1: never in one turn).
double spin_until_arcs_whole(SweepRecord& r, double start_rad, double left_dropout_to_rad = -1) {
  r.start(start_rad);
  for (double h = start_rad; h < start_rad + 2.0 * pi; h += encoder_step_rad) {
    const bool left = within(h, 1.2, 0.8) && h > left_dropout_to_rad;
    r.add(h, {.left = left, .right = within(h, 2.4, 0.8)});
    if (r.side_arcs_whole()) return h;
  }
  return -1.0;
}

TEST(SweepRecord, SideArcsBegunBlindAreWholeOnceTheLaterHasEndedCleanly) {
  SweepRecord r;
  const double end = spin_until_arcs_whole(r, 0.0);
  // The right arc ends at 3.2 rad; its end is clean 20 ticks later.
  EXPECT_NEAR(end, 3.2 + 20 * encoder_step_rad, 3 * encoder_step_rad);
  const auto arcs = r.arcs();
  EXPECT_NEAR(std::atan2(arcs.left_y, arcs.left_x), 1.2, 0.02);
  EXPECT_NEAR(std::atan2(arcs.right_y, arcs.right_x), 2.4, 0.02);
}

// Begun inside the left arc, the arc runs on past the start: only a whole turn holds it all.
TEST(SweepRecord, ASideReceiverSeeingTheDockAtTheStartNeverMakesTheArcsWhole) {
  SweepRecord r;
  EXPECT_LT(spin_until_arcs_whole(r, 1.0), 0.0);
}

// A dropout of the first ticks (flicker) is no state: a receiver blind for one tick at the
// start, then seeing the dock, began seeing it.
TEST(SweepRecord, AOneTickDropoutAtTheStartIsNotBegunBlind) {
  SweepRecord r;
  EXPECT_LT(spin_until_arcs_whole(r, 1.0, 1.0 + encoder_step_rad / 2), 0.0);
}

// Spun from heading 0 with the left receiver seeing the dock where `left` holds and the
// right where `right` does, until the record gives the inner edges' bearing: that bearing,
// or NaN after one turn.
// Spun clockwise (dir -1), the heading falls from 0 instead.
template <class Left, class Right>
double spin_until_inner_edges(Left left, Right right, double dir = 1.0) {
  SweepRecord r;
  r.start(0.0, dir);
  for (double turned = 0.0; turned < 2.0 * pi; turned += encoder_step_rad) {
    const double h = dir * turned;
    r.add(h, {.left = left(h), .right = right(h)});
    if (const auto bearing = r.inner_edges_bearing()) return *bearing;
  }
  return std::nan("");
}

constexpr double degree = pi / 180;

// The Create 2's side receivers (35° yaw, 100° fields) with the dock at heading `dock`: the
// left sees it for headings dock - 85°..dock + 15°, the right for dock - 15°..dock + 85°.
auto left_sees(double dock) {
  return [dock](double h) { return within(h, dock - 35 * degree, 50 * degree); };
}
auto right_sees(double dock) {
  return [dock](double h) { return within(h, dock + 35 * degree, 50 * degree); };
}

TEST(SweepRecord, TheLeftSeeingAtTheStartAndTheRightNotTheInnerEdgesGiveTheBearing) {
  const double dock = 50 * degree;
  EXPECT_NEAR(spin_until_inner_edges(left_sees(dock), right_sees(dock)), dock,
              2 * encoder_step_rad);
}

TEST(SweepRecord, BothBlindAtTheStartTheFirstArcsEndAndTheOthersStartGiveTheBearing) {
  const double dock = 120 * degree;
  EXPECT_NEAR(spin_until_inner_edges(left_sees(dock), right_sees(dock)), dock,
              2 * encoder_step_rad);
}

// Clockwise, the turn carries the dock from the right receiver's field into the left's;
// the record mirrors that into its own frame and gives the bearing in the robot's.
TEST(SweepRecord, SpinningClockwiseTheInnerEdgesGiveTheBearingInTheRobotsFrame) {
  for (const double dock : {-50 * degree, -120 * degree}) {
    EXPECT_NEAR(spin_until_inner_edges(left_sees(dock), right_sees(dock), -1.0), dock,
                2 * encoder_step_rad)
        << dock;
  }
  // The same dock spun towards the wrong way gives no inner edges: the right sees it first.
  EXPECT_TRUE(
      std::isnan(spin_until_inner_edges(left_sees(-50 * degree), right_sees(-50 * degree))));
}

TEST(SweepRecord, SpinningClockwiseTheArcsAreInTheRobotsFrame) {
  SweepRecord r;
  r.start(0.0, -1.0);
  for (double h = 0.0; h > -2.0 * pi; h -= encoder_step_rad)
    r.add(h, {.left = within(h, -1.2, 0.3), .right = within(h, -2.4, 0.3)});
  const auto arcs = r.arcs();
  EXPECT_NEAR(std::atan2(arcs.left_y, arcs.left_x), -1.2, 0.02);
  EXPECT_NEAR(std::atan2(arcs.right_y, arcs.right_x), -2.4, 0.02);
  EXPECT_NEAR(r.encoder_turn_to(-2.0 * pi, -1.2), -1.2, 1e-9);  // back the way it came
}

TEST(SweepRecord, BothSeeingAtTheStartGiveNoInnerEdges) {
  const double dock = 5 * degree;
  EXPECT_TRUE(std::isnan(spin_until_inner_edges(left_sees(dock), right_sees(dock))));
}

// The left's arc ends, it sees again (a reflection, a second arc), and only then the right
// begins: which of the left's ends is the inner edge is not known.
TEST(SweepRecord, AFirstReceiverSeeingAgainBeforeTheOtherBeginsGivesNoInnerEdges) {
  const auto left = [](double h) { return h < 20 * degree || within(h, 55 * degree, 5 * degree); };
  const auto right = [](double h) { return within(h, 95 * degree, 25 * degree); };
  EXPECT_TRUE(std::isnan(spin_until_inner_edges(left, right)));
  // Without the second sighting, the same edges give a bearing midway (45°).
  const auto left_once = [](double h) { return h < 20 * degree; };
  EXPECT_NEAR(spin_until_inner_edges(left_once, right), 45 * degree, 2 * encoder_step_rad);
}

// A receiver at a beam's edge is in it for a few degrees of the turn only: that glimpse is
// no field swept across the emitter, and its end no inner edge (in nursery a 4° glimpse and
// the other receiver's whole field gave a bearing 43° off the dock's, into the rug). A
// narrow arc that is a field still gives one.
TEST(SweepRecord, AGlimpseIsNoArcAndItsEndNoInnerEdge) {
  const auto right = [](double h) { return within(h, 110 * degree, 45 * degree); };  // from 65°
  const auto glimpse = [](double h) { return within(h, 40 * degree, 2 * degree); };
  EXPECT_TRUE(std::isnan(spin_until_inner_edges(glimpse, right)));
  const auto narrow = [](double h) { return within(h, 30 * degree, 15 * degree); };  // to 45°
  EXPECT_NEAR(spin_until_inner_edges(narrow, right), 55 * degree, 2 * encoder_step_rad);
}

}  // namespace
}  // namespace behave::plugins
