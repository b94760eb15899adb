// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// ParamBinder: each key bound once to its field, with bounds; errors name the key.
#include "behave/param_binder.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace behave {
namespace {

Params with(const std::string& key, Params::Value value) {
  Params p;
  p.set(key, std::move(value));
  return p;
}

TEST(ParamBinder, AnAbsentKeyKeepsTheFieldsDefault) {
  Params p;
  double speed = 120;
  ParamBinder bind(p);
  bind.number("forward_mm_s", speed, {.above = 0, .max = 500});
  EXPECT_TRUE(bind.status());
  EXPECT_EQ(speed, 120);
}

TEST(ParamBinder, AValueInBoundsIsTakenIntegersAsNumbersToo) {
  const auto p = with("forward_mm_s", std::int64_t{200});
  double speed = 120;
  ParamBinder bind(p);
  EXPECT_TRUE(bind.number("forward_mm_s", speed, {.above = 0, .max = 500}).status());
  EXPECT_EQ(speed, 200);
}

TEST(ParamBinder, OutOfBoundsNamesTheKeyAndKeepsTheDefault) {
  for (double bad : {0.0, -5.0, 501.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    const auto p = with("forward_mm_s", bad);
    double speed = 120;
    ParamBinder bind(p);
    const auto status = bind.number("forward_mm_s", speed, {.above = 0, .max = 500}).status();
    ASSERT_FALSE(status) << bad;
    EXPECT_EQ(status.error().rfind("forward_mm_s: must be a finite number > 0 and <= 500", 0), 0U)
        << status.error();
    EXPECT_EQ(speed, 120);
  }
}

TEST(ParamBinder, TheFirstErrorIsReportedAndEveryKeyIsStillRead) {
  Params p;
  p.set("a", -1.0);
  p.set("b", -1.0);
  double a = 1, b = 1;
  ParamBinder bind(p);
  const auto status = bind.number("a", a, {.min = 0}).number("b", b, {.min = 0}).status();
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().substr(0, 2), "a:");
  EXPECT_TRUE(p.unread_keys().empty());  // so "b" is not also called unknown
}

TEST(ParamBinder, IntegersChoicesAndRules) {
  Params p;
  p.set("samples", std::int64_t{0});
  p.set("side", std::string("up"));
  int samples = 3;
  std::string side = "right";
  ParamBinder bind(p);
  EXPECT_EQ(bind.integer("samples", samples, 1, 100).status().error(),
            "samples: must be an integer in 1..100, not 0");
  ParamBinder choose(p);
  EXPECT_EQ(choose.choice("side", side, {"right", "left"}).status().error(),
            "side: must be one of \"right\", \"left\", not \"up\"");
  EXPECT_EQ(side, "right");
  const Params none;
  ParamBinder rule(none);
  EXPECT_EQ(rule.require(false, "min_deg must be <= max_deg").status().error(),
            "min_deg must be <= max_deg");
}

}  // namespace
}  // namespace behave
