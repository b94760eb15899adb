// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Every packet twice in each frame: what is copied, the check that both copies agree, why
// it is needed (two errors that cancel in the checksum), and telling a robot that samples
// its copies apart from a noisy cable.
#include "behave/oi/stream_copies.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "behave/oi/packets.hpp"
#include "behave/oi/sensor_encode.hpp"
#include "behave/oi/sensor_stream.hpp"

namespace behave::oi {
namespace {

using namespace std::chrono_literals;
using Ids = std::vector<std::uint8_t>;

SensorFrame robot_at_rest() {
  SensorFrame f;
  f.oi_mode = OiMode::safe;
  f.voltage_mv = 16000;
  f.light_bump_left_signal = 300;
  f.light_bump_front_left_signal = 200;
  return f;
}

TEST(StreamRequest, TwoCopiesListEveryPacketAgainAfterTheFirstList) {
  const Ids request = stream_request(default_stream_packets, 2);
  ASSERT_EQ(request.size(), 2 * default_stream_packets.size());
  EXPECT_TRUE(std::equal(default_stream_packets.begin(), default_stream_packets.end(),
                         request.begin() + default_stream_packets.size()));
  EXPECT_EQ(stream_request(default_stream_packets, 1),
            Ids(default_stream_packets.begin(), default_stream_packets.end()));
  EXPECT_EQ(stream_frame_size(request), 135U);  // 11.7 ms of the 15 ms slot at 115200 8N1
}

TEST(StreamRequest, DistanceAngleAndTheirGroupsAreSentOnceBecauseTheyResetWhenReported) {
  EXPECT_EQ(stream_request(Ids{7, 19, 20, 43}, 2), (Ids{7, 19, 20, 43, 7, 43}));
  EXPECT_EQ(stream_request(Ids{2, 100, 6, 1}, 2), (Ids{2, 100, 6, 1, 1}));
}

TEST(CopyCheck, AFrameWhoseCopiesAgreePassesAndOneWhoseCopiesDifferNamesThePacket) {
  const Ids request = stream_request(Ids{7, 46, 47}, 2);
  const CopyCheck check(request);
  ASSERT_TRUE(check.copies_anything());
  auto frame = encode_stream_frame(request, robot_at_rest());
  const std::span<const std::uint8_t> payload(frame.data() + 2, frame.size() - 3);
  EXPECT_FALSE(check.check(payload));
  // The low byte of 46's second copy: past 7, 46, 47 (8 bytes), the second 7 (2), 46, high.
  frame[2 + 8 + 2 + 2] ^= 0x01;
  const auto r = check.check(payload);
  EXPECT_EQ(r.kind, RejectKind::copy_mismatch);
  EXPECT_EQ(r.packet_id, 46);
  EXPECT_FALSE(CopyCheck(Ids{7, 46, 47}).copies_anything());
}

// Two corrupt bytes whose errors cancel in the OI's additive checksum, both values still
// possible: the checksum, the ranges and plausibility all pass such a frame. The second
// copy is what catches it.
TEST(SensorStream, TwoErrorsThatCancelInTheChecksumPassOneCopyButNotTwo) {
  const auto corrupt = [](Bytes frame, std::size_t low_byte_a, std::size_t low_byte_b) {
    frame[low_byte_a] = static_cast<std::uint8_t>(frame[low_byte_a] + 7);
    frame[low_byte_b] = static_cast<std::uint8_t>(frame[low_byte_b] - 7);
    return frame;
  };
  const Ids one = {46, 47};
  const Ids two = stream_request(one, 2);
  const auto f = robot_at_rest();
  int taken = 0;
  const auto count = [&](const SensorFrame& got) {
    ++taken;
    EXPECT_EQ(got.light_bump_left_signal, 307);  // never sent
  };
  SensorStream single(one);
  // [19][N][46][hi][lo][47][hi][lo][sum]: the low bytes are 4 and 7.
  EXPECT_EQ(single.feed(corrupt(encode_stream_frame(one, f), 4, 7), TimePoint(0ms), count).frames,
            1U);
  EXPECT_EQ(taken, 1);
  SensorStream doubled(two);
  EXPECT_EQ(doubled.feed(corrupt(encode_stream_frame(two, f), 4, 7), TimePoint(0ms), count).frames,
            0U);
  EXPECT_EQ(doubled.rejected().copy_mismatches, 1U);
  EXPECT_EQ(taken, 1);
}

TEST(CopyAgreement, ARobotWhoseCopiesDifferInSixteenOfSixtyFourFramesResamples) {
  CopyAgreement agreement;
  for (int i = 0; i < 15; ++i)
    EXPECT_FALSE(agreement.add(true));
  EXPECT_TRUE(agreement.add(true));
}

TEST(CopyAgreement, ANoisyCableWithADifferingFrameInFiveNeverLooksLikeResampling) {
  CopyAgreement agreement;
  for (int i = 0; i < 10000; ++i)
    ASSERT_FALSE(agreement.add(i % 5 == 0)) << i;  // 13 in any 64: far above any cable's rate
}

TEST(SensorStream, SaysWhenTheRobotsOwnCopiesDifferFrameAfterFrame) {
  const Ids request = stream_request(Ids{7, 43, 44}, 2);
  SensorStream stream(request);
  auto f = robot_at_rest();
  int resampled_at = -1;
  for (int i = 0; i < 64 && resampled_at < 0; ++i) {
    f.left_encoder_counts = static_cast<std::uint16_t>(10 * i);
    auto frame = encode_stream_frame(request, f);
    frame[2 + 10 + 2] = static_cast<std::uint8_t>(frame[2 + 10 + 2] + 1);  // 43's second, low
    frame.back() = stream_checksum(std::span(frame).first(frame.size() - 1));
    if (stream.feed(frame, TimePoint(15ms * i), [](const SensorFrame&) {}).copies_resampled)
      resampled_at = i;
  }
  EXPECT_EQ(resampled_at, CopyAgreement::disagreeing_to_conclude - 1);
}

}  // namespace
}  // namespace behave::oi
