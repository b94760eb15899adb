// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Priority arbitration with scripted behaviours loaded from the real test plugin.
#include "behave/core/arbiter.hpp"

#include <gtest/gtest.h>

#include "support/core_fixtures.hpp"

namespace behave::core {
namespace {

using test::scripted;
using namespace std::chrono_literals;

struct Rig {
  std::vector<GuardedBehaviour> behaviours;
  std::mt19937_64 rng{1};
  SensorFrame frame;
  std::atomic<int> stepping{-1};
  Arbitration tick() {
    return arbitrate(
        std::span(behaviours), frame, TimePoint{}, 15ms, rng, test::fake_now,
        [](std::size_t) { return true; }, stepping);
  }
};

TEST(Arbiter, TheHighestPriorityProposalWins) {
  Rig rig;
  rig.behaviours.push_back(scripted("high", {{"action", std::string("high")}}));
  rig.behaviours.push_back(scripted("low", {{"action", std::string("low")}}));
  const auto a = rig.tick();
  EXPECT_EQ(a.winner, 0);
  EXPECT_EQ(a.proposal.action.view(), "high");
}

TEST(Arbiter, ABehaviourWithNoOpinionLetsTheNextOneWin) {
  Rig rig;
  rig.behaviours.push_back(scripted("high", {{"propose", std::string("never")}}));
  rig.behaviours.push_back(scripted("low", {{"action", std::string("low")}}));
  EXPECT_EQ(rig.tick().winner, 1);
}

TEST(Arbiter, NobodyProposingMeansNoWinner) {
  Rig rig;
  rig.behaviours.push_back(scripted("a", {{"propose", std::string("never")}}));
  EXPECT_EQ(rig.tick().winner, -1);
}

TEST(Arbiter, EveryEnabledBehaviourIsSteppedEveryTickEvenWhenOutranked) {
  Rig rig;
  rig.behaviours.push_back(scripted("high"));
  rig.behaviours.push_back(scripted("low"));
  for (int i = 0; i < 5; ++i)
    rig.tick();
  EXPECT_EQ(rig.behaviours[1].stats().steps, 5U);
  EXPECT_EQ(rig.behaviours[1].stats().wins, 0U);
}

TEST(Arbiter, AHigherBehaviourPreemptsAtOnceAndTheLoserIsTold) {
  Rig rig;
  rig.behaviours.push_back(scripted(
      "avoid", {{"propose", std::string("on_bump")}, {"action", std::string("back_off")}}));
  rig.behaviours.push_back(scripted("follow", {{"action", std::string("follow")}}));
  EXPECT_EQ(rig.tick().winner, 1);
  EXPECT_TRUE(rig.behaviours[1].won_last_tick());
  rig.frame.bump_left = true;
  const auto preempted = rig.tick();
  EXPECT_EQ(preempted.winner, 0);
  EXPECT_FALSE(rig.behaviours[1].won_last_tick());
  // The first tick the avoider wins, it had not won the one before.
  EXPECT_EQ(preempted.proposal.action.view(), "fresh_start");
  EXPECT_EQ(rig.tick().proposal.action.view(), "back_off");
}

TEST(Arbiter, TheHostTellsABehaviourItWasPreemptedOnlyAfterItLost) {
  Rig rig;
  rig.behaviours.push_back(scripted("avoid", {{"propose", std::string("on_bump")}}));
  rig.behaviours.push_back(scripted("follow", {{"action", std::string("follow")}}));
  rig.tick();  // follow wins
  rig.frame.bump_left = true;
  rig.tick();  // avoid takes over: follow proposed and lost
  EXPECT_EQ(rig.behaviours[1].last_proposal()->action.view(), "follow");
  rig.frame.bump_left = false;
  const auto back = rig.tick();  // follow wins again, and is told it had been preempted
  EXPECT_EQ(back.winner, 1);
  EXPECT_EQ(back.proposal.action.view(), "told_preempted");
  EXPECT_EQ(rig.tick().proposal.action.view(), "follow");  // and only once
}

TEST(Arbiter, AQuarantinedBehaviourDropsOutAndTheTickGoesOn) {
  Rig rig;
  rig.behaviours.push_back(scripted("bad", {{"fault", std::string("throw")}}));
  rig.behaviours.push_back(scripted("good", {{"action", std::string("good")}}));
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(rig.tick().winner, 1);
  EXPECT_TRUE(rig.behaviours[0].quarantined());
}

TEST(Arbiter, IneligibleBehavioursAreSteppedButCannotWin) {
  Rig rig;
  rig.behaviours.push_back(scripted("a"));
  rig.behaviours.push_back(scripted("b"));
  const auto a = arbitrate(
      std::span(rig.behaviours), rig.frame, TimePoint{}, 15ms, rig.rng, test::fake_now,
      [](std::size_t i) { return i == 1; }, rig.stepping);
  EXPECT_EQ(rig.stepping.load(), -1);  // none in step once the tick is over
  EXPECT_EQ(a.winner, 1);
  EXPECT_EQ(rig.behaviours[0].stats().steps, 1U);
}

// Each clock read advances 1 µs, so a step's time shows which readings it was given.
int cpu_reads = 0, wall_reads = 0;
std::chrono::nanoseconds counting_cpu() {
  return std::chrono::microseconds(++cpu_reads);
}
std::chrono::nanoseconds counting_wall() {
  return std::chrono::microseconds(++wall_reads);
}

// The CPU clock is a syscall: a tick reads each clock once between steps, N + 1 times for
// N behaviours, and each step is timed from the reading that ended the one before.
TEST(Arbiter, ATickOfThreeBehavioursReadsEachClockFourTimes) {
  Rig rig;
  for (const char* name : {"a", "b", "c"})
    rig.behaviours.push_back(scripted(name));
  cpu_reads = wall_reads = 0;
  arbitrate(
      std::span(rig.behaviours), rig.frame, TimePoint{}, 15ms, rig.rng, counting_cpu,
      [](std::size_t) { return true; }, rig.stepping, counting_wall);
  EXPECT_EQ(cpu_reads, 4);
  EXPECT_EQ(wall_reads, 4);
  for (const auto& b : rig.behaviours)
    EXPECT_EQ(b.stats().last, std::chrono::microseconds(1)) << b.name();
}

// A tick with no new frame repeats the last proposals: it reads no clock (each CPU clock
// read is a syscall) and steps nobody, and the winner is the one the frame's tick chose.
TEST(Arbiter, ARepeatTickReadsNoClockAndStepsNobody) {
  Rig rig;
  rig.behaviours.push_back(scripted("avoid", {{"propose", std::string("on_bump")}}));
  rig.behaviours.push_back(scripted("follow", {{"action", std::string("follow")}}));
  rig.tick();
  cpu_reads = wall_reads = 0;
  const auto a = arbitrate(
      std::span(rig.behaviours), rig.frame, TimePoint{}, 15ms, rig.rng, counting_cpu,
      [](std::size_t) { return true; }, rig.stepping, counting_wall, nullptr, true);
  EXPECT_EQ(cpu_reads, 0);
  EXPECT_EQ(wall_reads, 0);
  EXPECT_EQ(rig.stepping.load(), -1);
  EXPECT_EQ(a.winner, 1);
  EXPECT_EQ(a.proposal.action.view(), "follow");
  EXPECT_EQ(rig.behaviours[1].stats().steps, 1U);
}

}  // namespace
}  // namespace behave::core
