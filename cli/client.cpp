// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "client.hpp"

#include <grp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace behave::cli {
namespace {

// Why connecting failed, and what to do about it.
std::string connect_error(const std::string& path, int error, bool defaulted) {
  const std::string head = "cannot connect to " + path + ": " + std::strerror(error);
  struct stat st {};
  if ((error == EACCES || error == EPERM) && ::stat(path.c_str(), &st) == 0) {
    const group* g = ::getgrgid(st.st_gid);
    const std::string name = g ? g->gr_name : std::to_string(st.st_gid);
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    return head + ". The socket is group " + name + " (mode " + mode +
           "): join that group (sudo usermod -aG " + name +
           " $USER, then log in again) or run as root";
  }
  if (error == ECONNREFUSED)
    return head + ". No daemon answers on it: behaved is not running (systemctl status behaved)";
  if (error == ENOENT && defaulted)
    return head +
           ". No socket in the default places (/run/behaved/behaved.sock, "
           "$XDG_RUNTIME_DIR/behaved.sock, then this one): is behaved running "
           "(systemctl status behaved)? Name its socket with --socket PATH";
  if (error == ENOENT) return head + ". Is behaved running with socket.path = \"" + path + "\"?";
  return head + " (is behaved running? --socket PATH)";
}

}  // namespace

Client::~Client() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<std::string> Client::connect(const std::string& path, bool defaulted) {
  sockaddr_un address{};
  if (path.size() >= sizeof address.sun_path) return "socket path too long: " + path;
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.data(), path.size());
  fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0 || ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    return connect_error(path, errno, defaulted);
  }
  auto greeting = receive(std::chrono::seconds(5));
  if (!greeting) return "no greeting from " + path + (error_.empty() ? "" : ": " + error_);
  if (greeting->value("class", "") == "ERROR") return greeting->value("message", "refused");
  if (greeting->value("class", "") != "VERSION") return "unexpected greeting: " + greeting->dump();
  if (greeting->value("proto_major", 0) != 1) {
    return "the daemon speaks protocol " + std::to_string(greeting->value("proto_major", 0)) +
           ", behavectl 1";
  }
  version_ = *greeting;
  return std::nullopt;
}

bool Client::send(const nlohmann::json& request) {
  const std::string line = request.dump() + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::send(fd_, line.data() + done, line.size() - done, MSG_NOSIGNAL);
    if (n <= 0) {
      error_ = std::strerror(errno);
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

std::optional<nlohmann::json> Client::receive(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      const std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      auto message = nlohmann::json::parse(line, nullptr, false);
      if (message.is_discarded() || !message.is_object()) {
        error_ = "malformed line from the daemon";
        return std::nullopt;
      }
      return message;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd fds{fd_, POLLIN, 0};
    const int ready = ::poll(&fds, 1, static_cast<int>(std::max<long>(0, left.count())));
    if (ready < 0 && errno == EINTR) {
      error_ = "interrupted";
      return std::nullopt;
    }
    if (ready <= 0) {
      error_ = "timed out";
      return std::nullopt;
    }
    char chunk[8192];
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n <= 0) {
      error_ = "the daemon closed the connection";
      return std::nullopt;
    }
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

}  // namespace behave::cli
