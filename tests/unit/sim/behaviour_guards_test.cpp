// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Guards on the shipped behaviours, with the shipped config in the shipped worlds through
// the lockstep runner. The claims are measured by bench/behaviours.sh (500 trials a row) and
// recorded in bench/RESULTS.md; each guard's threshold is derived from its claim and its own
// trial count, so that it passes while the claim holds and fails once it no longer does.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "behave/core/config.hpp"
#include "behave/sim/runner.hpp"
#include "behave/sim/world_loader.hpp"

namespace behave::sim {
namespace {

std::string source(const std::string& path) {
  return std::string(BEHAVE_SOURCE_DIR) + "/" + path;
}

RunSetup shipped_setup(const std::string& world, const std::vector<std::string>& overrides = {}) {
  auto w = load_world(source("config/worlds/" + world + ".toml"), overrides);
  auto c = core::load_config(source("config/behaved.toml"));
  EXPECT_TRUE(w && c);
  return {std::move(*w), std::move(*c), BEHAVE_PLUGIN_DIR};
}

// A sanitizer build runs the runner some 75 times slower: it runs a thirtieth of the trials,
// each holding the dock 20 s rather than 60 (a docked trial's hold is most of its length),
// to find memory errors within the suite's 300 s per test; the thresholds (derived from the
// count) widen to match. The statistical strength is the release build's, in scripts/test.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr int trial_divisor = 30;
constexpr double hold_s = 20.0;
#else
constexpr int trial_divisor = 1;
constexpr double hold_s = TrialOptions{}.hold_after_charge_s;
#endif

Summary run(const RunSetup& setup, int full_trials, double limit_s = 300.0, int start = -1,
            int min_trials = 1) {
  const int trials = std::max(min_trials, full_trials / trial_divisor);
  std::vector<TrialResult> results;
  for (int i = 0; i < trials; ++i) {
    TrialOptions t;
    t.seed = 1000 + static_cast<std::uint64_t>(i);  // not the benchmark's seeds
    t.time_limit_s = limit_s;
    t.hold_after_charge_s = hold_s;
    t.start_index = start;
    auto r = run_trial(setup, t);
    EXPECT_TRUE(r) << r.error();
    if (r) results.push_back(*r);
  }
  return summarise(results, setup.world.has_dock);
}

// The most failures in `trials` that a behaviour failing at `failure_rate` shows with
// probability 99%: the binomial quantile. A guard allowing this many passes 99 times in
// 100 while the claim holds, and the larger the drop below it, the surer it fails.
int allowed_failures(int trials, double failure_rate) {
  double below = 0;  // P(X <= k)
  for (int k = 0; k <= trials; ++k) {
    below += std::exp(std::lgamma(trials + 1) - std::lgamma(k + 1) - std::lgamma(trials - k + 1) +
                      k * std::log(failure_rate) + (trials - k) * std::log1p(-failure_rate));
    if (below >= 0.99) return k;
  }
  return trials;
}

// The same for a count that comes at `rate` per unit over `units`: the Poisson quantile.
int allowed_count(double rate, double units) {
  const double mean = rate * units;
  double below = 0, term = std::exp(-mean);
  for (int k = 0;; ++k) {
    below += term;
    if (below >= 0.99) return k;
    term *= mean / (k + 1);
  }
}

// A claim as recorded: the lower end of its 95% interval (the rate the guard must hold to)
// and the median time to dock.
struct DockingClaim {
  double success_ci_low;
  double median_time_to_dock_s;
};

void expect_holds(const Summary& s, const DockingClaim& claim) {
  const int allowed = allowed_failures(s.trials, 1.0 - claim.success_ci_low);
  EXPECT_LE(s.trials - s.successes, allowed)
      << s.successes << " of " << s.trials << " docked; the claim's lower bound "
      << claim.success_ci_low << " allows " << allowed << " failures";
  // A median of n trials strays by about 0.6 / sqrt(n) of itself (times to dock spread by
  // about half their median): three of those, 11% over 300 trials, 45% over 20.
  const double stray = 2.0 / std::sqrt(static_cast<double>(s.trials));
  EXPECT_LT(s.median_time_to_dock_s, (1 + stray) * claim.median_time_to_dock_s);
  EXPECT_EQ(s.left_dock_after_contact, 0) << "rolled or drove off within the hold";
  EXPECT_EQ(s.quarantines, 0U) << "the memory budgets are metered in the runner too";
}

TEST(Guards, AllowedFailuresIsTheBinomialQuantile) {
  EXPECT_EQ(allowed_failures(100, 0.01), 4);   // P(X <= 3) = 0.982, P(X <= 4) = 0.997
  EXPECT_EQ(allowed_failures(300, 0.008), 7);  // P(X <= 6) = 0.989, P(X <= 7) = 0.997
  // So a seed-arena that docks 95% of the time, not 99.2%, passes 300 trials with p = 0.016.
  EXPECT_EQ(allowed_count(0.01, 100), 4);  // Poisson(1): P(X <= 3) = 0.981, P(X <= 4) = 0.996
}

// bench/RESULTS.md (session 8, 60 s hold): 100% (500/500), CI 99.2-100%, median 30.8 s.
TEST(Guards, TheShippedBehavioursDockFromTheOriginalsApproachAndStayDocked) {
  expect_holds(run(shipped_setup("dock-approach"), 300), {0.992, 30.8});
}

// In Full mode the firmware does not drop to Passive on the charger: only behaved's mode
// manager keeps the robot there. (With its hold and docking's stop on charging both broken,
// 0 of 300 trials pass here: each drives off within the hold.)
TEST(Guards, InFullModeTooTheRobotStaysOnTheDockAfterCharging) {
  auto setup = shipped_setup("dock-approach");
  setup.config.oi_mode = "full";
  expect_holds(run(setup, 300), {0.992, 30.8});
}

// bench/RESULTS.md (session 8): 100% (500/500), CI 99.2-100%, median 50.1 s.
TEST(Guards, TheShippedBehavioursFindAndReachTheDockInTheSeedArena) {
  expect_holds(run(shipped_setup("seed-arena"), 300), {0.992, 50.1});
}

// bench/RESULTS.md (session 8): 99.8% (499/500), CI 98.9-100%, median 78.7 s.
TEST(Guards, TheShippedBehavioursFindAndReachTheDockInAFurnishedRoom) {
  expect_holds(run(shipped_setup("room"), 300), {0.989, 78.7});
}

// Every uncertain beam and receiver value at its worst end at once, with sensor noise: the
// omni receiver 35 mm nearer the centre than docking assumes and a narrow centre strip once
// made the lineup cross back and forth for ever (37.6%). bench/RESULTS.md (session 8):
// 100% (200/200), CI 98.1-100%, median 71.2 s.
TEST(Guards, DockingHoldsWithEveryUncertainValueAtItsWorstEnd) {
  const std::vector<std::string> worst{
      "dock.buoy_lobe_deg=25",          "dock.buoy_overlap_deg=6",
      "dock.buoy_range_mm=1500",        "dock.force_field_radius_mm=500",
      "receivers.side_fov_deg=60",      "receivers.omni_fov_deg=220",
      "receivers.side_range_scale=0.7", "receivers.side_yaw_deg=20",
      "receivers.omni_forward_mm=110",  "noise.ir_dropout=0.1",
      "noise.light_bump_sd=30",         "noise.cliff_signal_sd=30",
      "noise.wheel_slip_sd=0.05"};
  expect_holds(run(shipped_setup("seed-arena", worst), 300), {0.981, 71.2});
}

// A dining room whose chairs stand on 40 mm legs, one near the dock's line: docking goes
// round a leg it meets instead of meeting it again on the same bearing. bench/RESULTS.md
// (session 8): 99.0% (495/500), CI 97.7-99.6%, median 89.1 s.
TEST(Guards, DockingGoesRoundChairLegsOnTheWayIn) {
  expect_holds(run(shipped_setup("dining"), 150), {0.977, 89.1});  // its trials are long
}

// Homes held out from tuning (config/worlds/homes), each guarding one of the mechanisms
// that got the behaviours there (bench/RESULTS.md, "Docking in homes the behaviours were
// never tuned on", 500 trials each):
// a split level with an open stair edge: a wall followed into the drop is followed back,
// a pocket beside the sofa is retraced out of, nothing falls (97.0%, CI 95.1-98.2%,
// median 151.1 s);
TEST(Guards, InASplitLevelNothingFallsAndItGetsOutOfThePocketBesideTheSofa) {
  // 90 trials; 2 under a sanitizer, where its long trials took 296 s of the 300 at 5, and
  // 3 timed out in CI's ASan stage with another build running beside it.
  const auto s =
      run(shipped_setup("homes/split-level"), trial_divisor > 1 ? 2 * trial_divisor : 90);
  expect_holds(s, {0.951, 151.1});
  EXPECT_EQ(s.falls, 0);
}

// two rooms joined round a partition: a full turn towards the wall is an island, left
// (99.8%, CI 98.9-100%, median 104.4 s);
TEST(Guards, RoundAPartitionBetweenTwoRoomsItLeavesTheIslandAndDocks) {
  expect_holds(run(shipped_setup("homes/loop-rooms"), 150), {0.989, 104.4});
}

// a long hall with doors: door jambs are rounded, not spun into (98.4%, CI 96.9-99.2%,
// median 114.9 s).
TEST(Guards, DownALongHallPastItsDoorsItDocks) {
  expect_holds(run(shipped_setup("homes/long-hall"), 150), {0.969, 114.9});
}

TEST(Guards, BesideAStairwellNothingFallsOrFreezesAtTheEdgeInSafeOrFullMode) {
  for (const auto* world : {"stairs-dock", "stairs-landing"}) {
    for (const auto* mode : {"safe", "full"}) {
      auto setup = shipped_setup(world);
      setup.config.oi_mode = mode;
      // 12 trials a case (bench/stairs.sh runs 500); 4 in a sanitizer build, where 12 a
      // case took over the suite's 300 s with the hold.
      const int per_case = trial_divisor > 1 ? 4 : 12;
      const auto s = run(setup, per_case * trial_divisor);
      EXPECT_EQ(s.falls, 0) << world << " " << mode;
      EXPECT_LT(s.max_at_edge_s, 10.0) << world << " " << mode;
      EXPECT_GE(s.successes, per_case - 2) << world << " " << mode;
    }
  }
}

// bench/RESULTS.md (session 8), 500 trials a side: RMS error 13.7 / 14.0 mm, away
// from any wall 8.7% / 10.9% of the following time, 0.002 / 0.001 bumps per metre, no trial
// with a dwell over 10 s.
TEST(Guards, WallFollowingOnEitherSideHoldsTheWallAndLeavesTheAcuteCorner) {
  struct Claim {
    const char* side;
    double rms_mm, bumps_per_m, away_fraction;
  };
  for (const auto& claim :
       {Claim{"right", 13.7, 0.002, 0.087}, Claim{"left", 14.0, 0.001, 0.109}}) {
    auto setup = shipped_setup("corners");
    setup.config.behaviours.erase(setup.config.behaviours.begin());  // no dock here
    setup.config.behaviours[1].params.set("side", std::string(claim.side));
    const auto s = run(setup, 30, 120.0, claim.side == std::string("right") ? 0 : 1, 10);
    ASSERT_GT(s.wall_samples, 100U) << claim.side << ": it never held a wall";
    // The RMS error pools all trials, and a few trials carry most of it: like a median it
    // strays with the trial count (10 in a sanitizer build, 30 here).
    const double stray = std::max(0.2, 2.0 / std::sqrt(static_cast<double>(s.trials)));
    EXPECT_LT(s.wall_error_rms_mm, (1 + stray) * claim.rms_mm) << claim.side;
    EXPECT_LT(s.wall_away_fraction, 1.2 * claim.away_fraction) << claim.side;
    EXPECT_LE(s.max_dwell_s, 10.0) << claim.side;
    // Bumps are counted over the metres driven: the Poisson bound at the claimed rate.
    EXPECT_LE(s.mean_bumps * s.trials, allowed_count(claim.bumps_per_m, s.distance_m))
        << claim.side;
  }
}

}  // namespace
}  // namespace behave::sim
