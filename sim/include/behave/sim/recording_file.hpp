// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A recording's records in order, read from its file a piece at a time (hours of recording
// need not fit in memory), with the format's checks (oi/recording.hpp).
#include <deque>
#include <fstream>
#include <optional>
#include <string>

#include "behave/oi/recording.hpp"

namespace behave::sim {

class RecordingFile {
 public:
  explicit RecordingFile(const std::string& path) : in_(path, std::ios::binary) {}
  bool opened() const { return in_.is_open(); }
  std::optional<oi::Record> next();
  // After next() gave nullopt: empty if the file ended cleanly, else where it is damaged.
  std::string ended() const { return decoder_.finish(); }

 private:
  std::ifstream in_;
  oi::RecordingDecoder decoder_;
  std::deque<oi::Record> queue_;
};

}  // namespace behave::sim
