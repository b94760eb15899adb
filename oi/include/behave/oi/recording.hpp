// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The recording format (docs/recording.md): what crossed the serial link, both ways, with
// monotonic timestamps, and what the daemon decided. Append-only and self-checking, so a
// recording cut by a power failure reads up to its last whole record:
//
//   file   = header record*
//   header = "BEHAVREC" u32 version                                  (12 bytes)
//   record = u32 payload_bytes, u8 kind, u64 at_ns, payload, u32 crc  (little-endian)
//
// at_ns is CLOCK_MONOTONIC in nanoseconds; crc is CRC-32 (IEEE) of kind, at_ns and payload.
// Pure: it encodes into and decodes from bytes; files are the callers'.
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace behave::oi {

inline constexpr std::array<char, 8> recording_magic{'B', 'E', 'H', 'A', 'V', 'R', 'E', 'C'};
inline constexpr std::uint32_t recording_version = 1;
inline constexpr std::size_t recording_header_bytes = 12;
inline constexpr std::size_t record_overhead_bytes = 4 + 1 + 8 + 4;
// No record is longer: a length beyond it is damage, not data.
inline constexpr std::uint32_t max_record_payload_bytes = 1 << 20;

enum class RecordKind : std::uint8_t {
  meta = 1,        // JSON: who recorded, the link's settings, the wall-clock start
  from_robot = 2,  // bytes read from the robot, as read
  to_robot = 3,    // one whole command written to the robot
  decision = 4,    // a tick's decision, as text (see docs/recording.md)
  request = 5,     // an API change taken, as its request line
  gap = 6,         // JSON: records the recorder could not keep (a slow reader)
};
std::string_view name(RecordKind kind);

struct Record {
  RecordKind kind{};
  std::chrono::nanoseconds at{};  // CLOCK_MONOTONIC
  std::vector<std::uint8_t> payload;
  std::string_view text() const {
    return {reinterpret_cast<const char*>(payload.data()), payload.size()};
  }
};

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

void append_recording_header(std::vector<std::uint8_t>& out);
void append_record(std::vector<std::uint8_t>& out, RecordKind kind, std::chrono::nanoseconds at,
                   std::span<const std::uint8_t> payload);
void append_record(std::vector<std::uint8_t>& out, RecordKind kind, std::chrono::nanoseconds at,
                   std::string_view text);

// The socket API carries records as base64 (RFC 4648, padded) in REC lines.
std::string base64_encode(std::span<const std::uint8_t> bytes);
// nullopt if the text is not padded base64.
std::optional<std::vector<std::uint8_t>> base64_decode(std::string_view text);

// Byte-fed: give it the file's bytes in any pieces; it hands on each whole, checked record.
// At the first damaged one it stops for good and says why (and where): what came before is
// the recording.
class RecordingDecoder {
 public:
  // Records completed by these bytes, in order.
  std::vector<Record> feed(std::span<const std::uint8_t> bytes);
  // After the last bytes: empty if the recording ended cleanly on a record boundary.
  std::string finish() const;
  const std::string& error() const { return error_; }
  std::uint64_t records() const { return records_; }
  std::uint64_t offset() const { return offset_; }  // bytes taken as whole records (and header)

 private:
  bool take_header();
  std::optional<Record> take_record();
  std::vector<std::uint8_t> pending_;
  std::size_t taken_ = 0;  // of pending_, in whole records, during one feed
  bool header_seen_ = false;
  std::string error_;
  std::uint64_t records_ = 0;
  std::uint64_t offset_ = 0;
};

}  // namespace behave::oi
