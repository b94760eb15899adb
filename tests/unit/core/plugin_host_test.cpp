// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The plugin host: the real loader on real .so files, and the guard around every call.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <random>

#include "behave/core/guarded_behaviour.hpp"
#include "behave/core/plugin_preflight.hpp"
#include "support/core_fixtures.hpp"

namespace behave::core {
namespace {

using test::scripted;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

std::optional<Proposal> step_once(GuardedBehaviour& b, NowFn clock = test::fake_now) {
  static SensorFrame frame;
  std::mt19937_64 rng(1);
  return b.step(Context{frame, TimePoint{}, 15ms, false, rng}, clock);
}

std::chrono::nanoseconds steady_now() {
  return std::chrono::steady_clock::now().time_since_epoch();
}

TEST(PluginLoader, LoadsARealPluginAndReadsItsDescriptor) {
  auto plugin = load_plugin(test::test_plugin("test_scripted"), "");
  ASSERT_TRUE(plugin) << plugin.error();
  EXPECT_STREQ(plugin->descriptor().name, "scripted");
  EXPECT_EQ(plugin->descriptor().abi_version, sdk_abi_version);
}

// Entry points that misbehave: a clear error naming the path, never a crash.
TEST(PluginLoader, ACreateThatReturnsNullIsAnErrorNamingThePath) {
  auto plugin = load_plugin(test::test_plugin("test_null_create"), "");
  ASSERT_FALSE(plugin);
  EXPECT_THAT(plugin.error(), HasSubstr("test_null_create.so: create() returned null"));
}

TEST(PluginLoader, ACreateThatThrowsIsAnErrorNamingThePath) {
  auto plugin = load_plugin(test::test_plugin("test_throwing_create"), "");
  ASSERT_FALSE(plugin);
  EXPECT_THAT(plugin.error(),
              HasSubstr("test_throwing_create.so: create() threw: create exploded"));
}

// It throws out of dlopen, which ends the process: the preflight loads it in a child.
BehaviourConfig entry(const std::string& plugin, const std::string& fault = "") {
  BehaviourConfig b;
  b.name = "b";
  b.plugin = test::test_plugin(plugin);
  if (!fault.empty()) b.params.set("fault", fault);
  return b;
}

TEST(PluginLoader, AStaticInitialiserThatThrowsIsFoundByThePreflightNamingThePath) {
  const auto checked = preflight_plugin(entry("test_throwing_static"), "");
  ASSERT_FALSE(checked);
  EXPECT_THAT(checked.error(), HasSubstr("test_throwing_static.so ended the process with"));
  EXPECT_THAT(checked.error(), HasSubstr("a static initialiser threw"));
  EXPECT_TRUE(preflight_plugin(entry("test_scripted"), ""));
}

// Its configure runs in the child too: an exit there is reported as configure's, by path.
TEST(PluginLoader, AConfigureThatExitsIsFoundByThePreflightNamingThePath) {
  const auto checked = preflight_plugin(entry("test_hostile", "exit_in_configure"), "");
  ASSERT_FALSE(checked);
  EXPECT_THAT(checked.error(), HasSubstr("its configure, in "));
  EXPECT_THAT(checked.error(), HasSubstr("test_hostile.so, called exit()"));
  EXPECT_TRUE(preflight_plugin(entry("test_hostile", "loop"), ""));
}

TEST(PluginLoader, FindsAPluginByNameInThePluginDirectory) {
  auto plugin = load_plugin("test_scripted", BEHAVE_TEST_PLUGIN_DIR);
  ASSERT_TRUE(plugin) << plugin.error();
  EXPECT_THAT(plugin->path(), HasSubstr("test-plugins/test_scripted.so"));
}

TEST(PluginLoader, RefusesAWrongAbiWithAClearMessage) {
  auto plugin = load_plugin(test::test_plugin("test_wrong_abi"), "");
  ASSERT_FALSE(plugin);
  EXPECT_THAT(plugin.error(),
              HasSubstr("was built for behave SDK ABI " + std::to_string(sdk_abi_version + 1)));
  EXPECT_THAT(plugin.error(), HasSubstr("rebuild the plugin"));
}

TEST(PluginLoader, RefusesASharedObjectWithoutTheEntryPoint) {
  auto plugin = load_plugin(test::test_plugin("test_no_entry"), "");
  ASSERT_FALSE(plugin);
  EXPECT_THAT(plugin.error(), HasSubstr("exports no behave_plugin_descriptor()"));
}

TEST(PluginLoader, AMissingFileNamesThePathItLookedFor) {
  auto plugin = load_plugin("nonexistent", "/opt/plugins");
  ASSERT_FALSE(plugin);
  EXPECT_THAT(plugin.error(), HasSubstr("/opt/plugins/nonexistent.so"));
}

// A search path: the first directory that has the plugin wins, so a local copy overrides
// the package's; when none has it, the error names every place looked.
TEST(PluginLoader, ASearchPathTakesTheFirstDirectoryThatHasThePlugin) {
  const auto local = std::filesystem::temp_directory_path() /
                     ("behave-local-plugins-" + std::to_string(::getpid()));
  std::filesystem::create_directories(local);
  std::filesystem::copy_file(test::test_plugin("test_scripted"), local / "mine.so",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string path =
      "/nonexistent/plugins.d:" + local.string() + ":" + std::string(BEHAVE_TEST_PLUGIN_DIR);
  EXPECT_EQ(resolve_plugin_path("mine", path), (local / "mine.so").string());
  EXPECT_EQ(resolve_plugin_path("test_scripted", path),
            std::string(BEHAVE_TEST_PLUGIN_DIR) + "/test_scripted.so");
  EXPECT_TRUE(load_plugin("mine", path));
  auto missing = load_plugin("absent", path);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error(), HasSubstr("/nonexistent/plugins.d/absent.so, " + local.string() +
                                         "/absent.so, " + BEHAVE_TEST_PLUGIN_DIR + "/absent.so"));
  std::filesystem::remove_all(local);
}

TEST(PluginLoader, ANonElfFileIsAnError) {
  auto plugin = load_plugin(std::string(BEHAVE_SOURCE_DIR) + "/README.md", "");
  ASSERT_FALSE(plugin);
  EXPECT_THAT(plugin.error(), HasSubstr("cannot load"));
}

TEST(Guard, PassesAGoodProposalThrough) {
  auto b = scripted("ok",
                    {{"left_mm_s", 120.0}, {"right_mm_s", -80.0}, {"action", std::string("turn")}});
  const auto p = step_once(b);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->drive, (DriveCommand{120, -80}));
  EXPECT_EQ(p->action.view(), "turn");
  EXPECT_EQ(b.stats().steps, 1U);
}

TEST(Guard, ConfigureErrorsAreReported) {
  auto plugin = load_plugin(test::test_plugin("test_scripted"), "");
  GuardedBehaviour refuses("r", std::move(*plugin), {}, true, false);
  const auto status = refuses.configure(test::make_params({{"fault", std::string("refuse")}}));
  ASSERT_FALSE(status);
  EXPECT_THAT(status.error(), HasSubstr("behaviour 'r': refusing"));
}

TEST(Guard, AThrowingConfigureIsCaught) {
  auto plugin = load_plugin(test::test_plugin("test_scripted"), "");
  GuardedBehaviour b("t", std::move(*plugin), {}, true, false);
  const auto status = b.configure(test::make_params({{"fault", std::string("throw_configure")}}));
  ASSERT_FALSE(status);
  EXPECT_THAT(status.error(), HasSubstr("test_scripted.so threw: configure exploded"));
}

TEST(Guard, AnUnknownParamIsAnError) {
  auto plugin = load_plugin(test::test_plugin("test_scripted"), "");
  GuardedBehaviour b("u", std::move(*plugin), {}, true, false);
  Params p;
  p.set("lfet_mm_s", 1.0, "behaved.toml:12:1");
  const auto status = b.configure(p);
  ASSERT_FALSE(status);
  EXPECT_THAT(status.error(),
              HasSubstr("behaved.toml:12:1: behaviour 'u': params.lfet_mm_s: unknown parameter"));
}

TEST(Guard, AMistypedParamIsAnError) {
  auto plugin = load_plugin(test::test_plugin("test_scripted"), "");
  GuardedBehaviour b("m", std::move(*plugin), {}, true, false);
  const auto status = b.configure(test::make_params({{"left_mm_s", std::string("fast")}}));
  ASSERT_FALSE(status);
  EXPECT_THAT(status.error(), HasSubstr("params.left_mm_s: expected a number"));
}

TEST(Guard, AThrowingStepIsCaughtAndQuarantinedAfterThreeStrikes) {
  auto b = scripted("thrower", {{"fault", std::string("throw")}});
  EXPECT_FALSE(step_once(b));
  EXPECT_FALSE(step_once(b));
  EXPECT_FALSE(b.quarantined());
  EXPECT_FALSE(step_once(b));
  EXPECT_TRUE(b.quarantined());
  EXPECT_THAT(std::string(b.quarantine_reason()), HasSubstr("step threw an exception (3 times)"));
  const auto steps = b.stats().steps;
  step_once(b);
  EXPECT_EQ(b.stats().steps, steps);  // a quarantined behaviour is not called again
}

TEST(Guard, ANanDriveIsRejectedAndQuarantined) {
  auto b = scripted("nan", {{"fault", std::string("nan")}});
  for (int i = 0; i < 3; ++i)
    EXPECT_FALSE(step_once(b));
  EXPECT_TRUE(b.quarantined());
  EXPECT_THAT(std::string(b.quarantine_reason()), HasSubstr("non-finite or out-of-range"));
}

TEST(Guard, AnOutOfRangeDriveIsRejected) {
  auto b = scripted("fast", {{"fault", std::string("too_fast")}});
  EXPECT_FALSE(step_once(b));
  EXPECT_EQ(b.strikes(), 1);
}

TEST(Guard, ARealOverrunPastTheBudgetIsQuarantined) {
  GuardPolicy policy;
  policy.step_budget = 1ms;
  auto b = scripted("slow", {{"fault", std::string("overrun")}, {"overrun_us", std::int64_t{3000}}},
                    false, policy);
  EXPECT_TRUE(step_once(b, steady_now));  // late answers are still used until quarantine
  EXPECT_TRUE(step_once(b, steady_now));
  EXPECT_FALSE(step_once(b, steady_now));
  EXPECT_TRUE(b.quarantined());
  EXPECT_THAT(std::string(b.quarantine_reason()), HasSubstr("exceeded its time budget"));
  EXPECT_GE(b.stats().max, 3ms);
}

GuardedBehaviour sleeper(std::int64_t sleep_ms, GuardPolicy policy) {
  auto plugin = load_plugin(test::test_plugin("test_hostile"), "");
  EXPECT_TRUE(plugin) << plugin.error();
  GuardedBehaviour b("sleeper", std::move(*plugin), policy, true, false);
  Params p;
  p.set("fault", std::string("sleep"));
  p.set("after_steps", std::int64_t{0});
  p.set("sleep_ms", sleep_ms);
  p.set("drive_mm_s", 100.0);
  EXPECT_TRUE(b.configure(p));
  return b;
}

std::optional<Proposal> step_timed(GuardedBehaviour& b) {
  static SensorFrame frame;
  std::mt19937_64 rng(1);
  // CPU time stands still (a sleeping step uses none); wall time is real.
  return b.step(Context{frame, TimePoint{}, 15ms, false, rng}, test::fake_now, steady_now);
}

TEST(Guard, AStepThatSleepsOverItsWallBudgetThreeTimesInARowIsQuarantined) {
  GuardPolicy policy;
  policy.wall_budget = 5ms;
  auto b = sleeper(20, policy);
  EXPECT_TRUE(step_timed(b));
  EXPECT_TRUE(step_timed(b));
  EXPECT_FALSE(step_timed(b));
  EXPECT_TRUE(b.quarantined());
  EXPECT_THAT(std::string(b.quarantine_reason()), HasSubstr("wall-time budget"));
}

TEST(Guard, WallOverrunsThatAreNotInARowAreForgiven) {
  GuardPolicy policy;
  policy.wall_budget = 5ms;
  auto b = sleeper(20, policy);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(step_timed(b));
    EXPECT_TRUE(step_timed(b));
    // A quick step in between (fake wall clock: no time passes) resets the run.
    static SensorFrame frame;
    std::mt19937_64 rng(1);
    EXPECT_TRUE(
        b.step(Context{frame, TimePoint{}, 15ms, false, rng}, test::fake_now, test::fake_now));
  }
  EXPECT_FALSE(b.quarantined());
}

