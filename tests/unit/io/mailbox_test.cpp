// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The thread handoff types: the latest-value triple buffer and the SPSC queue, alone and
// across two real threads (the ThreadSanitizer build runs these too).
#include "behave/io/mailbox.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <thread>

namespace behave::io {
namespace {

TEST(LatestValue, NothingToTakeBeforeAPublish) {
  LatestValue<int> box;
  int out = -1;
  EXPECT_FALSE(box.take(out));
  EXPECT_EQ(out, -1);
}

TEST(LatestValue, TheReaderGetsTheNewestAndOnlyOnce) {
  LatestValue<int> box;
  box.publish(1);
  box.publish(2);
  box.publish(3);
  int out = 0;
  EXPECT_TRUE(box.take(out));
  EXPECT_EQ(out, 3);
  EXPECT_FALSE(box.take(out));
  box.publish(4);
  EXPECT_TRUE(box.take(out));
  EXPECT_EQ(out, 4);
}

// Each value is a whole record: a torn read would show fields from two publishes.
struct Record {
  std::uint64_t a = 0, b = 0, c = 0;
};

TEST(LatestValue, AcrossThreadsEveryTakeIsWholeAndNeverOlder) {
  LatestValue<Record> box;
  constexpr std::uint64_t last = 200000;
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= last; ++i)
      box.publish({i, i * 2, i * 3});
  });
  std::uint64_t seen = 0;
  Record r;
  while (seen < last) {
    if (!box.take(r)) continue;
    ASSERT_EQ(r.b, r.a * 2);
    ASSERT_EQ(r.c, r.a * 3);
    ASSERT_GT(r.a, seen);  // never an older value than one already taken
    seen = r.a;
  }
  writer.join();
  EXPECT_EQ(seen, last);
}

TEST(SpscQueue, FifoAndAFullQueueRefusesWithoutLosingTheValue) {
  SpscQueue<int, 4> q;
  for (int i = 0; i < 4; ++i)
    EXPECT_TRUE(q.push(i));
  EXPECT_FALSE(q.push(99));
  int out = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(q.pop(out));
    EXPECT_EQ(out, i);
  }
  EXPECT_FALSE(q.pop(out));
}

TEST(SpscQueue, MoveOnlyValuesMoveThroughAndStayWithTheCallerWhenFull) {
  SpscQueue<std::unique_ptr<int>, 2> q;
  EXPECT_TRUE(q.push(std::make_unique<int>(1)));
  EXPECT_TRUE(q.push(std::make_unique<int>(2)));
  auto third = std::make_unique<int>(3);
  EXPECT_FALSE(q.push(std::move(third)));
  ASSERT_TRUE(third);  // refused: still ours
  EXPECT_EQ(*third, 3);
  std::unique_ptr<int> out;
  ASSERT_TRUE(q.pop(out));
  EXPECT_EQ(*out, 1);
  EXPECT_TRUE(q.push(std::move(third)));
  ASSERT_TRUE(q.pop(out));
  EXPECT_EQ(*out, 2);
  ASSERT_TRUE(q.pop(out));
  EXPECT_EQ(*out, 3);
}

TEST(SpscQueue, AcrossThreadsEveryValueArrivesOnceInOrder) {
  SpscQueue<std::uint64_t, 64> q;
  constexpr std::uint64_t count = 200000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < count;) {
      if (q.push(i)) ++i;
    }
  });
  std::uint64_t expected = 0, value = 0;
  while (expected < count) {
    if (!q.pop(value)) continue;
    ASSERT_EQ(value, expected);
    ++expected;
  }
  producer.join();
  EXPECT_FALSE(q.pop(value));
}

}  // namespace
}  // namespace behave::io
