// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A recording file read back with the format's own checks, for the tests that record.
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "behave/oi/recording.hpp"

namespace behave::test {

// Every record of the file; `ended` says why the reader stopped ("" at a record boundary).
inline std::vector<oi::Record> read_recording(const std::string& path, std::string& ended) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  oi::RecordingDecoder decoder;
  auto records = decoder.feed(bytes);
  ended = decoder.finish();
  return records;
}

inline std::vector<oi::Record> of_kind(const std::vector<oi::Record>& records,
                                       oi::RecordKind kind) {
  std::vector<oi::Record> out;
  for (const auto& r : records)
    if (r.kind == kind) out.push_back(r);
  return out;
}

// The bytes the robot sent, in order, as one stream.
inline std::vector<std::uint8_t> robot_bytes(const std::vector<oi::Record>& records) {
  std::vector<std::uint8_t> bytes;
  for (const auto& r : records)
    if (r.kind == oi::RecordKind::from_robot)
      bytes.insert(bytes.end(), r.payload.begin(), r.payload.end());
  return bytes;
}

}  // namespace behave::test
