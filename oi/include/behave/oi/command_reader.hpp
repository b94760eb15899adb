// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The robot's side of the command bytes, for the simulator: splits what a host sends into
// whole commands. Like the robot, it waits as long as it takes for missing data bytes.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace behave::oi {

struct RobotCommand {
  std::uint8_t opcode = 0;
  std::vector<std::uint8_t> data;  // the bytes after the opcode
  bool known = true;               // false: an opcode the OI does not have, ignored
};

// Data bytes an opcode takes, given the data bytes received so far. For the variable-length
// commands (140, 148, 149) the answer grows once their count bytes have arrived; a command
// is whole when it has at least this many. nullopt for an unknown opcode.
std::optional<std::size_t> command_data_size(std::uint8_t opcode,
                                             std::span<const std::uint8_t> data_so_far);

class CommandReader {
 public:
  // Commands completed by these bytes, valid until the next call.
  std::span<const RobotCommand> feed(std::span<const std::uint8_t> bytes);

  bool has_partial_command() const { return partial_.has_value(); }
  std::uint64_t commands() const { return commands_; }
  std::uint64_t unknown_opcodes() const { return unknown_opcodes_; }

 private:
  void take(std::uint8_t byte);

  std::optional<RobotCommand> partial_;
  std::vector<RobotCommand> done_;
  std::uint64_t commands_ = 0;
  std::uint64_t unknown_opcodes_ = 0;
};

}  // namespace behave::oi
