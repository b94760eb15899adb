// Loose guards against regressions in the shipped behaviours, with the shipped config in the
// shipped worlds through the lockstep runner. The goals themselves (≥ 99% over 500 trials,
// and so on) are measured by bench/behaviours.sh and recorded in bench/RESULTS.md.
#include <gtest/gtest.h>

#include "behave/core/config.hpp"
#include "behave/sim/runner.hpp"
#include "behave/sim/world_loader.hpp"

namespace behave::sim {
namespace {

std::string source(const std::string& path) {
  return std::string(BEHAVE_SOURCE_DIR) + "/" + path;
}

RunSetup shipped_setup(const std::string& world) {
  auto w = load_world(source("config/worlds/" + world + ".toml"));
  auto c = core::load_config(source("config/behaved.toml"));
  EXPECT_TRUE(w && c);
  return {std::move(*w), std::move(*c), BEHAVE_PLUGIN_DIR};
}

Summary run(const RunSetup& setup, int trials, double limit_s = 300.0, int start = -1) {
  std::vector<TrialResult> results;
  for (int i = 0; i < trials; ++i) {
    TrialOptions t;
    t.seed = 1000 + static_cast<std::uint64_t>(i);  // not the benchmark's seeds
    t.time_limit_s = limit_s;
    t.start_index = start;
    auto r = run_trial(setup, t);
    EXPECT_TRUE(r) << r.error();
    if (r) results.push_back(*r);
  }
  return summarise(results, setup.world.has_dock);
}

TEST(Guards, TheShippedBehavioursDockFromTheOriginalsApproachAndStayDocked) {
  const auto s = run(shipped_setup("dock-approach"), 50);
  EXPECT_GE(s.success_rate, 0.9);
  EXPECT_EQ(s.left_dock_after_contact, 0);
}

TEST(Guards, TheShippedBehavioursFindAndReachTheDockInTheSeedArena) {
  const auto s = run(shipped_setup("seed-arena"), 50);
  EXPECT_GE(s.success_rate, 0.9);
  EXPECT_EQ(s.quarantines, 0U) << "the memory budgets are metered in the runner too";
}

TEST(Guards, TheShippedBehavioursFindAndReachTheDockInAFurnishedRoom) {
  const auto s = run(shipped_setup("room"), 40);
  EXPECT_GE(s.success_rate, 0.85);
  EXPECT_EQ(s.quarantines, 0U);
}

// Docking beside a stairwell, in Full mode, where only behaved's safety filter stands
// between the robot and the drop: no fall, and no trial held at the edge. (Before the filter
// and docking's own cliff handling, Safe mode left robots frozen at this edge for minutes.)
TEST(Guards, BesideAStairwellNothingFallsOrFreezesAtTheEdgeInSafeOrFullMode) {
  for (const auto* world : {"stairs-dock", "stairs-landing"}) {
    for (const auto* mode : {"safe", "full"}) {
      auto setup = shipped_setup(world);
      setup.config.oi_mode = mode;
      // 12 trials a case keeps the sanitizer build inside its time (bench/stairs.sh runs 2 000).
      const auto s = run(setup, 12);
      EXPECT_EQ(s.falls, 0) << world << " " << mode;
      EXPECT_LT(s.max_at_edge_s, 10.0) << world << " " << mode;
      EXPECT_GE(s.successes, 10) << world << " " << mode;
    }
  }
}

TEST(Guards, WallFollowingOnEitherSideHoldsTheWallAndLeavesTheAcuteCorner) {
  for (const auto* side : {"right", "left"}) {
    auto setup = shipped_setup("corners");
    setup.config.behaviours.erase(setup.config.behaviours.begin());  // no dock here
    setup.config.behaviours[1].params.set("side", std::string(side));
    const auto s = run(setup, 10, 120.0, side == std::string("right") ? 0 : 1);
    EXPECT_LT(s.wall_error_rms_mm, 30.0) << side;
    EXPECT_LT(s.max_dwell_s, 15.0) << side;
    EXPECT_LT(s.bumps_per_m, 0.2) << side;
  }
}

}  // namespace
}  // namespace behave::sim
