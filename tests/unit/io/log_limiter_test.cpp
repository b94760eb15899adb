// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// One log line per peer per interval, with the count held back, on an injected clock.
#include "behave/io/log_limiter.hpp"

#include <gtest/gtest.h>

namespace behave::io {
namespace {

using namespace std::chrono_literals;

TEST(LogLimiter, OneLinePerKeyPerIntervalWithTheCountHeldBack) {
  LogLimiter limiter(10s);
  const LogLimiter::Clock::time_point t0{};
  EXPECT_EQ(limiter.allow(1000, t0), 0U);  // the first is logged
  for (int i = 1; i <= 500; ++i)
    EXPECT_FALSE(limiter.allow(1000, t0 + std::chrono::milliseconds(i)));
  EXPECT_EQ(limiter.allow(2000, t0 + 1s), 0U) << "another peer has its own line";
  EXPECT_EQ(limiter.allow(1000, t0 + 10s + 1ms), 500U);
  EXPECT_FALSE(limiter.allow(1000, t0 + 11s));
  EXPECT_EQ(limiter.allow(1000, t0 + 21s), 1U);
}

}  // namespace
}  // namespace behave::io
