// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The SDK's plugin-testing helper (behave/testing.hpp) on a behaviour defined here, through
// its own BEHAVE_PLUGIN descriptor, as a plugin author's test uses it.
#include <gtest/gtest.h>

#include <vector>

#include "behave/testing.hpp"

namespace {

using namespace std::chrono_literals;

// What each step was told, for the tests to read back.
struct Seen {
  behave::TimePoint now{}, stamp{};
  std::chrono::nanoseconds period{};
  bool won = false, preempted = false;
};
std::vector<Seen> seen;
int activations = 0, deactivations = 0;

// Backs off while the left bumper is pressed, at the configured speed.
class BackOff : public behave::Behaviour {
 public:
  behave::Status configure(const behave::Params& params) override {
    behave::ParamBinder bind(params);
    bind.number("speed_mm_s", speed_mm_s_, {.above = 0, .max = 500});
    return bind.status();
  }
  void on_activate() override { ++activations; }
  void on_deactivate() override { ++deactivations; }
  std::optional<behave::Proposal> step(const behave::Context& c) override {
    seen.push_back({c.now, c.frame.stamp, c.period, c.won_last_tick, c.preempted});
    if (!c.frame.bump_left) return std::nullopt;
    return behave::Proposal{behave::DriveCommand::straight(-speed_mm_s_), "back_off"};
  }

 private:
  double speed_mm_s_ = 100.0;
};

}  // namespace

BEHAVE_PLUGIN(BackOff, "back_off", "backs off while the left bumper is pressed")

namespace behave::testing {
namespace {

class Testing : public ::testing::Test {
 protected:
  void SetUp() override {
    seen.clear();
    activations = deactivations = 0;
  }
};

TEST_F(Testing, ConfigureRefusesABadAWronglyTypedOrUnreadParamAsBehavedDoes) {
  PluginRig rig(behave_plugin_descriptor());
  EXPECT_EQ(rig.descriptor().name, std::string("back_off"));
  const auto unread = rig.configure({{"speed_mms", 100.0}});
  ASSERT_FALSE(unread);
  EXPECT_EQ(unread.error(), "params.speed_mms: unknown parameter");
  const auto typed = rig.configure({{"speed_mm_s", std::string("fast")}});
  ASSERT_FALSE(typed);
  EXPECT_NE(typed.error().find("speed_mm_s"), std::string::npos) << typed.error();
  EXPECT_FALSE(rig.configure({{"speed_mm_s", 900.0}}));
  EXPECT_EQ(activations, 0);  // a refused configuration never joins the running set
  EXPECT_TRUE(rig.configure({{"speed_mm_s", 250.0}}));
  EXPECT_EQ(activations, 1);
}

TEST_F(Testing, ScriptedFramesHoldEachFrameAndThenEditsTheLastOne) {
  ScriptedFrames frames;
  frames.hold(SensorFrame{}, 3)
      .then([](SensorFrame& f) { f.bump_left = true; }, 2)
      .then([](SensorFrame& f) { f.cliff_right = true; });
  ASSERT_EQ(frames.ticks(), 6U);
  EXPECT_FALSE(frames[2].bump_left);
  EXPECT_TRUE(frames[3].bump_left && frames[4].bump_left);
  EXPECT_TRUE(frames[5].bump_left && frames[5].cliff_right);  // edits accumulate
}

TEST_F(Testing, EachStepIsStampedWithTheFakeClockWhichMovesByThePeriod) {
  PluginRig rig(behave_plugin_descriptor(), 1, 20ms);
  ASSERT_TRUE(rig.configure());
  const auto start = rig.clock().now();
  ScriptedFrames frames;
  frames.hold(SensorFrame{}, 4);
  rig.run(frames);
  ASSERT_EQ(seen.size(), 4U);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].now, start + 20ms * static_cast<int>(i));
    EXPECT_EQ(seen[i].stamp, seen[i].now);  // as if the frame had just arrived
    EXPECT_EQ(seen[i].period, 20ms);
  }
  rig.clock().advance(1s);  // a pause the test makes: the next tick sees it
  rig.step(SensorFrame{});
  EXPECT_EQ(seen.back().now, start + 80ms + 1s);
}

TEST_F(Testing, ItWinsWhatItProposesUnlessPreemptedAndTheProposalsAreReturned) {
  PluginRig rig(behave_plugin_descriptor());
  ASSERT_TRUE(rig.configure({{"speed_mm_s", 120.0}}));
  ScriptedFrames frames;
  frames.hold(SensorFrame{}).then([](SensorFrame& f) { f.bump_left = true; }, 3);
  const auto proposals = rig.run(frames);
  ASSERT_EQ(proposals.size(), 4U);
  EXPECT_FALSE(proposals[0]);
  ASSERT_TRUE(proposals[1]);
  EXPECT_EQ(proposals[1]->action.view(), "back_off");
  EXPECT_EQ(proposals[1]->drive.left_mm_s, -120.0);
  EXPECT_FALSE(seen[1].won);  // it had no proposal before this tick
  EXPECT_TRUE(seen[2].won && seen[3].won);
  rig.preempt_next();
  SensorFrame bumped;
  bumped.bump_left = true;
  rig.step(bumped);
  EXPECT_FALSE(seen.back().won);
  EXPECT_TRUE(seen.back().preempted);
  rig.step(bumped);  // nothing outranked the proposal it made in the preempted tick
  EXPECT_TRUE(seen.back().won);
  EXPECT_FALSE(seen.back().preempted);
}

TEST_F(Testing, DeactivateAndRejoinCallTheBehavioursHooks) {
  {
    PluginRig rig(behave_plugin_descriptor());
    ASSERT_TRUE(rig.configure());
    rig.deactivate(true);
    EXPECT_EQ(activations, 2);
    EXPECT_EQ(deactivations, 1);
  }
  EXPECT_EQ(deactivations, 2);  // leaving the running set when the rig goes
}

}  // namespace
}  // namespace behave::testing
