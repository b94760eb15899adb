// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behaved_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace behave::mqtt {
namespace {

constexpr std::size_t max_line_bytes = 1 << 20;  // STATUS is about 1.5 kB
constexpr std::size_t max_outbox_bytes = 64 * 1024;

// One line within `timeout_ms`, for the greeting (the only blocking read).
std::optional<std::string> read_line(int fd, int timeout_ms, std::string& buffer) {
  while (buffer.find('\n') == std::string::npos) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    char chunk[4096];
    const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
    if (n <= 0) return std::nullopt;
    buffer.append(chunk, static_cast<std::size_t>(n));
  }
  const auto end = buffer.find('\n');
  std::string line = buffer.substr(0, end);
  buffer.erase(0, end + 1);
  return line;
}

}  // namespace

std::optional<std::string> BehavedLink::open(const std::string& path, double rate_hz) {
  close();
  sockaddr_un address{};
  if (path.size() >= sizeof address.sun_path) return "socket path too long: " + path;
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.data(), path.size());
  fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0 || ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    const std::string why = "cannot connect to " + path + ": " + std::strerror(errno);
    close();
    return why;
  }
  const auto greeting = read_line(fd_, 5000, inbox_);
  const auto j = greeting ? nlohmann::json::parse(*greeting, nullptr, false) : nlohmann::json();
  if (!j.is_object() || j.value("class", "") != "VERSION" || j.value("proto_major", 0) != 1) {
    const std::string why =
        greeting ? path + " refused or spoke another protocol: " + greeting->substr(0, 200)
                 : "no greeting from " + path + " within 5 s";
    close();
    return why;
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  send({{"class", "watch"}, {"rate_hz", rate_hz}});
  flush();
  return std::nullopt;
}

void BehavedLink::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  inbox_.clear();
  outbox_.clear();
}

bool BehavedLink::send(const nlohmann::json& request) {
  if (fd_ < 0 || outbox_.size() > max_outbox_bytes) return false;
  outbox_ += request.dump() + "\n";
  return true;
}

bool BehavedLink::flush() {
  while (!outbox_.empty()) {
    const ssize_t n = ::send(fd_, outbox_.data(), outbox_.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    if (n <= 0) {
      error_ = std::string("writing to behaved: ") + std::strerror(errno);
      return false;
    }
    outbox_.erase(0, static_cast<std::size_t>(n));
  }
  return true;
}

bool BehavedLink::read(std::vector<nlohmann::json>& messages) {
  char chunk[16384];
  for (;;) {
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (n <= 0) {
      error_ = n == 0 ? "behaved closed the connection" : std::string(std::strerror(errno));
      return false;
    }
    inbox_.append(chunk, static_cast<std::size_t>(n));
    if (inbox_.size() > max_line_bytes) {
      error_ = "a line from behaved longer than 1 MiB";
      return false;
    }
  }
  std::size_t start = 0;
  for (auto end = inbox_.find('\n'); end != std::string::npos; end = inbox_.find('\n', start)) {
    auto j =
        nlohmann::json::parse(inbox_.begin() + static_cast<std::ptrdiff_t>(start),
                              inbox_.begin() + static_cast<std::ptrdiff_t>(end), nullptr, false);
    if (j.is_object()) messages.push_back(std::move(j));
    start = end + 1;
  }
  inbox_.erase(0, start);
  return true;
}

}  // namespace behave::mqtt
