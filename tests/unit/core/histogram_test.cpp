// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace behave::core {
namespace {

using namespace std::chrono_literals;

TEST(Histogram, EveryValueLiesInItsBucketAndBucketsAreAtMostAThirtySecondWide) {
  std::mt19937_64 rng(7);
  for (int n = 0; n < 100000; ++n) {
    const std::uint64_t ns = rng() % (std::uint64_t{1} << 34);
    const auto i = Histogram::bucket_of(ns);
    ASSERT_LE(Histogram::bucket_low_ns(i), ns) << ns;
    ASSERT_GT(Histogram::bucket_low_ns(i + 1), ns) << ns;
    const double width = static_cast<double>(Histogram::bucket_low_ns(i + 1)) -
                         static_cast<double>(Histogram::bucket_low_ns(i));
    if (ns >= Histogram::sub_count) {
      ASSERT_LE(width / static_cast<double>(ns), 1.0 / 32) << ns;
    }
  }
}

// Quantiles against the exact order statistics of a sample spread over five decades.
TEST(Histogram, QuantilesAreWithinTwoPerCentOfTheExactOnesAtAnyScale) {
  std::mt19937_64 rng(11);
  std::lognormal_distribution<double> spread(std::log(50'000.0), 2.0);  // ns: 50 µs median
  std::vector<std::int64_t> values;
  Histogram h;
  for (int n = 0; n < 200000; ++n) {
    const auto ns = static_cast<std::int64_t>(std::clamp(spread(rng), 100.0, 1e10));
    values.push_back(ns);
    h.record(std::chrono::nanoseconds(ns));
  }
  std::sort(values.begin(), values.end());
  for (const double q : {0.01, 0.1, 0.5, 0.9, 0.99, 0.999}) {
    const auto exact_us =
        static_cast<double>(values[static_cast<std::size_t>(q * (values.size() - 1))]) / 1000.0;
    EXPECT_NEAR(h.quantile_us(q), exact_us, 0.016 * exact_us) << "q = " << q;
  }
}

TEST(Histogram, CountMaxAndMeanAreExact) {
  Histogram h;
  for (int us = 1; us <= 1000; ++us)
    h.record(std::chrono::microseconds(us));
  EXPECT_EQ(h.max(), 1000us);
  EXPECT_EQ(h.count(), 1000U);
  EXPECT_EQ(h.mean(), 500500ns);
  EXPECT_NEAR(h.quantile_us(0.5), 500, 500 * 0.016);
}

TEST(Histogram, TheTopQuantileNeverExceedsTheMaximum) {
  Histogram h;
  h.record(3us);
  EXPECT_LE(h.quantile_us(1.0), 3.0);
}

TEST(Histogram, HugeValuesLandInTheLastBucketAndReportTheMaximum) {
  Histogram h;
  h.record(std::chrono::seconds(100));
  EXPECT_EQ(h.counts().back(), 1U);
  EXPECT_EQ(h.quantile_us(0.5), 100e6);
}

TEST(Histogram, EmptyIsZero) {
  Histogram h;
  EXPECT_EQ(h.quantile_us(0.5), 0.0);
  EXPECT_EQ(h.mean(), 0ns);
}

}  // namespace
}  // namespace behave::core
