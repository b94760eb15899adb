// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The start-up Query List's reply: awaited ahead of the stream, proven as a frame is, and
// never a byte lost when what came is no reply.
#include "behave/oi/query_reply.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "behave/oi/packets.hpp"
#include "behave/oi/sensor_encode.hpp"
#include "behave/oi/sensor_stream.hpp"
#include "behave/oi/stream_copies.hpp"

namespace behave::oi {
namespace {

using namespace std::chrono_literals;
using Ids = std::vector<std::uint8_t>;

const Ids two_copies = stream_request(default_stream_packets, 2);

SensorFrame robot_in_safe() {
  SensorFrame f;
  f.oi_mode = OiMode::safe;
  f.voltage_mv = 16000;
  f.light_bump_right_signal = 412;
  f.cliff_front_right = true;
  return f;
}

std::vector<SensorFrame> feed(SensorStream& stream, const Bytes& bytes, TimePoint at,
                              FeedResult* result = nullptr) {
  std::vector<SensorFrame> got;
  const auto fed = stream.feed(bytes, at, [&](const SensorFrame& f) { got.push_back(f); });
  if (result) *result = fed;
  return got;
}

TEST(QueryReply, IsLaidOutAsTheStreamFramesPayloadOfTheSameIds) {
  QueryReply reply;
  reply.expect(two_copies);
  ASSERT_TRUE(reply.await());
  const auto f = robot_in_safe();
  const auto raw = encode_query_reply(two_copies, f);
  EXPECT_EQ(reply.bytes_to_complete(), raw.size());
  EXPECT_EQ(reply.take(raw), raw.size());
  ASSERT_TRUE(reply.complete());
  const auto frame = encode_stream_frame(two_copies, f);
  const auto payload = reply.payload();
  EXPECT_TRUE(std::equal(payload.begin(), payload.end(), frame.begin() + 2, frame.end() - 1));
  EXPECT_EQ(payload.size(), frame.size() - 3);
}

TEST(SensorStream, TheAwaitedReplyIsHandedOnAsAFrameAndTheStreamFollows) {
  SensorStream stream(two_copies);
  ASSERT_TRUE(stream.await_reply());
  const auto f = robot_in_safe();
  const auto raw = encode_query_reply(two_copies, f);
  EXPECT_EQ(stream.bytes_to_complete(), raw.size());  // the reader sleeps until it is whole
  const auto got = feed(stream, raw, TimePoint(12ms));
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].oi_mode, OiMode::safe);
  EXPECT_EQ(got[0].light_bump_right_signal, 412);
  EXPECT_TRUE(got[0].cliff_front_right);
  EXPECT_EQ(got[0].stamp, TimePoint(12ms));
  EXPECT_EQ(stream.replies().taken, 1U);
  EXPECT_EQ(stream.bytes_to_complete(), *stream_frame_size(two_copies));
  EXPECT_EQ(feed(stream, encode_stream_frame(two_copies, f), TimePoint(30ms)).size(), 1U);
}

TEST(SensorStream, AReplyArrivingAByteAtATimeIsTakenOnceWhole) {
  SensorStream stream(two_copies);
  ASSERT_TRUE(stream.await_reply());
  const auto raw = encode_query_reply(two_copies, robot_in_safe());
  std::size_t frames = 0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    EXPECT_EQ(stream.bytes_to_complete(), raw.size() - i);
    frames += feed(stream, Bytes{raw[i]}, TimePoint(1ms * i)).size();
    EXPECT_EQ(frames, i + 1 == raw.size() ? 1U : 0U) << i;
  }
}

// A byte corrupted in one copy: the copies disagree, so no frame is made of it.
TEST(SensorStream, AReplyWhoseCopiesDisagreeIsRejected) {
  SensorStream stream(two_copies);
  ASSERT_TRUE(stream.await_reply());
  auto raw = encode_query_reply(two_copies, robot_in_safe());
  raw[3] ^= 0x01;  // packet 11 (cliff front right), first copy: still a possible value
  FeedResult fed;
  EXPECT_TRUE(feed(stream, raw, TimePoint(12ms), &fed).empty());
  EXPECT_TRUE(fed.reply_rejected);
  EXPECT_EQ(stream.replies().rejected, 1U);
  EXPECT_EQ(stream.replies().taken, 0U);
}

// What came first was a stream already running (or a reply that lost a byte): the bytes
// taken for the reply go to the parser, which finds the frames among them.
TEST(SensorStream, StreamFramesAwaitedAsTheReplyAreStillTaken) {
  SensorStream stream(two_copies);
  ASSERT_TRUE(stream.await_reply());
  auto f = robot_in_safe();
  Bytes bytes = encode_stream_frame(two_copies, f);
  f.light_bump_right_signal = 500;
  const auto second = encode_stream_frame(two_copies, f);
  bytes.insert(bytes.end(), second.begin(), second.end());
  FeedResult fed;
  const auto got = feed(stream, bytes, TimePoint(15ms), &fed);
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[0].light_bump_right_signal, 412);
  EXPECT_EQ(got[1].light_bump_right_signal, 500);
  EXPECT_TRUE(fed.reply_rejected);
  EXPECT_EQ(stream.rejected().frames_rejected, 0U);
}

TEST(SensorStream, ALostReplyByteCostsOnlyTheReplyNotTheFrameBehindIt) {
  SensorStream stream(two_copies);
  ASSERT_TRUE(stream.await_reply());
  const auto f = robot_in_safe();
  auto bytes = encode_query_reply(two_copies, f);
  bytes.erase(bytes.begin() + 10);
  const auto frame = encode_stream_frame(two_copies, f);
  bytes.insert(bytes.end(), frame.begin(), frame.end());
  FeedResult fed;
  EXPECT_EQ(feed(stream, bytes, TimePoint(30ms), &fed).size(), 1U);
  EXPECT_TRUE(fed.reply_rejected);
}

// One copy: a reply would have no check but the ranges, so none is asked for.
TEST(SensorStream, NoReplyIsAwaitedWithoutCopiesToProveIt) {
  SensorStream stream(default_stream_packets);
  EXPECT_FALSE(stream.await_reply());
  EXPECT_EQ(stream.bytes_to_complete(), *stream_frame_size(default_stream_packets));
}

// A new list (the robot is streamed one copy) drops a reply still awaited.
TEST(SensorStream, ExpectingANewListStopsAwaitingTheReply) {
  SensorStream stream(two_copies);
  ASSERT_TRUE(stream.await_reply());
  stream.expect(two_copies);
  const auto f = robot_in_safe();
  EXPECT_TRUE(feed(stream, encode_query_reply(two_copies, f), TimePoint(12ms)).empty());
  EXPECT_EQ(stream.replies().taken, 0U);
}

}  // namespace
}  // namespace behave::oi
