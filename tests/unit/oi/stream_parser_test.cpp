// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/stream_parser.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string_view>

#include "behave/oi/commands.hpp"
#include "behave/oi/sensor_encode.hpp"
#include "support/sample_frame.hpp"

namespace behave::oi {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;

const std::vector<std::uint8_t> spec_ids{29, 13};
const Bytes spec_frame{19, 5, 29, 2, 25, 13, 0, 163};  // create2-oi.md §4
const Bytes spec_payload{29, 2, 25, 13, 0};

void append(Bytes& to, const Bytes& more) {
  to.insert(to.end(), more.begin(), more.end());
}

Bytes ascii(std::string_view text) {
  return {text.begin(), text.end()};
}

// Feeds everything and collects the payloads of all frames found.
std::vector<Bytes> payloads_of(StreamParser& parser, const Bytes& bytes) {
  std::vector<Bytes> found;
  for (const auto& frame : parser.feed(bytes)) {
    found.emplace_back(frame.payload().begin(), frame.payload().end());
  }
  return found;
}

TEST(StreamParser, AcceptsTheSpecExampleFrame) {
  StreamParser parser(spec_ids);
  EXPECT_THAT(payloads_of(parser, spec_frame), ElementsAre(spec_payload));
  EXPECT_EQ(parser.stats().frames, 1U);
  EXPECT_EQ(parser.stats().bytes_skipped, 0U);
}

TEST(StreamParser, EncodedSpecFrameIsByteExact) {
  SensorFrame frame;
  frame.cliff_front_left_signal = 537;
  EXPECT_EQ(encode_stream_frame(spec_ids, frame), spec_frame);
}

TEST(StreamParser, FindsTheFrameWhateverPointItIsSplitAt) {
  for (std::size_t split = 0; split <= spec_frame.size(); ++split) {
    StreamParser parser(spec_ids);
    const Bytes head(spec_frame.begin(), spec_frame.begin() + static_cast<long>(split));
    const Bytes tail(spec_frame.begin() + static_cast<long>(split), spec_frame.end());
    auto found = payloads_of(parser, head);
    for (auto& payload : payloads_of(parser, tail))
      found.push_back(payload);
    EXPECT_THAT(found, ElementsAre(spec_payload)) << "split at " << split;
  }
}

// A reader that sleeps for bytes_to_complete() bytes (the tty's VMIN) wakes once per frame
// on a clean stream, and on the frame's last byte, wherever it was split.
TEST(StreamParser, SaysHowManyBytesCompleteTheFrameBegun) {
  StreamParser parser(spec_ids);
  EXPECT_EQ(parser.bytes_to_complete(), spec_frame.size());
  for (std::size_t split = 1; split < spec_frame.size(); ++split) {
    const Bytes head(spec_frame.begin(), spec_frame.begin() + static_cast<long>(split));
    EXPECT_TRUE(parser.feed(head).empty());
    EXPECT_EQ(parser.bytes_to_complete(), spec_frame.size() - split) << "split at " << split;
    const Bytes tail(spec_frame.begin() + static_cast<long>(split), spec_frame.end());
    EXPECT_EQ(parser.feed(tail).size(), 1U);
    EXPECT_EQ(parser.bytes_to_complete(), spec_frame.size());
  }
  // Garbage with no header in it leaves nothing begun: a whole frame is needed.
  EXPECT_TRUE(parser.feed(ascii("OK\r\n")).empty());
  EXPECT_EQ(parser.bytes_to_complete(), spec_frame.size());
}

TEST(StreamParser, FindsAGroup100FrameFedOneByteAtATime) {
  const std::vector<std::uint8_t> ids{100};
  const auto bytes = encode_stream_frame(ids, test::sample_frame());
  StreamParser parser(ids);
  std::size_t frames = 0;
  for (auto b : bytes)
    frames += parser.feed(std::span(&b, 1)).size();
  EXPECT_EQ(frames, 1U);
}

TEST(StreamParser, SkipsGarbageBeforeTheFirstFrame) {
  Bytes bytes{0xFF, 19, 19, 7, 0, 5, 19, 1};
  const auto garbage = bytes.size();
  append(bytes, spec_frame);
  StreamParser parser(spec_ids);
  EXPECT_THAT(payloads_of(parser, bytes), ElementsAre(spec_payload));
  EXPECT_EQ(parser.stats().bytes_skipped, garbage);
}

TEST(StreamParser, ResynchronisesThroughAnAsciiBannerBetweenFrames) {
  Bytes bytes = spec_frame;
  const auto banner = ascii("bl-start\r\nSTR730\r\nr3_robot/tags/release-3.4.1:6040\r\n");
  append(bytes, banner);
  append(bytes, spec_frame);
  StreamParser parser(spec_ids);
  EXPECT_EQ(payloads_of(parser, bytes).size(), 2U);
  EXPECT_EQ(parser.stats().bytes_skipped, banner.size());
}

TEST(StreamParser, CountsACorruptChecksumAndKeepsTheNextGoodFrame) {
  Bytes corrupt = spec_frame;
  corrupt.back() ^= 0x5A;
  Bytes bytes = corrupt;
  append(bytes, spec_frame);
  StreamParser parser(spec_ids);
  EXPECT_THAT(payloads_of(parser, bytes), ElementsAre(spec_payload));
  EXPECT_EQ(parser.stats().checksum_errors, 1U);
  EXPECT_EQ(parser.stats().bytes_skipped, corrupt.size());
}

TEST(StreamParser, DropsATruncatedFrameAndFindsTheOneThatInterruptedIt) {
  Bytes bytes(spec_frame.begin(), spec_frame.begin() + 4);  // 19 5 29 2 ...
  append(bytes, spec_frame);
  append(bytes, spec_frame);
  StreamParser parser(spec_ids);
  EXPECT_EQ(payloads_of(parser, bytes).size(), 2U);
  EXPECT_EQ(parser.stats().frames, 2U);
}

TEST(StreamParser, RejectsAValidFrameOfAnotherPacketList) {
  const std::vector<std::uint8_t> other{30, 13};
  Bytes bytes = encode_stream_frame(other, SensorFrame{});
  append(bytes, spec_frame);
  StreamParser parser(spec_ids);
  EXPECT_THAT(payloads_of(parser, bytes), ElementsAre(spec_payload));
  EXPECT_EQ(parser.stats().layout_errors, 1U);
}

TEST(StreamParser, FindsManyFramesInOneFeed) {
  Bytes bytes;
  for (int i = 0; i < 50; ++i)
    append(bytes, spec_frame);
  StreamParser parser(spec_ids);
  EXPECT_EQ(payloads_of(parser, bytes).size(), 50U);
}

TEST(StreamParser, RefusesPacketListsItCannotFrame) {
  StreamParser parser;
  const std::vector<std::uint8_t> unknown{7, 200};
  EXPECT_FALSE(parser.expect(unknown));
  const std::vector<std::uint8_t> too_big{100, 100, 100, 100};  // 324-byte payload
  EXPECT_FALSE(parser.expect(too_big));
  EXPECT_TRUE(payloads_of(parser, spec_frame).empty());
  EXPECT_EQ(parser.stats().bytes_skipped, spec_frame.size());
}

TEST(StreamParser, ANewPacketListDropsThePartialFrameOfTheOldOne) {
  StreamParser parser(spec_ids);
  parser.feed(std::span(spec_frame).first(5));
  const std::vector<std::uint8_t> mode{35};
  ASSERT_TRUE(parser.expect(mode));
  SensorFrame passive;
  passive.oi_mode = OiMode::passive;
  EXPECT_THAT(payloads_of(parser, encode_stream_frame(mode, passive)),
              ElementsAre(ElementsAreArray({35, 1})));
}

}  // namespace
}  // namespace behave::oi
