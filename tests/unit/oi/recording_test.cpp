// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The recording format: records read back in any pieces, and damage stops the read at the
// damaged record with what came before intact.
#include <gtest/gtest.h>

#include "behave/oi/recording.hpp"

namespace behave::oi {
namespace {

using namespace std::chrono_literals;

std::vector<std::uint8_t> sample() {
  std::vector<std::uint8_t> out;
  append_recording_header(out);
  append_record(out, RecordKind::meta, 1s, R"({"source":"test"})");
  const std::vector<std::uint8_t> frame{19, 5, 7, 0, 1, 2, 3};
  append_record(out, RecordKind::from_robot, 1s + 15ms, frame);
  append_record(out, RecordKind::to_robot, 1s + 16ms,
                std::vector<std::uint8_t>{145, 0, 100, 0, 100});
  append_record(out, RecordKind::decision, 1s + 16ms, "auto drive cruise - 100 100");
  return out;
}

std::vector<Record> read_all(const std::vector<std::uint8_t>& bytes, RecordingDecoder& d,
                             std::size_t piece) {
  std::vector<Record> out;
  for (std::size_t at = 0; at < bytes.size(); at += piece) {
    const auto n = std::min(piece, bytes.size() - at);
    for (auto& r : d.feed(std::span(bytes).subspan(at, n)))
      out.push_back(std::move(r));
  }
  return out;
}

TEST(Recording, Crc32IsTheStandardOne) {
  const std::string check = "123456789";
  EXPECT_EQ(crc32(std::span(reinterpret_cast<const std::uint8_t*>(check.data()), check.size())),
            0xCBF43926u);
}

TEST(Recording, RecordsReadBackWhateverPiecesTheBytesComeIn) {
  const auto bytes = sample();
  for (const std::size_t piece : {1UL, 3UL, 17UL, bytes.size()}) {
    RecordingDecoder d;
    const auto records = read_all(bytes, d, piece);
    ASSERT_EQ(records.size(), 4U) << piece;
    EXPECT_EQ(records[0].kind, RecordKind::meta);
    EXPECT_EQ(records[0].text(), R"({"source":"test"})");
    EXPECT_EQ(records[1].kind, RecordKind::from_robot);
    EXPECT_EQ(records[1].at, 1s + 15ms);
    EXPECT_EQ(records[1].payload, (std::vector<std::uint8_t>{19, 5, 7, 0, 1, 2, 3}));
    EXPECT_EQ(records[2].payload.size(), 5U);
    EXPECT_EQ(records[3].text(), "auto drive cruise - 100 100");
    EXPECT_EQ(d.finish(), "");
    EXPECT_EQ(d.offset(), bytes.size());
  }
}

TEST(Recording, ARecordCutShortByAPowerCutLeavesTheOnesBeforeIt) {
  auto bytes = sample();
  bytes.resize(bytes.size() - 5);  // the last record's write did not finish
  RecordingDecoder d;
  const auto records = read_all(bytes, d, 64);
  EXPECT_EQ(records.size(), 3U);
  EXPECT_NE(d.finish().find("cut short"), std::string::npos) << d.finish();
}

TEST(Recording, AFlippedBitStopsTheReadAtThatRecordAndSaysWhere) {
  auto bytes = sample();
  const std::size_t second_record = recording_header_bytes + record_overhead_bytes + 17;
  bytes[second_record + 4 + 1 + 8 + 2] ^= 0x10;  // a bit of the frame's payload
  RecordingDecoder d;
  const auto records = read_all(bytes, d, 1000);
  EXPECT_EQ(records.size(), 1U);  // the meta record; nothing from the damage on
  EXPECT_NE(d.error().find("checksum mismatch at byte " + std::to_string(second_record)),
            std::string::npos)
      << d.error();
  EXPECT_NE(d.error().find("(record 2)"), std::string::npos);
  EXPECT_TRUE(d.feed(bytes).empty());  // it stays stopped
}

TEST(Recording, AnAbsurdLengthIsDamageNotAnAllocation) {
  auto bytes = sample();
  bytes[recording_header_bytes + 3] = 0x7f;  // the first record claims ~2 GB
  RecordingDecoder d;
  EXPECT_TRUE(read_all(bytes, d, 1000).empty());
  EXPECT_NE(d.error().find("claims"), std::string::npos) << d.error();
}

TEST(Recording, AnotherFileOrAnotherVersionIsRefused) {
  RecordingDecoder text;
  const std::string not_one = "hello, this is not a recording";
  text.feed(std::span(reinterpret_cast<const std::uint8_t*>(not_one.data()), not_one.size()));
  EXPECT_NE(text.finish().find("not a behave recording"), std::string::npos);
  auto bytes = sample();
  bytes[8] = 2;
  RecordingDecoder newer;
  EXPECT_TRUE(newer.feed(bytes).empty());
  EXPECT_NE(newer.finish().find("version 2"), std::string::npos) << newer.finish();
  RecordingDecoder empty;
  EXPECT_NE(empty.finish().find("shorter than its header"), std::string::npos);
}

TEST(Recording, Base64RoundTripsEveryLengthAndRefusesWhatIsNotBase64) {
  EXPECT_EQ(base64_encode(std::vector<std::uint8_t>{'f', 'o', 'o', 'b'}), "Zm9vYg==");
  std::vector<std::uint8_t> bytes;
  for (int n = 0; n < 40; ++n) {
    const auto text = base64_encode(bytes);
    EXPECT_EQ(text.size() % 4, 0U);
    EXPECT_EQ(base64_decode(text), bytes) << n;
    bytes.push_back(static_cast<std::uint8_t>(n * 37 + 200));
  }
  EXPECT_FALSE(base64_decode("Zm9"));
  EXPECT_FALSE(base64_decode("Zm9*"));
  EXPECT_FALSE(base64_decode("Zm=v"));
}

}  // namespace
}  // namespace behave::oi
