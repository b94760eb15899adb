// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Scripted behaviours (the real test_scripted.so through the real loader), a fake clock
// and sensor frames for the control core's tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include <map>
#include <string>

#include "behave/core/controller.hpp"
#include "behave/core/plugin_loader.hpp"
#include "behave/geometry.hpp"

namespace behave::test {

using namespace std::chrono_literals;

// The fake step clock: tests move it; the guard reads it.
inline std::chrono::nanoseconds fake_step_clock{0};
inline std::chrono::nanoseconds fake_now() {
  return fake_step_clock;
}

inline std::string test_plugin(const std::string& name) {
  return std::string(BEHAVE_TEST_PLUGIN_DIR) + "/" + name + ".so";
}

using ParamMap = std::map<std::string, Params::Value>;

inline Params make_params(const ParamMap& values) {
  Params p;
  for (const auto& [key, value] : values)
    p.set(key, value);
  return p;
}

inline core::GuardedBehaviour scripted(const std::string& name, const ParamMap& params = {},
                                       bool preempts_manual = false,
                                       core::GuardPolicy policy = {}) {
  auto plugin = core::load_plugin(test_plugin("test_scripted"), "");
  if (!plugin) ADD_FAILURE() << plugin.error();
  core::GuardedBehaviour b(name, std::move(*plugin), policy, true, preempts_manual);
  const auto status = b.configure(make_params(params));
  if (!status) ADD_FAILURE() << status.error();
  return b;
}

inline TimePoint at(std::chrono::milliseconds t) {
  return TimePoint(t);
}

// A fresh frame stamped at `now` from a robot in `mode`.
// The 16-bit encoder count a wheel that has turned `mm` reports (wrapping, as the OI's do).
inline std::uint16_t encoder_counts(double mm) {
  return static_cast<std::uint16_t>(
      static_cast<long long>(std::llround(mm / create2::mm_per_encoder_count)) & 0xFFFF);
}

inline SensorFrame frame_at(TimePoint now, OiMode mode = OiMode::safe) {
  SensorFrame f;
  f.stamp = now;
  f.present.bits = ~std::uint64_t{0};  // as if every packet came
  f.oi_mode = mode;
  return f;
}

}  // namespace behave::test
