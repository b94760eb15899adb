// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The configured behaviours, loaded and configured, in priority order.
#include <string>
#include <vector>

#include "behave/core/config.hpp"
#include "behave/core/controller.hpp"
#include "behave/core/guarded_behaviour.hpp"
#include "behave/core/plugin_loader.hpp"

namespace behave::core {

// `plugin_dir` is used when the config names none. With `step_budgets` off (the lockstep
// runner), no step is timed against its budget, so results do not depend on the machine.
// With `preflight` (start-up: one thread), each plugin is first loaded in a child process.
Result<std::vector<GuardedBehaviour>> build_behaviours(const Config& config,
                                                       const std::string& plugin_dir,
                                                       bool step_budgets = true,
                                                       bool preflight = false);

// The controller settings the config implies.
ControllerConfig controller_config(const Config& config, std::uint64_t seed);

}  // namespace behave::core
