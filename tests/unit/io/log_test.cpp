// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The daemon's log never blocks its caller: stderr is made a 4 KiB pipe that nobody reads
// (a journal that fell behind), and the calling thread logs far more than the pipe and the
// queue hold. It returns; the lines that did not fit are dropped and counted.
#include "behave/io/log.hpp"

#include <spdlog/async.h>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace behave::io {
namespace {

TEST(Log, AReaderThatDoesNotReadNeverBlocksTheCallerAndDropsAreCounted) {
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  ASSERT_GE(::fcntl(pipe_fds[1], F_SETPIPE_SZ, 4096), 0);
  const int saved_stderr = ::dup(STDERR_FILENO);
  ::dup2(pipe_fds[1], STDERR_FILENO);
  init_logging(false);
  log_asynchronously();
  for (int i = 0; i < 20000; ++i)
    spdlog::info("line {} of a flood nobody reads", i);  // blocking here would hang the test
  const auto dropped = log_lines_dropped();
  // Now read the pipe until the logging thread has written all it kept, then put stderr back.
  char sink[65536];
  ::fcntl(pipe_fds[0], F_SETFL, O_NONBLOCK);
  while (spdlog::thread_pool()->queue_size() > 0 || ::read(pipe_fds[0], sink, sizeof sink) > 0) {
    [[maybe_unused]] const auto n = ::read(pipe_fds[0], sink, sizeof sink);
  }
  ::dup2(saved_stderr, STDERR_FILENO);
  EXPECT_GT(dropped, 10000U) << "the queue holds 1024 lines and the pipe a few dozen";
  spdlog::drop_all();
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
  ::close(saved_stderr);
}

}  // namespace
}  // namespace behave::io
