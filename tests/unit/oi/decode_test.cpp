// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/decode.hpp"

#include <gtest/gtest.h>

#include "behave/oi/packets.hpp"
#include "behave/oi/sensor_encode.hpp"
#include "behave/oi/stream_parser.hpp"
#include "support/sample_frame.hpp"

namespace behave::oi {
namespace {

// A frame with only `ids` present, as a decoder that was given only those would fill it.
PacketSet all_packets() {
  PacketSet set;
  for (int id = first_packet_id; id <= last_packet_id; ++id)
    set.add(static_cast<std::uint8_t>(id));
  return set;
}

TEST(Decode, FullGroup100QueryReplyFillsEverySensor) {
  const std::vector<std::uint8_t> ids{100};
  auto expected = test::sample_frame();
  const auto reply = encode_query_reply(ids, expected);
  ASSERT_EQ(reply.size(), 80U);
  SensorFrame decoded;
  ASSERT_TRUE(decode_query_reply(ids, reply, decoded));
  expected.present = all_packets();
  EXPECT_EQ(decoded, expected);
}

TEST(Decode, Group100ReplyBytesSitWhereTheSpecPutsThem) {
  const std::vector<std::uint8_t> ids{100};
  const auto reply = encode_query_reply(ids, test::sample_frame());
  EXPECT_EQ(reply[0], 0b0110);  // 7: bump left + wheel drop right
  EXPECT_EQ(reply[10], 173);    // 17: ir omni
  EXPECT_EQ(reply[12], 0xFE);   // 19: distance -321 high byte
  EXPECT_EQ(reply[13], 0xBF);   //     low byte
  EXPECT_EQ(reply[52], 0xFF);   // 43: left encoder 65530 high byte
  EXPECT_EQ(reply[53], 0xFA);
  EXPECT_EQ(reply[79], 0b11);  // 58: stasis
}

TEST(Decode, QueryListRepliesComeInRequestOrder) {
  const std::vector<std::uint8_t> ids{35, 22, 7};
  const std::vector<std::uint8_t> reply{2, 0x3E, 0x9E, 0b0011};
  SensorFrame decoded;
  ASSERT_TRUE(decode_query_reply(ids, reply, decoded));
  EXPECT_EQ(decoded.oi_mode, OiMode::safe);
  EXPECT_EQ(decoded.voltage_mv, 16030);
  EXPECT_TRUE(decoded.bump_left);
  EXPECT_TRUE(decoded.bump_right);
  EXPECT_TRUE(decoded.present.has(22));
  EXPECT_FALSE(decoded.present.has(23));
}

TEST(Decode, QueryReplyOfTheWrongSizeIsRejected) {
  const std::vector<std::uint8_t> ids{22};
  const std::vector<std::uint8_t> reply{0x3E};
  SensorFrame decoded;
  EXPECT_FALSE(decode_query_reply(ids, reply, decoded));
}

TEST(Decode, StreamFramesOfMixedPacketsAndGroupsRoundTrip) {
  const std::vector<std::uint8_t> ids{7, 35, 106, 52, 53, 101};
  const auto sent = test::sample_frame();
  StreamParser parser(ids);
  const auto frames = parser.feed(encode_stream_frame(ids, sent));
  ASSERT_EQ(frames.size(), 1U);
  SensorFrame decoded;
  ASSERT_TRUE(decode_stream_payload(frames[0].payload(), decoded));
  EXPECT_EQ(decoded.light_bump_right_signal, sent.light_bump_right_signal);
  EXPECT_EQ(decoded.ir_left, sent.ir_left);
  EXPECT_EQ(decoded.ir_right.dock().green_buoy, true);
  EXPECT_EQ(decoded.left_encoder_counts, sent.left_encoder_counts);
  EXPECT_EQ(decoded.stasis, sent.stasis);
  EXPECT_EQ(decoded.oi_mode, OiMode::passive);
  EXPECT_FALSE(decoded.present.has(22));
}

TEST(Decode, EveryPacketRoundTripsAlone) {
  const auto sent = test::sample_frame();
  for (int id = first_packet_id; id <= last_packet_id; ++id) {
    const auto packet = static_cast<std::uint8_t>(id);
    Bytes data;
    ASSERT_TRUE(encode_packet(packet, sent, data));
    SensorFrame decoded;
    ASSERT_TRUE(decode_packet(packet, data, decoded)) << id;
    Bytes again;
    encode_packet(packet, decoded, again);
    EXPECT_EQ(again, data) << "packet " << id;
  }
}

TEST(Decode, SignedPacketsKeepTheirSign) {
  const std::vector<std::uint8_t> ids{23, 24};
  const std::vector<std::uint8_t> reply{0xFF, 0x91, 0xF6};
  SensorFrame decoded;
  ASSERT_TRUE(decode_query_reply(ids, reply, decoded));
  EXPECT_EQ(decoded.current_ma, -111);
  EXPECT_EQ(decoded.temperature_c, -10);
}

TEST(Decode, OutOfRangeOiModeIsKeptAsReceived) {
  const std::vector<std::uint8_t> ids{35};
  const std::vector<std::uint8_t> reply{4};
  SensorFrame decoded;
  ASSERT_TRUE(decode_query_reply(ids, reply, decoded));
  EXPECT_FALSE(is_known(decoded.oi_mode));
  EXPECT_EQ(static_cast<int>(decoded.oi_mode), 4);
}

TEST(Decode, StreamPayloadWithAnUnknownIdIsRejected) {
  const std::vector<std::uint8_t> payload{7, 0, 99, 1};
  SensorFrame decoded;
  EXPECT_FALSE(decode_stream_payload(payload, decoded));
}

}  // namespace
}  // namespace behave::oi
