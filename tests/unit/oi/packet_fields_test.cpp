// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Walks the one packet table: every packet decodes into its own field and encodes back to
// the same bytes, so adding a packet is one table entry.
#include <gtest/gtest.h>

#include <vector>

#include "behave/oi/decode.hpp"
#include "behave/oi/packets.hpp"
#include "behave/oi/sensor_encode.hpp"

namespace behave::oi {
namespace {

std::vector<std::uint8_t> data_of(const PacketInfo& p, int raw) {
  if (p.size_bytes == 1) return {static_cast<std::uint8_t>(raw)};
  const auto word = static_cast<std::uint16_t>(raw);
  return {static_cast<std::uint8_t>(word >> 8), static_cast<std::uint8_t>(word & 0xFF)};
}

// The bits a packet defines: what survives decoding all ones and encoding again.
int defined_bits(const PacketInfo& p) {
  SensorFrame f;
  EXPECT_TRUE(decode_packet(p.id, data_of(p, 0xFFFF), f));
  Bytes out;
  encode_packet(p.id, f, out);
  return p.size_bytes == 1 ? out[0] : (out[0] << 8) | out[1];
}

bool used(const PacketInfo& p) {
  return p.field.write != nullptr;
}

TEST(PacketFields, EveryUsedPacketHasBothDirectionsAndAUnit) {
  for (const auto& p : packet_table) {
    EXPECT_EQ(p.field.write == nullptr, p.field.read == nullptr) << p.name;
    if (used(p)) {
      EXPECT_FALSE(p.unit.empty()) << p.name;
    }
  }
}

TEST(PacketFields, EveryValueOfEveryPacketRoundTripsThroughItsField) {
  for (const auto& p : packet_table) {
    if (!used(p)) continue;
    const int mask = defined_bits(p);
    std::vector<int> raws;
    if (p.size_bytes == 1) {
      for (int v = 0; v < 256; ++v)
        raws.push_back(v & mask);
    } else {
      raws = {0, 1, 255, 256, 4095, 0x1234, 0x7FFF, 0x8000, 0xFFFF};
    }
    for (int raw : raws) {
      SensorFrame f;
      const auto data = data_of(p, raw);
      ASSERT_TRUE(decode_packet(p.id, data, f)) << p.name;
      EXPECT_TRUE(f.present.has(p.id)) << p.name;
      Bytes out;
      encode_packet(p.id, f, out);
      EXPECT_EQ(out, data) << p.name << " raw " << raw;
    }
  }
}

TEST(PacketFields, SignedPacketsReadBackNegative) {
  SensorFrame f;
  ASSERT_TRUE(decode_packet(23, data_of(*packet_info(23), -1500), f));
  EXPECT_EQ(f.current_ma, -1500);
  ASSERT_TRUE(decode_packet(24, data_of(*packet_info(24), -5), f));
  EXPECT_EQ(f.temperature_c, -5);
}

// No two entries share a field: decoding one packet leaves every other packet's value zero.
TEST(PacketFields, EachPacketHasAFieldOfItsOwn) {
  for (const auto& a : packet_table) {
    if (!used(a)) continue;
    SensorFrame f;
    ASSERT_TRUE(decode_packet(a.id, data_of(a, defined_bits(a)), f));
    EXPECT_NE(f, SensorFrame{}) << a.name << " changed nothing";
    for (const auto& b : packet_table) {
      if (b.id == a.id || !used(b)) continue;
      EXPECT_EQ(b.field.read(f), 0) << a.name << " wrote into " << b.name;
    }
  }
}

}  // namespace
}  // namespace behave::oi
