// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/decision_text.hpp"

#include <cstdio>

namespace behave::core {

std::string decision_text(const ControlOutput& out, const std::vector<std::string>& names) {
  const bool named = out.winner >= 0 && static_cast<std::size_t>(out.winner) < names.size();
  const std::string behaviour = named ? names[static_cast<std::size_t>(out.winner)] : "-";
  const std::string action = out.action.view().empty() ? "-" : std::string(out.action.view());
  const auto veto = out.vetoed_by == Veto::none ? std::string_view("-") : name(out.vetoed_by);
  char wheels[96];
  std::snprintf(wheels, sizeof wheels, " %.1f %.1f %d %lld", out.drive.left_mm_s,
                out.drive.right_mm_s, out.send_drive ? 1 : 0,
                static_cast<long long>(out.frame_stamp.time_since_epoch().count()));
  return std::string(name(out.mode)) + ' ' + behaviour + ' ' + action + ' ' + std::string(veto) +
         wheels;
}

}  // namespace behave::core