// A fake allocator count: each step keeps `kept_per_step` bytes (the meter is read before
// and after every step).
std::int64_t kept_per_step = 0;
std::int64_t held_reads = 0;
std::int64_t fake_held() {
  return (held_reads++ + 1) / 2 * kept_per_step;
}

std::optional<Proposal> step_metered(GuardedBehaviour& b) {
  static SensorFrame frame;
  std::mt19937_64 rng(1);
  return b.step(Context{frame, TimePoint{}, 15ms, false, rng}, test::fake_now, nullptr, fake_held);
}

TEST(Guard, AStepThatKeepsMoreThanItsPerStepMemoryBudgetThreeTimesIsQuarantined) {
  held_reads = 0;
  kept_per_step = 100 * 1024;  // a 100 KiB leak each step; the budget is 64 KiB
  auto b = scripted("leaky");
  EXPECT_TRUE(step_metered(b));
  EXPECT_TRUE(step_metered(b));
  EXPECT_FALSE(b.quarantined());
  EXPECT_FALSE(step_metered(b));
  EXPECT_TRUE(b.quarantined());
  EXPECT_THAT(std::string(b.quarantine_reason()), HasSubstr("per-step budget"));
  EXPECT_EQ(b.stats().held_bytes, 3 * kept_per_step);
}

