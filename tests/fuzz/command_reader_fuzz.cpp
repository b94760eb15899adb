// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Any bytes through the robot-side command reader: no crash, every whole command carries
// exactly the data its opcode takes.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "behave/oi/command_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace behave::oi;
  if (size < 1) return 0;
  const std::size_t chunk = 1 + data[0] % 31;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  CommandReader reader;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    for (const auto& command : reader.feed(bytes.subspan(at, std::min(chunk, bytes.size() - at)))) {
      if (!command.known) {
        if (!command.data.empty()) std::abort();
        continue;
      }
      if (command.data.size() != *command_data_size(command.opcode, command.data)) std::abort();
    }
  }
  return 0;
}
