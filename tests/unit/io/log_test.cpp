// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The daemon's log never blocks its caller: stderr is made a 4 KiB pipe that nobody reads
// (a journal that fell behind), and the calling thread logs far more than the pipe and the
// queue hold. It returns; the lines that did not fit are dropped and counted.
#include "behave/io/log.hpp"

#include <spdlog/async.h>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <regex>
#include <string>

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
  stop_logging_asynchronously();
  EXPECT_EQ(log_lines_dropped(), 0U);  // synchronous again: nothing queued, nothing dropped
  spdlog::drop_all();
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
  ::close(saved_stderr);
}

// One line logged with stderr on `fd`, read back from `reader`.
std::string one_line_through(int fd, int reader) {
  const int saved_stderr = ::dup(STDERR_FILENO);
  ::dup2(fd, STDERR_FILENO);
  init_logging(false);
  spdlog::warn("cliff ahead");
  spdlog::default_logger()->flush();
  ::dup2(saved_stderr, STDERR_FILENO);
  ::close(saved_stderr);
  spdlog::drop_all();
  std::string line;
  char c = 0;
  while (::read(reader, &c, 1) == 1 && c != '\n')
    line += c;
  return line;
}

// For the journal (or any pipe or file): "<4>" and the message, which journald reads as the
// priority. On a terminal: the time and the level's name, which a person reads.
TEST(Log, TheJournalGetsPrioritiesAndATerminalGetsTimesAndLevelNames) {
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  EXPECT_EQ(one_line_through(pipe_fds[1], pipe_fds[0]), "<4>cliff ahead");
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);

  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const int terminal = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
  ASSERT_GE(terminal, 0);
  termios raw{};
  ::tcgetattr(terminal, &raw);
  ::cfmakeraw(&raw);
  ::tcsetattr(terminal, TCSANOW, &raw);
  const auto line = one_line_through(terminal, master);
  EXPECT_TRUE(std::regex_match(
      line, std::regex(R"(\d{4}-\d{2}-\d{2} \d{2}:\d{2}:\d{2}\.\d{3} warning: cliff ahead)")))
      << line;
  ::close(terminal);
  ::close(master);
}

}  // namespace
}  // namespace behave::io
