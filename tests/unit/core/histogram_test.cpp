#include "behave/core/histogram.hpp"

#include <gtest/gtest.h>

namespace behave::core {
namespace {

using namespace std::chrono_literals;

TEST(Histogram, QuantilesAreWithinABucketOfTheTruth) {
  Histogram h;
  for (int us = 1; us <= 1000; ++us)
    h.record(std::chrono::microseconds(us));
  EXPECT_NEAR(h.quantile_us(0.5), 500, 500 * 0.25);
  EXPECT_NEAR(h.quantile_us(0.99), 990, 990 * 0.25);
  EXPECT_EQ(h.max(), 1000us);
  EXPECT_EQ(h.count(), 1000U);
  EXPECT_EQ(h.mean(), 500500ns);
}

TEST(Histogram, TheTopQuantileNeverExceedsTheMaximum) {
  Histogram h;
  h.record(3us);
  EXPECT_LE(h.quantile_us(1.0), 3.0);
}

TEST(Histogram, HugeValuesLandInTheLastBucket) {
  Histogram h;
  h.record(std::chrono::seconds(100));
  EXPECT_EQ(h.counts().back(), 1U);
}

TEST(Histogram, EmptyIsZero) {
  Histogram h;
  EXPECT_EQ(h.quantile_us(0.5), 0.0);
  EXPECT_EQ(h.mean(), 0ns);
}

}  // namespace
}  // namespace behave::core
