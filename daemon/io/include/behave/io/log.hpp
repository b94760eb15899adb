// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Logging to stderr via spdlog: with journald's level prefixes (<3> error ... <7> debug) for
// the journal, a pipe or a file (journalctl -p reads them), and as readable times and level
// names on a terminal ("2026-12-17 15:10:00.123 warning: ...").
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>

namespace behave::io {

enum class LogStyle { journal, terminal };
// terminal when stderr is a terminal, journal otherwise (decided when logging starts).
LogStyle stderr_log_style();

// Synchronous: for start-up and the one-shot commands (--check-config), whose lines must
// all come out before they exit.
void init_logging(bool debug);
// From here on a line is queued (at most 1024) and written by a logging thread: a journal
// or a pipe that reads slowly never blocks the I/O thread (or anyone); when the queue is
// full the oldest line is dropped and counted.
void log_asynchronously();
std::uint64_t log_lines_dropped();
// Drains the queue, joins the logging thread and logs synchronously again. The last
// release of the asynchronous logger then comes after the join, in the caller's thread:
// ThreadSanitizer cannot see libspdlog's own hand-off of it, which is not instrumented.
void stop_logging_asynchronously();
// Before an exit that runs no destructor: waits, at most `limit`, for the queue to drain.
void flush_logs_within(std::chrono::milliseconds limit);

}  // namespace behave::io
