// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behave-sim run, the command behind every recorded behaviour figure: the real binary, the
// shipped config and plugins, its JSON and its text.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <vector>

#include "support/process.hpp"

namespace behave {
namespace {

using nlohmann::json;
using test::Process;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

std::vector<std::string> run_args(const std::string& world, std::vector<std::string> more) {
  std::vector<std::string> argv{
      BEHAVE_SIM_BIN, "run",
      "--world",      std::string(BEHAVE_SOURCE_DIR) + "/config/worlds/" + world + ".toml",
      "--config",     std::string(BEHAVE_SOURCE_DIR) + "/config/behaved.toml",
      "--plugin-dir", BEHAVE_SHIPPED_PLUGIN_DIR};
  argv.insert(argv.end(), more.begin(), more.end());
  return argv;
}

TEST(SimRun, JsonGivesOneLinePerTrialThenASummaryThatAddsThemUp) {
  Process run(run_args("dock-approach", {"--trials", "4", "--seed", "20", "--json"}));
  std::vector<json> trials;
  std::optional<json> summary;
  while (auto line = run.read_line(60s)) {
    const auto j = json::parse(*line);
    if (j["class"] == "TRIAL") trials.push_back(j);
    if (j["class"] == "SUMMARY") summary = j;
  }
  EXPECT_EQ(run.wait_exit(10s), 0) << run.stderr_text();
  ASSERT_EQ(trials.size(), 4U);
  ASSERT_TRUE(summary);
  int successes = 0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& t = trials[i];
    EXPECT_EQ(t["seed"], 20 + i);  // trial i uses seed + i
    const bool success = t["docked"] && !t["left_dock_after_contact"] && t["charging_at_end"];
    EXPECT_EQ(t["success"], success);
    successes += success;
    if (t["docked"]) {
      // The hold after the first charge (60 s by default) is part of the trial.
      EXPECT_GE(t["simulated_s"].get<double>(), t["time_to_dock_s"].get<double>() + 60.0 - 0.02);
    }
  }
  EXPECT_EQ((*summary)["trials"], 4);
  EXPECT_EQ((*summary)["successes"], successes);
  EXPECT_EQ((*summary)["hold_s"], 60.0);
  int roll_offs = 0, drive_offs = 0, charging_losses = 0;
  for (const auto& t : trials) {
    roll_offs += t["roll_offs"].get<int>();
    drive_offs += t["drive_offs"].get<int>();
    charging_losses += t["charging_losses"].get<int>();
  }
  EXPECT_EQ((*summary)["roll_offs"], roll_offs);
  EXPECT_EQ((*summary)["drive_offs"], drive_offs);
  EXPECT_EQ((*summary)["charging_losses"], charging_losses);
  EXPECT_GT(successes, 0);
}

// --hold sets how long a docked trial goes on after its first charging.
TEST(SimRun, HoldSetsHowLongADockedTrialGoesOn) {
  Process run(
      run_args("dock-approach", {"--trials", "1", "--seed", "20", "--json", "--hold", "3"}));
  const auto line = run.read_line(60s);
  ASSERT_TRUE(line);
  const auto t = json::parse(*line);
  ASSERT_TRUE(t["docked"]);
  EXPECT_NEAR(t["simulated_s"].get<double>(), t["time_to_dock_s"].get<double>() + 3.0, 0.05);
  EXPECT_EQ(run.wait_exit(30s), 0);
}

// No trial docked: the median time to dock is no figure at all, not 0.0 s.
TEST(SimRun, WithNothingDockedThereIsNoMedianTimeToDock) {
  Process json_run(run_args("room", {"--trials", "1", "--time-limit", "1", "--json"}));
  const auto lines = [&] {
    std::vector<std::string> all;
    while (auto line = json_run.read_line(60s))
      all.push_back(*line);
    return all;
  }();
  ASSERT_EQ(lines.size(), 2U);
  const auto summary = json::parse(lines[1]);
  EXPECT_EQ(summary["successes"], 0);
  EXPECT_TRUE(summary["median_time_to_dock_s"].is_null());
  Process text(run_args("room", {"--trials", "1", "--time-limit", "1"}));
  const auto line = text.read_line(60s);
  ASSERT_TRUE(line);
  EXPECT_THAT(*line, HasSubstr("no trial docked"));
  EXPECT_THAT(*line, ::testing::Not(HasSubstr("median")));
  EXPECT_EQ(text.wait_exit(10s), 0);
}

// A missing --svg directory is refused before any trial runs, not found after them.
TEST(SimRun, AMissingSvgDirectoryIsRefused) {
  Process run(run_args("room", {"--trials", "1", "--svg", "/nonexistent/svg-dir"}));
  EXPECT_EQ(run.wait_exit(30s), 2);
  EXPECT_THAT(run.stderr_text(), HasSubstr("/nonexistent/svg-dir: not a directory"));
}

TEST(SimRun, TheSameSeedGivesTheSameTrial) {
  Process a(run_args("seed-arena", {"--trials", "1", "--seed", "5", "--json"}));
  Process b(run_args("seed-arena", {"--trials", "1", "--seed", "5", "--json"}));
  const auto first = a.read_line(60s), second = b.read_line(60s);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(*first, *second);
}

// All the lines of a run's output, in order.
std::vector<std::string> lines_of(Process& run) {
  std::vector<std::string> lines;
  while (auto line = run.read_line(120s))
    lines.push_back(*line);
  return lines;
}

// Trials taken by two threads at once give every seed the same trial, in the same order.
TEST(SimRun, TwoJobsGiveEverySeedTheSameTrialAsOne) {
  // Short trials and a short hold: the identity, not the docking, is what is compared (and
  // a sanitizer build runs them some 75 times slower).
  const std::vector<std::string> shorter{"--trials",     "6",  "--seed", "3", "--json",
                                         "--time-limit", "60", "--hold", "5"};
  auto with_jobs = shorter;
  with_jobs.insert(with_jobs.end(), {"--jobs", "2"});
  Process one(run_args("room", shorter));
  Process two(run_args("room", with_jobs));
  const auto serial = lines_of(one), parallel = lines_of(two);
  EXPECT_EQ(one.wait_exit(60s), 0) << one.stderr_text();
  EXPECT_EQ(two.wait_exit(60s), 0) << two.stderr_text();
  ASSERT_EQ(serial.size(), 7U);  // six trials and the summary
  EXPECT_EQ(serial, parallel);
}

TEST(SimRun, ATraceNeedsOneJob) {
  Process run(run_args("room", {"--trials", "2", "--jobs", "2", "--trace", "/dev/null"}));
  EXPECT_EQ(run.wait_exit(10s), 2);
  EXPECT_THAT(run.stderr_text(), HasSubstr("--jobs 1"));
}

TEST(SimRun, VersionSaysWhichReleaseItIs) {
  Process run({BEHAVE_SIM_BIN, "--version"});
  const auto line = run.read_line(10s);
  EXPECT_EQ(run.wait_exit(10s), 0);
  ASSERT_TRUE(line);
  EXPECT_THAT(*line, ::testing::MatchesRegex("behave-sim [0-9]+\\.[0-9]+\\.[0-9]+"));
}

TEST(SimRun, TextSaysWhatWasMeasuredAndABadSetIsRefused) {
  Process text(run_args("dock-approach", {"--trials", "2"}));
  const auto line = text.read_line(60s);
  ASSERT_TRUE(line);
  EXPECT_THAT(*line, HasSubstr("2 trials of dock-approach: docked"));
  EXPECT_THAT(*line, HasSubstr("in the 60 s after charging"));
  EXPECT_THAT(*line, ::testing::ContainsRegex("[0-9]+ rolled off, [0-9]+ drove off"));
  EXPECT_THAT(*line, HasSubstr("lost charging on it"));
  EXPECT_EQ(text.wait_exit(10s), 0);
  Process bad(run_args("dock-approach", {"--trials", "1", "--set", "dock.buoy_lobe_deg=nan"}));
  EXPECT_EQ(bad.wait_exit(30s), 1);
  EXPECT_THAT(bad.stderr_text(), HasSubstr("dock.buoy_lobe_deg"));
}

}  // namespace
}  // namespace behave
