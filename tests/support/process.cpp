// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "support/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace behave::test {
namespace {

using SteadyClock = std::chrono::steady_clock;

int remaining_ms(SteadyClock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - SteadyClock::now());
  return left.count() < 0 ? 0 : static_cast<int>(left.count());
}

// Reads what is available now into `buffer`; false on EOF.
bool drain(int fd, std::string& buffer) {
  char chunk[4096];
  const ssize_t n = ::read(fd, chunk, sizeof chunk);
  if (n == 0) errno = 0;
  if (n <= 0) return n < 0 && errno == EAGAIN;
  buffer.append(chunk, static_cast<std::size_t>(n));
  return true;
}

}  // namespace

Process::Process(std::vector<std::string> argv, std::vector<std::string> extra_env) {
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe");
  pid_ = ::fork();
  if (pid_ == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::dup2(err[1], STDERR_FILENO);
    for (auto& assignment : extra_env)
      ::putenv(assignment.data());
    std::vector<char*> args;
    for (auto& a : argv)
      args.push_back(a.data());
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  stdout_fd_ = out[0];
  stderr_fd_ = err[0];
  ::fcntl(stdout_fd_, F_SETFL, O_NONBLOCK);
  ::fcntl(stderr_fd_, F_SETFL, O_NONBLOCK);
}

Process::~Process() {
  if (!status_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  ::close(stdout_fd_);
  ::close(stderr_fd_);
}

std::optional<std::string> Process::read_line(std::chrono::milliseconds timeout) {
  const auto deadline = SteadyClock::now() + timeout;
  while (true) {
    const auto newline = stdout_buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = stdout_buffer_.substr(0, newline);
      stdout_buffer_.erase(0, newline + 1);
      return line;
    }
    pollfd fds{stdout_fd_, POLLIN, 0};
    const int ready = ::poll(&fds, 1, remaining_ms(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {
      if (ready < 0) last_error_ = "poll: " + std::string(std::strerror(errno));
      return std::nullopt;
    }
    if (!drain(stdout_fd_, stdout_buffer_)) {
      if (errno == EINTR) continue;
      last_error_ = "stdout closed";
      return std::nullopt;
    }
  }
}

std::optional<std::string> Process::wait_for_line(const std::string& text,
                                                  std::chrono::milliseconds timeout) {
  const auto deadline = SteadyClock::now() + timeout;
  while (auto line = read_line(std::chrono::milliseconds(remaining_ms(deadline)))) {
    if (line->find(text) != std::string::npos) return line;
  }
  return std::nullopt;
}

void Process::signal(int signo) {
  if (!status_) ::kill(pid_, signo);
}

std::optional<int> Process::wait_exit(std::chrono::milliseconds timeout) {
  if (status_) return status_;
  // The pidfd becomes readable when the child exits; stderr is drained meanwhile so a
  // chatty child never blocks on a full pipe.
  const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
  const auto deadline = SteadyClock::now() + timeout;
  while (true) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      ::close(pidfd);
      return status_;
    }
    if (SteadyClock::now() >= deadline) {
      ::close(pidfd);
      return std::nullopt;
    }
    pollfd fds[2] = {{pidfd, POLLIN, 0}, {stderr_fd_, POLLIN, 0}};
    if (::poll(fds, 2, remaining_ms(deadline)) > 0 && (fds[1].revents & POLLIN)) {
      drain(stderr_fd_, stderr_buffer_);
    }
  }
}

std::string Process::stderr_text() {
  while (true) {
    char buf[4096];
    const ssize_t n = ::read(stderr_fd_, buf, sizeof buf);
    if (n <= 0) break;
    stderr_buffer_.append(buf, static_cast<std::size_t>(n));
  }
  return stderr_buffer_;
}

bool Process::wait_for_stderr(const std::string& text, std::chrono::milliseconds timeout) {
  const auto deadline = SteadyClock::now() + timeout;
  while (stderr_text().find(text) == std::string::npos) {
    const int left = remaining_ms(deadline);
    if (left <= 0) return false;
    pollfd p{stderr_fd_, POLLIN, 0};
    if (::poll(&p, 1, left) <= 0) return stderr_text().find(text) != std::string::npos;
    if (p.revents & (POLLHUP | POLLERR) && !(p.revents & POLLIN))
      return stderr_text().find(text) != std::string::npos;
  }
  return true;
}

SerialClient::SerialClient(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) return;
  termios raw{};
  ::tcgetattr(fd_, &raw);
  ::cfmakeraw(&raw);
  ::cfsetspeed(&raw, B115200);
  ::tcsetattr(fd_, TCSANOW, &raw);
}

SerialClient::~SerialClient() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialClient::write(const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n <= 0) {
      pollfd fds{fd_, POLLOUT, 0};
      if (::poll(&fds, 1, 1000) <= 0) return;
      continue;
    }
    done += static_cast<std::size_t>(n);
  }
}

std::vector<std::uint8_t> SerialClient::read(std::chrono::milliseconds timeout,
                                             std::size_t at_least) {
  std::vector<std::uint8_t> out;
  const auto deadline = SteadyClock::now() + timeout;
  while (out.size() < at_least) {
    pollfd fds{fd_, POLLIN, 0};
    if (::poll(&fds, 1, remaining_ms(deadline)) <= 0) break;
    std::uint8_t chunk[4096];
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n <= 0) break;
    out.insert(out.end(), chunk, chunk + n);
  }
  return out;
}

bool SerialClient::wait_for_hangup(std::chrono::milliseconds timeout) {
  const auto deadline = SteadyClock::now() + timeout;
  while (SteadyClock::now() < deadline) {
    pollfd fds{fd_, POLLIN, 0};
    if (::poll(&fds, 1, remaining_ms(deadline)) <= 0) return false;
    if (fds.revents & (POLLHUP | POLLERR)) return true;
    std::uint8_t chunk[4096];
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n == 0 || (n < 0 && errno != EAGAIN)) return true;
  }
  return false;
}

bool wait_for_path(const std::string& path, bool exists, std::chrono::milliseconds timeout) {
  // inotify on the parent directory wakes the wait when an entry appears or goes.
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  const int watch = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  ::inotify_add_watch(watch, dir.c_str(), IN_CREATE | IN_DELETE | IN_MOVED_TO | IN_MOVED_FROM);
  const auto deadline = SteadyClock::now() + timeout;
  bool reached = false;
  while (true) {
    struct stat st {};
    if ((::lstat(path.c_str(), &st) == 0) == exists) {
      reached = true;
      break;
    }
    pollfd fds{watch, POLLIN, 0};
    if (::poll(&fds, 1, remaining_ms(deadline)) <= 0) break;
    char events[4096];
    while (::read(watch, events, sizeof events) > 0) {
    }
  }
  ::close(watch);
  return reached;
}

std::string scratch_dir() {
  char pattern[] = "/tmp/behave-test-XXXXXX";
  const char* dir = ::mkdtemp(pattern);
  if (!dir) throw std::runtime_error("mkdtemp");
  return dir;
}

}  // namespace behave::test
