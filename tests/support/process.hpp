// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Test helpers for integration tests: a child process whose stdout is read line by line,
// and a raw serial client on a pty. Every wait has a generous timeout; none sleeps.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace behave::test {

using namespace std::chrono_literals;

class Process {
 public:
  // Starts `argv[0]` with the arguments; stdout (and stderr, if asked) come back through pipes.
  explicit Process(std::vector<std::string> argv, std::vector<std::string> extra_env = {});
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  ~Process();  // kills the child if it is still running

  // The next whole stdout line, or nullopt on timeout or EOF.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout = 10s);
  // Reads lines until one contains `text`; returns it.
  std::optional<std::string> wait_for_line(const std::string& text,
                                           std::chrono::milliseconds timeout = 10s);
  void signal(int signo);
  // The exit status (or 128 + signal), or nullopt if it did not exit in time.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout = 10s);
  // Everything the child wrote to stderr so far (read without blocking).
  std::string stderr_text();
  // Waits until stderr holds `text` (from the start of the child's life); whether it came.
  bool wait_for_stderr(const std::string& text, std::chrono::milliseconds timeout = 10s);
  int pid() const { return pid_; }
  // The read end of the child's stderr pipe (to shrink it, say: a slow reader).
  int stderr_fd() const { return stderr_fd_; }
  // Why the last read_line gave nothing, when it was not a timeout.
  const std::string& last_error() const { return last_error_; }

 private:
  int pid_ = -1;
  int stdout_fd_ = -1;
  int stderr_fd_ = -1;
  std::string stdout_buffer_;
  std::string stderr_buffer_;
  std::optional<int> status_;
  std::string last_error_;
};

// A host's end of the serial link: opens the device in raw mode.
class SerialClient {
 public:
  explicit SerialClient(const std::string& path);
  ~SerialClient();
  bool is_open() const { return fd_ >= 0; }
  void write(const std::vector<std::uint8_t>& bytes);
  // Bytes that arrive within `timeout` (returns early once `at_least` have come).
  std::vector<std::uint8_t> read(std::chrono::milliseconds timeout, std::size_t at_least = 1);
  // Waits until the device reports end of file or an error (the cable was pulled).
  bool wait_for_hangup(std::chrono::milliseconds timeout);
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

// Waits (polling the file system, bounded) until `path` exists or stops existing.
bool wait_for_path(const std::string& path, bool exists, std::chrono::milliseconds timeout);

// A fresh directory under /tmp for one test's links and sockets.
std::string scratch_dir();

}  // namespace behave::test
