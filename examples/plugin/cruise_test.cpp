// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// cruise's own unit test, with the SDK's helper (behave/testing.hpp): cruise.cpp is compiled
// into this executable, and the rig makes the behaviour from its BEHAVE_PLUGIN descriptor.
// No robot, no daemon, no test framework: `ctest` runs it.
#include <cstdio>
#include <string>

#include <behave/testing.hpp>

namespace {

int failures = 0;

void expect(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "FAILED: %s\n", what.c_str());
    ++failures;
  }
}

void refuses_a_bad_speed() {
  behave::testing::PluginRig rig(behave_plugin_descriptor());
  expect(!rig.configure({{"speed_mm_s", -5.0}}), "a negative speed is refused");
  expect(!rig.configure({{"sped_mm_s", 100.0}}), "a misspelt param is refused");
  expect(static_cast<bool>(rig.configure({{"speed_mm_s", 200.0}})), "200 mm/s is taken");
}

void cruises_in_the_open_and_slows_near_a_wall() {
  behave::testing::PluginRig rig(behave_plugin_descriptor());
  expect(static_cast<bool>(rig.configure({{"speed_mm_s", 200.0}})), "configured");
  behave::testing::ScriptedFrames frames;
  frames
      .hold(behave::SensorFrame{}, 10)  // open floor
      .then([](behave::SensorFrame& f) { f.light_bump_centre_left_signal = 1000; }, 10)
      .then([](behave::SensorFrame& f) { f.light_bump_centre_right_signal = 4000; }, 10);
  const auto proposals = rig.run(frames);
  expect(proposals.size() == 30, "one proposal per tick");
  for (const auto& p : proposals)
    expect(p && p->action.view() == "cruise", "it always proposes cruise");
  expect(proposals[0]->drive.left_mm_s == 200.0, "full speed in the open");
  expect(proposals[15]->drive.left_mm_s == 100.0, "half speed at a centre signal of 1000");
  expect(proposals[25]->drive.left_mm_s == 50.0, "a quarter, never less, right at a wall");
  expect(proposals[25]->drive.left_mm_s == proposals[25]->drive.right_mm_s, "straight");
}

}  // namespace

int main() {
  refuses_a_bad_speed();
  cruises_in_the_open_and_slows_near_a_wall();
  if (failures == 0) std::puts("cruise_test: all passed");
  return failures == 0 ? 0 : 1;
}
