// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The control thread must not allocate in steady state: count operator new per tick.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "behave/core/controller.hpp"
#include "behave/core/plugin_loader.hpp"

namespace {
thread_local bool counting = false;
thread_local std::size_t allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace behave::core {
namespace {

using namespace std::chrono_literals;

std::chrono::nanoseconds steady_now() {
  return std::chrono::steady_clock::now().time_since_epoch();
}

GuardedBehaviour scripted(const std::string& name, const std::string& propose) {
  auto plugin = load_plugin(std::string(BEHAVE_TEST_PLUGIN_DIR) + "/test_scripted.so", "");
  GuardedBehaviour b(name, std::move(*plugin), {}, true, false);
  Params p;
  p.set("propose", propose);
  EXPECT_TRUE(b.configure(p));
  return b;
}

TEST(ControlThread, ASteadyStateTickAllocatesNothing) {
  std::vector<GuardedBehaviour> v;
  v.push_back(scripted("a", "on_bump"));
  v.push_back(scripted("b", "never"));
  v.push_back(scripted("c", "always"));
  Controller controller({}, std::move(v), steady_now);
  SensorFrame frame;
  frame.oi_mode = OiMode::safe;
  frame.present.bits = ~std::uint64_t{0};
  for (int t = 0; t < 10; ++t) {  // warm-up: first activation, first arbitration
    frame.stamp = TimePoint(std::chrono::milliseconds(15 * t));
    controller.step(frame, frame.stamp);
  }
  counting = true;
  for (int t = 10; t < 2010; ++t) {
    frame.stamp = TimePoint(std::chrono::milliseconds(15 * t));
    frame.bump_left = t % 50 < 5;
    const ControlRequest request{};  // a mode request for no change
    auto out = controller.step(frame, frame.stamp, std::span(&request, 1));
    (void)out;
  }
  counting = false;
  EXPECT_EQ(allocations, 0U) << "allocations in 2000 ticks";
}

GuardedBehaviour shipped(const std::string& name) {
  auto plugin = load_plugin(name, BEHAVE_PLUGIN_DIR);
  EXPECT_TRUE(plugin) << plugin.error();
  GuardedBehaviour b(name, std::move(*plugin), {}, true, false);
  EXPECT_TRUE(b.configure(Params{}));
  return b;
}

TEST(ControlThread, TheShippedBehavioursAllocateNothingPerTick) {
  std::vector<GuardedBehaviour> v;
  v.push_back(shipped("docking"));
  v.push_back(shipped("obstacle_avoidance"));
  v.push_back(shipped("wall_following"));
  Controller controller({}, std::move(v), steady_now);
  SensorFrame frame;
  frame.oi_mode = OiMode::safe;
  frame.present.bits = ~std::uint64_t{0};
  const auto tick = [&](int t) {
    frame.stamp = TimePoint(std::chrono::milliseconds(15 * t));
    // Walls come and go, bumps happen, the dock's beams appear: every branch gets a turn.
    frame.light_bump_right_signal = static_cast<std::uint16_t>((t * 37) % 1500);
    frame.light_bump_centre_left_signal = static_cast<std::uint16_t>(t % 200 < 20 ? 900 : 0);
    frame.bump_left = t % 300 == 0;
    frame.ir_left = {static_cast<std::uint8_t>(t % 500 < 100 ? 164 : 0)};
    frame.ir_right = {static_cast<std::uint8_t>(t % 500 < 100 ? 168 : 0)};
    frame.ir_omni = {static_cast<std::uint8_t>(t % 700 < 50 ? 172 : 0)};
    controller.step(frame, frame.stamp);
  };
  for (int t = 0; t < 10; ++t)
    tick(t);
  counting = true;
  for (int t = 10; t < 5010; ++t)
    tick(t);
  counting = false;
  EXPECT_EQ(allocations, 0U) << "allocations in 5000 ticks";
}

}  // namespace
}  // namespace behave::core
