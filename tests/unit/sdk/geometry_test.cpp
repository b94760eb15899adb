// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/geometry.hpp"

#include <gtest/gtest.h>

namespace behave::create2 {
namespace {

TEST(EncoderDelta, WrapsForwardAndBackwardAcrossTheSixteenBitBoundary) {
  EXPECT_EQ(encoder_delta(65530, 4), 10);
  EXPECT_EQ(encoder_delta(4, 65530), -10);
  EXPECT_EQ(encoder_delta(100, 100), 0);
  EXPECT_EQ(encoder_delta(0, 32767), 32767);
}

TEST(Geometry, OneEncoderCountIsAboutFourTenthsOfAMillimetre) {
  EXPECT_NEAR(mm_per_encoder_count, 0.4446, 1e-4);
}

TEST(Geometry, InPlaceSpinRateIsTwiceTheWheelSpeedOverTheWheelbase) {
  EXPECT_NEAR(spin_rate_rad_s(117.5), 1.0, 1e-12);
}

}  // namespace
}  // namespace behave::create2
