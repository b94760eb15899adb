// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Loads and configures a plugin once in a child process before the daemon does: whatever
// its loading or its configure does — a static initialiser that throws (which ends a
// process from inside dlopen), abort, exit, a crash — only the child suffers, and the
// parent gets a clear error naming the path and the stage. Only for a process with one
// thread (start-up and --check-config; a reload runs --check-config as a new process): a
// child forked from a threaded process may not call dlopen.
#include <string>

#include "behave/core/config.hpp"
#include "behave/result.hpp"

namespace behave::core {

Status preflight_plugin(const BehaviourConfig& behaviour, const std::string& plugin_dir);

}  // namespace behave::core
