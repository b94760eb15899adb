// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/oi/command_reader.hpp"

#include "behave/oi/opcodes.hpp"

namespace behave::oi {
namespace {

std::optional<std::size_t> fixed_data_size(std::uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::reset:
    case Opcode::start:
    case Opcode::control:
    case Opcode::safe:
    case Opcode::full:
    case Opcode::power:
    case Opcode::spot:
    case Opcode::clean:
    case Opcode::max_clean:
    case Opcode::seek_dock:
    case Opcode::stop:
      return 0;
    case Opcode::baud:
    case Opcode::motors:
    case Opcode::play:
    case Opcode::sensors:
    case Opcode::pause_resume_stream:
    case Opcode::buttons:
      return 1;
    case Opcode::scheduling_leds:
      return 2;
    case Opcode::leds:
    case Opcode::pwm_motors:
    case Opcode::set_day_time:
      return 3;
    case Opcode::drive:
    case Opcode::drive_direct:
    case Opcode::drive_pwm:
    case Opcode::digit_leds_raw:
    case Opcode::digit_leds_ascii:
      return 4;
    case Opcode::schedule:
      return 15;
    default:
      return std::nullopt;
  }
}

}  // namespace

std::optional<std::size_t> command_data_size(std::uint8_t opcode,
                                             std::span<const std::uint8_t> data_so_far) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::song:  // [song number][length][note, duration] x length
      return data_so_far.size() < 2 ? 2 : 2 + 2 * std::size_t{data_so_far[1]};
    case Opcode::stream:
    case Opcode::query_list:  // [count][ids] x count
      return data_so_far.empty() ? 1 : 1 + std::size_t{data_so_far[0]};
    default:
      return fixed_data_size(opcode);
  }
}

void CommandReader::take(std::uint8_t byte) {
  if (!partial_) {
    if (!command_data_size(byte, {})) {
      ++unknown_opcodes_;
      done_.push_back({byte, {}, false});
      return;
    }
    partial_ = RobotCommand{byte, {}, true};
  } else {
    partial_->data.push_back(byte);
  }
  if (partial_->data.size() >= *command_data_size(partial_->opcode, partial_->data)) {
    ++commands_;
    done_.push_back(std::move(*partial_));
    partial_.reset();
  }
}

std::span<const RobotCommand> CommandReader::feed(std::span<const std::uint8_t> bytes) {
  done_.clear();
  for (auto byte : bytes)
    take(byte);
  return done_;
}

}  // namespace behave::oi
