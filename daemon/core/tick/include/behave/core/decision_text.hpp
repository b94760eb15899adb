// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A tick's decision as a recording's decision record says it (docs/recording.md), so that a
// recorded tick and a replayed one compare as text:
//   "<mode> <behaviour or -> <action or -> <veto or -> <left_mm_s> <right_mm_s> <sent 0/1>
//    <frame_ns>", frame_ns being the acted-on frame's arrival (the at_ns of its last
//   from_robot record).
#include <string>
#include <vector>

#include "behave/core/controller.hpp"

namespace behave::core {

std::string decision_text(const ControlOutput& out, const std::vector<std::string>& names);

}  // namespace behave::core