TEST(Guard, ASlowLeakIsQuarantinedOnceItHoldsMoreThanItsMemoryBudget) {
  held_reads = 0;
  kept_per_step = 1024;  // under the per-step budget, but it adds up
  GuardPolicy policy;
  policy.memory_budget_bytes = 64 * 1024;
  auto b = scripted("slow_leak", {}, false, policy);
  for (int i = 0; i < 64; ++i)
    ASSERT_TRUE(step_metered(b)) << i;
  EXPECT_FALSE(step_metered(b));  // the 65th KiB
  EXPECT_TRUE(b.quarantined());
  EXPECT_THAT(std::string(b.quarantine_reason()), HasSubstr("holds more memory than its budget"));
}

TEST(Guard, MemoryThatIsFreedAgainIsNotHeldAgainstIt) {
  held_reads = 0;
  kept_per_step = 0;  // allocates and frees within the step: nothing kept
  auto b = scripted("tidy");
  for (int i = 0; i < 1000; ++i)
    ASSERT_TRUE(step_metered(b));
  EXPECT_EQ(b.stats().held_bytes, 0);
}

// A quarantine from outside the tick (a stuck step, persisted) and enable clearing it.
TEST(Guard, EnablingAQuarantinedBehaviourClearsItsQuarantine) {
  auto b = scripted("stuck_before");
  b.quarantine("stuck in step over 1000 ms before a restart");
  EXPECT_TRUE(b.quarantined());
  EXPECT_FALSE(step_once(b));
  EXPECT_EQ(b.stats().steps, 0U);
  b.set_enabled(true);
  EXPECT_FALSE(b.quarantined());
  EXPECT_EQ(std::string(b.quarantine_reason()), "");
  EXPECT_TRUE(step_once(b));
}

TEST(Guard, ADisabledBehaviourIsNotStepped) {
  auto b = scripted("off");
  b.set_enabled(false);
  EXPECT_FALSE(step_once(b));
  EXPECT_EQ(b.stats().steps, 0U);
}

}  // namespace
}  // namespace behave::core
