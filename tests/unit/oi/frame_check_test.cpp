// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Frames proven before use: a rule per value range, plausibility across frames, and the
// whole path (parser, ranges, decoder, plausibility) through SensorStream.
#include "behave/oi/frame_check.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "behave/oi/packets.hpp"
#include "behave/oi/sensor_encode.hpp"
#include "behave/oi/sensor_stream.hpp"

namespace behave::oi {
namespace {

using namespace std::chrono_literals;

// A stream payload of one packet with this raw value.
std::vector<std::uint8_t> payload_of(std::uint8_t id, int raw) {
  const PacketInfo p = *packet_info(id);
  std::vector<std::uint8_t> out{id};
  if (p.size_bytes == 2) {
    const auto word = static_cast<std::uint16_t>(raw);
    out.push_back(static_cast<std::uint8_t>(word >> 8));
    out.push_back(static_cast<std::uint8_t>(word & 0xFF));
  } else {
    out.push_back(static_cast<std::uint8_t>(raw));
  }
  return out;
}

void expect_refused(std::uint8_t id, int raw) {
  const auto r = check_ranges(payload_of(id, raw));
  EXPECT_EQ(r.kind, RejectKind::out_of_range) << int(id) << " = " << raw;
  EXPECT_EQ(r.packet_id, id) << int(id) << " = " << raw;
}
void expect_taken(std::uint8_t id, int raw) {
  EXPECT_FALSE(check_ranges(payload_of(id, raw))) << int(id) << " = " << raw;
}

TEST(FrameCheck, LightBumpSignalsAre0To4095) {
  for (std::uint8_t id = 46; id <= 51; ++id) {
    expect_taken(id, 4095);
    expect_refused(id, 4096);
    expect_refused(id, 40453);  // the value seen accepted on a noisy cable
  }
}

TEST(FrameCheck, CliffSignalsAre0To4095AndTheWallSignal0To1023) {
  for (std::uint8_t id = 28; id <= 31; ++id)
    expect_refused(id, 4096);
  expect_taken(27, 1023);
  expect_refused(27, 1024);
}

TEST(FrameCheck, OiModeIs0To3) {
  expect_taken(35, 3);
  expect_refused(35, 4);
  expect_refused(35, 32);
}

TEST(FrameCheck, ChargingStateIs0To5AndSourcesTwoBits) {
  expect_taken(21, 5);
  expect_refused(21, 6);
  expect_taken(34, 3);
  expect_refused(34, 4);
}

TEST(FrameCheck, IrCharactersAreKnownCodesOrNothing) {
  for (std::uint8_t id : {17, 52, 53}) {
    for (int code : {0, 129, 143, 160, 161, 162, 164, 165, 168, 169, 172, 173, 240, 254})
      expect_taken(id, code);
    for (int code : {1, 128, 144, 163, 166, 175, 200, 241, 255})
      expect_refused(id, code);
  }
  expect_taken(17, (3 << 3) | 2);  // an auto-on virtual wall, id 3, green beam
  expect_refused(17, (3 << 3) | 4);
}

TEST(FrameCheck, RequestedVelocitiesAreWithin500) {
  for (std::uint8_t id : {39, 41, 42}) {
    expect_taken(id, -500);
    expect_taken(id, 500);
    expect_refused(id, 501);
    expect_refused(id, -501);
  }
}

TEST(FrameCheck, BatteryValuesArePlausible) {
  expect_taken(22, 17000);
  expect_refused(22, 40000);  // 40 V
  expect_refused(23, 12000);  // 12 A
  expect_refused(23, -12000);
  expect_taken(24, 21);
  expect_refused(24, 120);
  expect_refused(24, -60);
  expect_refused(25, 30000);
  expect_refused(26, 30000);
}

TEST(FrameCheck, BitAndBooleanPacketsHaveNoStrayBits) {
  expect_taken(7, 15);
  expect_refused(7, 16);
  for (std::uint8_t id = 8; id <= 13; ++id)
    expect_refused(id, 2);
  expect_refused(14, 32);
  expect_refused(58, 4);
  expect_refused(16, 1);  // unused: always zero
}

TEST(FrameCheck, AGroupIsCheckedMemberByMember) {
  SensorFrame f;
  f.light_bump_right_signal = 4095;
  Bytes payload{100};
  encode_packet(100, f, payload);
  EXPECT_FALSE(check_ranges(payload));
  std::size_t offset = 1;  // after the group id: packet 51's high byte
  for (std::uint8_t id = 7; id < 51; ++id)
    offset += packet_info(id)->size_bytes;
  payload[offset] = 0x10;  // 4096 + the low byte
  const auto r = check_ranges(payload);
  EXPECT_EQ(r.kind, RejectKind::out_of_range);
  EXPECT_EQ(r.packet_id, 51);
}

SensorFrame at(std::chrono::milliseconds t, std::uint16_t left, std::uint16_t right,
               std::uint16_t charge = 1800) {
  SensorFrame f;
  f.stamp = TimePoint(t);
  f.left_encoder_counts = left;
  f.right_encoder_counts = right;
  f.battery_charge_mah = charge;
  f.present.add(43);
  f.present.add(44);
  f.present.add(25);
  return f;
}

TEST(Plausibility, EncoderDeltasWithinWhatTheWheelsCanDoAcrossTheWrap) {
  Plausibility p;
  EXPECT_FALSE(p.check(at(0ms, 65530, 10)));
  EXPECT_FALSE(p.check(at(15ms, 20, 40)));  // 26 counts across the wrap: fine
  const auto jump = p.check(at(30ms, 2000, 40));
  EXPECT_EQ(jump.kind, RejectKind::encoder_jump);
  EXPECT_EQ(jump.packet_id, 43);
  EXPECT_FALSE(p.check(at(45ms, 40, 60)));  // measured from the last accepted frame
}

TEST(Plausibility, ALongGapAllowsMoreAndAReconnectRebases) {
  Plausibility p;
  EXPECT_FALSE(p.check(at(0ms, 0, 0)));
  EXPECT_FALSE(p.check(at(500ms, 1000, 1000)));  // 0.5 s at full speed is about 560
  EXPECT_FALSE(p.check(at(3000ms, 30000, 0)));   // after a gap of over a second: new start
}

TEST(Plausibility, NoJumpsInBatteryCharge) {
  Plausibility p;
  EXPECT_FALSE(p.check(at(0ms, 0, 0, 1800)));
  EXPECT_FALSE(p.check(at(15ms, 0, 0, 1801)));
  EXPECT_EQ(p.check(at(30ms, 0, 0, 2400)).kind, RejectKind::charge_jump);
}

TEST(Plausibility, ARunOfAgreeingFramesIsARealChangeAndBecomesTheReference) {
  Plausibility p;
  EXPECT_FALSE(p.check(at(0ms, 30000, 30000)));
  // The robot was reset: its encoders restart near 0 and stay consistent.
  EXPECT_TRUE(p.check(at(15ms, 0, 0)));
  EXPECT_TRUE(p.check(at(30ms, 5, 5)));
  EXPECT_FALSE(p.check(at(45ms, 10, 10)));  // the third agreeing frame re-bases
  EXPECT_FALSE(p.check(at(60ms, 15, 15)));
}

Bytes frame_bytes(const SensorFrame& f) {
  return encode_stream_frame(default_stream_packets, f);
}

TEST(SensorStream, ProvenFramesPassAndImpossibleOnesAreCountedWithTheirReason) {
  SensorStream stream(default_stream_packets);
  SensorFrame good;
  good.oi_mode = OiMode::safe;
  good.voltage_mv = 16000;
  int delivered = 0;
  auto count = [&](const SensorFrame&) { ++delivered; };
  EXPECT_EQ(stream.feed(frame_bytes(good), TimePoint(0ms), count).frames, 1U);
  SensorFrame bad = good;
  bad.light_bump_right_signal = 40453;
  EXPECT_EQ(stream.feed(frame_bytes(bad), TimePoint(15ms), count).frames, 0U);
  EXPECT_EQ(delivered, 1);
  EXPECT_EQ(stream.rejected().frames_rejected, 1U);
  EXPECT_EQ(stream.rejected().out_of_range[51], 1U);
}

TEST(SensorStream, ARejectedFrameThatClaimsAHazardSaysSoSoTheRobotCanStop) {
  SensorStream stream(default_stream_packets);
  SensorFrame f;
  f.oi_mode = OiMode::safe;
  f.cliff_front_left = true;
  f.ir_omni = {1};  // impossible: the frame is rejected, but its cliff may still stop
  const auto fed = stream.feed(frame_bytes(f), TimePoint(0ms), [](const SensorFrame&) {});
  EXPECT_EQ(fed.frames, 0U);
  EXPECT_EQ(fed.hazard_claims, 1U);
  f.cliff_front_left = false;
  EXPECT_EQ(stream.feed(frame_bytes(f), TimePoint(15ms), [](const SensorFrame&) {}).hazard_claims,
            0U);
}

// A frame's stamp is how the control core tells a new frame from the one it stepped on: two
// frames that one read completed are a nanosecond apart, and a stamp never goes back.
TEST(SensorStream, FramesThatOneReadCompletedGetTheirOwnRisingStamps) {
  SensorStream stream(default_stream_packets);
  SensorFrame f;
  f.oi_mode = OiMode::safe;
  f.voltage_mv = 16000;
  auto bytes = frame_bytes(f);
  const auto one = frame_bytes(f);
  bytes.insert(bytes.end(), one.begin(), one.end());
  std::vector<TimePoint> stamps;
  auto note = [&](const SensorFrame& got) { stamps.push_back(got.stamp); };
  EXPECT_EQ(stream.feed(bytes, TimePoint(30ms), note).frames, 2U);
  EXPECT_EQ(stream.feed(one, TimePoint(30ms), note).frames, 1U);  // a clock that did not move
  EXPECT_EQ(stream.feed(one, TimePoint(45ms), note).frames, 1U);
  ASSERT_EQ(stamps.size(), 4U);
  EXPECT_EQ(stamps[0], TimePoint(30ms));
  EXPECT_EQ(stamps[1], TimePoint(30ms) + 1ns);
  EXPECT_EQ(stamps[2], TimePoint(30ms) + 2ns);
  EXPECT_EQ(stamps[3], TimePoint(45ms));
}

}  // namespace
}  // namespace behave::oi
