// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Human output: aligned tables of the daemon's STATUS, STATS and EVENT objects.
#include <nlohmann/json.hpp>
#include <string>

namespace behave::cli {

std::string format_status(const nlohmann::json& status);
std::string format_stats(const nlohmann::json& stats);
std::string format_event(const nlohmann::json& event);
// One line for the live watch view when the output is not a terminal.
std::string format_status_line(const nlohmann::json& status);

}  // namespace behave::cli
