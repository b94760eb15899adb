// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Same seed, same bytes; and each fault option does what it says to the byte stream.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/sim_host.hpp"

namespace behave::sim {
namespace {

using test::box_world;
using test::SimHost;
using namespace std::chrono_literals;

World noisy_world() {
  World w = box_world(true, {Vec2(3000, 1500), degrees_to_radians(-90)});
  w.noise = {8.0, 30.0, 0.05, 0.02};
  return w;
}

oi::Bytes drive_and_record(std::uint64_t seed) {
  SimHost host(noisy_world(), {seed, -1, {}});
  host.start();
  host.send(oi::encode_drive_direct({120, 180}));
  host.run(3s);
  return host.raw;
}

TEST(Determinism, SameSeedSameBytes) {
  EXPECT_EQ(drive_and_record(7), drive_and_record(7));
}

TEST(Determinism, AnotherSeedOtherBytes) {
  EXPECT_NE(drive_and_record(7), drive_and_record(8));
}

SimHost faulty_host(Faults faults) {
  SimHost host(box_world(), {1, -1, faults});
  host.start();
  return host;
}

TEST(Faults, GarbageBurstsAreSkippedAndFramesStillArrive) {
  Faults f;
  f.garbage_bursts_per_s = 20;
  auto host = faulty_host(f);
  const auto frames = host.run(3s);
  EXPECT_GT(host.parser.stats().bytes_skipped, 0U);
  EXPECT_GE(frames.size(), 190U);  // of 200
}

TEST(Faults, ChatterIsAsciiTextBetweenFrames) {
  Faults f;
  f.chatter_lines_per_s = 10;
  auto host = faulty_host(f);
  const auto frames = host.run(3s);
  const std::string text(host.raw.begin(), host.raw.end());
  EXPECT_THAT(text, ::testing::HasSubstr("bat:   min"));
  EXPECT_EQ(frames.size(), 200U);
  EXPECT_GT(host.parser.stats().bytes_skipped, 0U);
}

TEST(Faults, DroppedBytesCostFramesButNotSync) {
  Faults f;
  f.drop_byte_probability = 0.001;
  auto host = faulty_host(f);
  const auto frames = host.run(10s);
  EXPECT_LT(frames.size(), 667U);
  EXPECT_GT(frames.size(), 550U);
}

TEST(Faults, CorruptChecksumsAreCountedByTheHost) {
  Faults f;
  f.corrupt_checksum_probability = 0.1;
  auto host = faulty_host(f);
  const auto frames = host.run(3s);
  EXPECT_GT(host.parser.stats().checksum_errors, 5U);
  EXPECT_EQ(frames.size() + host.parser.stats().checksum_errors, 200U);
}

TEST(Faults, StallStopsTheStreamForItsWindow) {
  Faults f;
  f.stall_at_s = 1.0;
  f.stall_for_s = 0.5;
  auto host = faulty_host(f);
  EXPECT_EQ(host.run(1s).size(), 66U);
  EXPECT_TRUE(host.run(490ms).empty());  // frames due at 1.005 s .. 1.485 s
  EXPECT_EQ(host.run(1010ms).size(), 67U);
}

}  // namespace
}  // namespace behave::sim
