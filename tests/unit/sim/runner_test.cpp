// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The lockstep runner with real plugins through the real loader.
#include "behave/sim/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/sim_host.hpp"

namespace behave::sim {
namespace {

core::Config scripted_config(double left_mm_s, double right_mm_s,
                             const std::string& propose = "always") {
  core::Config c;
  core::BehaviourConfig b;
  b.name = "drive";
  b.plugin = "test_scripted";
  b.params.set("left_mm_s", left_mm_s);
  b.params.set("right_mm_s", right_mm_s);
  b.params.set("propose", propose);
  c.behaviours.push_back(b);
  return c;
}

World dock_ahead() {
  World w = test::box_world(true);
  Pose start = docked_pose(w.dock);
  start.position_mm.y() += 400;
  w.starts[0] = {start, 0, 0};
  return w;
}

TEST(Runner, DrivingStraightOntoTheDockDocksAndStaysDocked) {
  RunSetup setup{dock_ahead(), scripted_config(100, 100), BEHAVE_TEST_PLUGIN_DIR};
  TrialOptions options;
  options.stop_when_docked = false;
  options.time_limit_s = 15;
  const auto r = run_trial(setup, options);
  ASSERT_TRUE(r) << r.error();
  EXPECT_TRUE(r->docked);
  EXPECT_GT(r->time_to_dock_s, 2.0);  // 400 mm at 100 mm/s, plus the start-up
  EXPECT_LT(r->time_to_dock_s, 8.0);
  EXPECT_FALSE(r->left_dock_after_contact);  // the daemon's mode manager holds it there
}

TEST(Runner, SameSeedSameTrial) {
  World w = test::box_world();
  w.noise = {5.0, 10.0, 0.05, 0.02};
  w.starts[0].spread_mm = 500;
  w.starts[0].spread_deg = 180;
  RunSetup setup{w, scripted_config(200, 150), BEHAVE_TEST_PLUGIN_DIR};
  TrialOptions options;
  options.time_limit_s = 20;
  options.seed = 42;
  const auto a = run_trial(setup, options);
  const auto b = run_trial(setup, options);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->bumps, b->bumps);
  EXPECT_DOUBLE_EQ(a->distance_mm, b->distance_mm);
  options.seed = 43;
  EXPECT_NE(run_trial(setup, options)->distance_mm, a->distance_mm);
}

TEST(Runner, CountsBumpsAndTimeInControl) {
  RunSetup setup{test::box_world(), scripted_config(300, 300), BEHAVE_TEST_PLUGIN_DIR};
  TrialOptions options;
  options.time_limit_s = 20;
  const auto r = run_trial(setup, options);
  ASSERT_TRUE(r);
  EXPECT_GE(r->bumps, 1);  // straight into the east wall
  double drive_s = 0;
  for (const auto& [name, s] : r->seconds_in_control) {
    if (name == "drive") drive_s = s;
  }
  EXPECT_GT(drive_s, 19.0);
}

// A "wall follower" that spins in place in the middle of a 6 m box never holds a wall: its
// error has no sample, which is nan (no evidence), not a perfect 0, and all its time is away.
TEST(Runner, AWallFollowerThatNeverHoldsAWallHasNoErrorSampleAndIsAwayAllTheTime) {
  RunSetup setup{test::box_world(), scripted_config(-100, 100), BEHAVE_TEST_PLUGIN_DIR};
  setup.wall_follower = "drive";
  TrialOptions options;
  options.time_limit_s = 10;
  const auto r = run_trial(setup, options);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->wall_samples, 0U);
  EXPECT_TRUE(std::isnan(r->wall_error_rms_mm));
  EXPECT_GT(r->wall_follow_s, 9.0);
  EXPECT_DOUBLE_EQ(r->wall_away_s, r->wall_follow_s);
  const auto s = summarise({*r}, false);
  EXPECT_TRUE(std::isnan(s.wall_error_rms_mm));
  EXPECT_DOUBLE_EQ(s.wall_away_fraction, 1.0);
}

// Charging is not the end of a docking trial: it goes on for the hold, and a robot still on
// the charger at its end succeeds.
TEST(Runner, ADockedTrialGoesOnForTheHoldAfterCharging) {
  RunSetup setup{dock_ahead(), scripted_config(100, 100), BEHAVE_TEST_PLUGIN_DIR};
  TrialOptions options;
  options.time_limit_s = 30;
  options.hold_after_charge_s = 5;
  const auto r = run_trial(setup, options);
  ASSERT_TRUE(r) << r.error();
  ASSERT_TRUE(r->docked);
  EXPECT_NEAR(r->simulated_s, r->time_to_dock_s + 5.0, 0.05);
  EXPECT_TRUE(r->charging_at_end);
  EXPECT_EQ(summarise({*r}, true).successes, 1);
}

// Leaving the dock and losing the charger are counted in the summary, trial by trial.
TEST(Summary, AddsUpRollOffsDriveOffsAndChargingLosses) {
  std::vector<TrialResult> results(3);
  results[0].roll_offs = 1;
  results[1].drive_offs = 2;
  results[1].charging_losses = 1;
  results[2].charging_losses = 3;
  const auto s = summarise(results, true);
  EXPECT_EQ(s.roll_offs, 1);
  EXPECT_EQ(s.drive_offs, 2);
  EXPECT_EQ(s.charging_losses, 4);
  EXPECT_FALSE(s.any_docked);
}

TEST(Runner, AMissingPluginIsAnError) {
  auto config = scripted_config(1, 1);
  config.behaviours[0].plugin = "nonexistent";
  RunSetup setup{test::box_world(), config, BEHAVE_TEST_PLUGIN_DIR};
  EXPECT_FALSE(run_trial(setup, {}));
}

TEST(Summary, SuccessRateHasAWilsonInterval) {
  std::vector<TrialResult> results(100);
  for (int i = 0; i < 90; ++i) {
    results[static_cast<std::size_t>(i)].docked = true;
    results[static_cast<std::size_t>(i)].charging_at_end = true;
    results[static_cast<std::size_t>(i)].time_to_dock_s = i;
  }
  // Docked, but off the charger when the hold ended: not a success (its time still counts).
  results[90].docked = true;
  results[90].time_to_dock_s = 90;
  const auto s = summarise(results, true);
  EXPECT_EQ(s.successes, 90);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.9);
  EXPECT_NEAR(s.ci_low, 0.826, 0.002);
  EXPECT_NEAR(s.ci_high, 0.945, 0.002);
  EXPECT_DOUBLE_EQ(s.median_time_to_dock_s, 45);
}

}  // namespace
}  // namespace behave::sim
