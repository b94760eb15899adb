// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/packets.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace behave::oi {
namespace {

TEST(PacketTable, GroupsHaveTheSpecSizes) {
  const std::vector<std::pair<int, int>> sizes{{0, 26},   {1, 10},   {2, 6},  {3, 10},
                                               {4, 14},   {5, 12},   {6, 52}, {100, 80},
                                               {101, 28}, {106, 12}, {107, 9}};
  for (auto [id, size] : sizes) {
    ASSERT_TRUE(data_size(static_cast<std::uint8_t>(id))) << id;
    EXPECT_EQ(*data_size(static_cast<std::uint8_t>(id)), size) << id;
  }
}

TEST(PacketTable, UndefinedIdsHaveNoSize) {
  for (int id : {59, 60, 99, 102, 103, 104, 105, 108, 255}) {
    EXPECT_FALSE(data_size(static_cast<std::uint8_t>(id))) << id;
  }
}

// The hot paths read the table in place after is_packet_id: every id it admits is the
// entry of that id, and it admits no group or undefined id.
TEST(PacketTable, APacketIdIsOneWithATableEntryOfItsOwn) {
  for (int n = 0; n < 256; ++n) {
    const auto id = static_cast<std::uint8_t>(n);
    EXPECT_EQ(is_packet_id(id), packet_info(id).has_value()) << n;
    if (is_packet_id(id)) {
      EXPECT_EQ(packet_table[id - first_packet_id].id, id);
      EXPECT_EQ(data_size(id), packet_info(id)->size_bytes);
      EXPECT_FALSE(group_info(id)) << n;
    }
  }
}

TEST(PacketTable, SignednessFollowsTheSpec) {
  EXPECT_TRUE(packet_info(19)->is_signed);   // distance
  EXPECT_TRUE(packet_info(23)->is_signed);   // current
  EXPECT_FALSE(packet_info(22)->is_signed);  // voltage
  EXPECT_FALSE(packet_info(43)->is_signed);  // encoder counts wrap as unsigned
  EXPECT_EQ(packet_info(51)->name, "light_bump_right_signal");
}

TEST(PacketTable, StreamFrameSizeCountsHeaderLengthIdsDataAndChecksum) {
  const std::vector<std::uint8_t> ids{29, 13};
  EXPECT_EQ(*stream_payload_size(ids), 5U);
  EXPECT_EQ(*stream_frame_size(ids), 8U);
  const std::vector<std::uint8_t> bad{29, 200};
  EXPECT_FALSE(stream_frame_size(bad));
}

TEST(PacketTable, Group100StreamedWholeFitsTheFifteenMillisecondSlot) {
  const std::vector<std::uint8_t> ids{100};
  EXPECT_EQ(*stream_frame_size(ids), 84U);
  EXPECT_LE(*stream_frame_size(ids), stream_slot_bytes);
}

}  // namespace
}  // namespace behave::oi
