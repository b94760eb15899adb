// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/recording_file.hpp"

#include <vector>

namespace behave::sim {

std::optional<oi::Record> RecordingFile::next() {
  while (queue_.empty() && in_ && decoder_.error().empty()) {
    std::vector<std::uint8_t> chunk(64 * 1024);
    in_.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(chunk.size()));
    chunk.resize(static_cast<std::size_t>(in_.gcount()));
    for (auto& r : decoder_.feed(chunk))
      queue_.push_back(std::move(r));
  }
  if (queue_.empty()) return std::nullopt;
  auto r = std::move(queue_.front());
  queue_.pop_front();
  return r;
}

}  // namespace behave::sim
