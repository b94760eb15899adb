// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/recording.hpp"

#include <algorithm>
#include <cstring>

namespace behave::oi {

namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i)
    out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::uint64_t get_le(const std::uint8_t* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i)
    v = (v << 8) | p[i];
  return v;
}

std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k)
      c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}

bool known(std::uint8_t kind) {
  return kind >= static_cast<std::uint8_t>(RecordKind::meta) &&
         kind <= static_cast<std::uint8_t>(RecordKind::gap);
}

}  // namespace

std::string_view name(RecordKind kind) {
  switch (kind) {
    case RecordKind::meta:
      return "meta";
    case RecordKind::from_robot:
      return "from_robot";
    case RecordKind::to_robot:
      return "to_robot";
    case RecordKind::decision:
      return "decision";
    case RecordKind::request:
      return "request";
    case RecordKind::gap:
      return "gap";
  }
  return "?";
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  static const auto table = crc_table();
  crc = ~crc;
  for (const auto b : bytes)
    crc = table[(crc ^ b) & 0xff] ^ (crc >> 8);
  return ~crc;
}

void append_recording_header(std::vector<std::uint8_t>& out) {
  out.insert(out.end(), recording_magic.begin(), recording_magic.end());
  put_u32(out, recording_version);
}

void append_record(std::vector<std::uint8_t>& out, RecordKind kind, std::chrono::nanoseconds at,
                   std::span<const std::uint8_t> payload) {
  put_u32(out, static_cast<std::uint32_t>(payload.size()));
  const auto checked_from = out.size();
  out.push_back(static_cast<std::uint8_t>(kind));
  put_u64(out, static_cast<std::uint64_t>(at.count()));
  out.insert(out.end(), payload.begin(), payload.end());
  put_u32(out, crc32(std::span(out).subspan(checked_from)));
}

void append_record(std::vector<std::uint8_t>& out, RecordKind kind, std::chrono::nanoseconds at,
                   std::string_view text) {
  append_record(out, kind, at,
                std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

namespace {
constexpr char base64_digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}
}  // namespace

std::string base64_encode(std::span<const std::uint8_t> bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = static_cast<std::uint32_t>(bytes[i]) << 16;
    if (n > 1) v |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
    if (n > 2) v |= bytes[i + 2];
    out += base64_digits[(v >> 18) & 63];
    out += base64_digits[(v >> 12) & 63];
    out += n > 1 ? base64_digits[(v >> 6) & 63] : '=';
    out += n > 2 ? base64_digits[v & 63] : '=';
  }
  return out;
}

std::optional<std::vector<std::uint8_t>> base64_decode(std::string_view text) {
  if (text.size() % 4 != 0) return std::nullopt;
  std::vector<std::uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const int pad = last ? (text[i + 3] == '=') + (text[i + 2] == '=') : 0;
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      const int d = k >= 4 - pad ? 0 : base64_value(text[i + static_cast<std::size_t>(k)]);
      if (d < 0) return std::nullopt;
      v = (v << 6) | static_cast<std::uint32_t>(d);
    }
    out.push_back(static_cast<std::uint8_t>(v >> 16));
    if (pad < 2) out.push_back(static_cast<std::uint8_t>(v >> 8));
    if (pad < 1) out.push_back(static_cast<std::uint8_t>(v));
  }
  return out;
}

std::vector<Record> RecordingDecoder::feed(std::span<const std::uint8_t> bytes) {
  std::vector<Record> out;
  if (!error_.empty()) return out;
  pending_.insert(pending_.end(), bytes.begin(), bytes.end());
  if (!header_seen_ && !take_header()) return out;
  while (auto record = take_record())
    out.push_back(std::move(*record));
  // What was taken is dropped once per feed, not once per record.
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(taken_));
  taken_ = 0;
  return out;
}

bool RecordingDecoder::take_header() {
  if (pending_.size() < recording_header_bytes) return false;
  if (!std::equal(recording_magic.begin(), recording_magic.end(), pending_.begin())) {
    error_ = "not a behave recording (no BEHAVREC header)";
    return false;
  }
  const auto version = static_cast<std::uint32_t>(get_le(pending_.data() + 8, 4));
  if (version != recording_version) {
    error_ = "recording format version " + std::to_string(version) + ", this reads version " +
             std::to_string(recording_version);
    return false;
  }
  pending_.erase(pending_.begin(), pending_.begin() + recording_header_bytes);
  offset_ = recording_header_bytes;
  header_seen_ = true;
  return true;
}

std::optional<Record> RecordingDecoder::take_record() {
  const std::size_t left = pending_.size() - taken_;
  if (left < 4) return std::nullopt;
  const auto* p = pending_.data() + taken_;
  const auto length = static_cast<std::uint32_t>(get_le(p, 4));
  const auto where =
      " at byte " + std::to_string(offset_) + " (record " + std::to_string(records_ + 1) + ")";
  if (length > max_record_payload_bytes) {
    error_ = "a record claims " + std::to_string(length) + " bytes" + where;
    return std::nullopt;
  }
  const std::size_t whole = record_overhead_bytes + length;
  if (left < whole) return std::nullopt;
  const auto stored_crc = static_cast<std::uint32_t>(get_le(p + whole - 4, 4));
  if (crc32(std::span(p + 4, 1 + 8 + length)) != stored_crc || !known(p[4])) {
    error_ = (known(p[4]) ? std::string("checksum mismatch") : "unknown record kind") + where;
    return std::nullopt;
  }
  Record r;
  r.kind = static_cast<RecordKind>(p[4]);
  r.at = std::chrono::nanoseconds(static_cast<std::int64_t>(get_le(p + 5, 8)));
  r.payload.assign(p + 13, p + 13 + length);
  taken_ += whole;
  offset_ += whole;
  ++records_;
  return r;
}

std::string RecordingDecoder::finish() const {
  if (!error_.empty()) return error_;
  if (!header_seen_) return "not a behave recording (shorter than its header)";
  if (!pending_.empty())
    return "the last record is cut short at byte " + std::to_string(offset_) + " (" +
           std::to_string(pending_.size()) + " bytes of it): the recording stopped mid-write";
  return {};
}

}  // namespace behave::oi
