// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/pty.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace behave::sim {
namespace {

Error os_error(const std::string& what) {
  return Error{what + ": " + std::strerror(errno)};
}

}  // namespace

Pty::Pty(Pty&& other) noexcept {
  *this = std::move(other);
}

Pty& Pty::operator=(Pty&& other) noexcept {
  if (this != &other) {
    close();
    master_ = std::exchange(other.master_, -1);
    slave_ = std::exchange(other.slave_, -1);
    link_path_ = std::move(other.link_path_);
    slave_path_ = std::move(other.slave_path_);
  }
  return *this;
}

Pty::~Pty() {
  close();
}

Result<Pty> Pty::open(const std::string& link_path) {
  Pty pty;
  pty.master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (pty.master_ < 0) return os_error("posix_openpt");
  if (grantpt(pty.master_) != 0 || unlockpt(pty.master_) != 0) return os_error("grantpt/unlockpt");
  const char* name = ptsname(pty.master_);
  if (!name) return os_error("ptsname");
  pty.slave_path_ = name;
  pty.slave_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (pty.slave_ < 0) return os_error("open " + pty.slave_path_);
  termios raw{};
  if (tcgetattr(pty.slave_, &raw) != 0) return os_error("tcgetattr");
  cfmakeraw(&raw);
  cfsetspeed(&raw, B115200);
  if (tcsetattr(pty.slave_, TCSANOW, &raw) != 0) return os_error("tcsetattr");
  struct stat existing {};
  if (lstat(link_path.c_str(), &existing) == 0) {
    if (!S_ISLNK(existing.st_mode)) return Error{link_path + " exists and is not a symlink"};
    ::unlink(link_path.c_str());
  }
  if (::symlink(name, link_path.c_str()) != 0) return os_error("symlink " + link_path);
  pty.link_path_ = link_path;
  return pty;
}

void Pty::close() {
  if (!link_path_.empty()) ::unlink(link_path_.c_str());
  link_path_.clear();
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
  slave_ = master_ = -1;
}

}  // namespace behave::sim
