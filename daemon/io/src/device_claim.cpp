// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/device_claim.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace behave::io {

pid_t device_lock_holder(const std::string& device) {
  struct stat st {};
  if (::stat(device.c_str(), &st) != 0) return -1;
  // "1: POSIX  ADVISORY  WRITE 1234 00:05:3 0 EOF": the pid, then the device's file system
  // (major:minor, hex) and inode.
  char where[64];
  std::snprintf(where, sizeof where, "%02x:%02x:%lu", major(st.st_dev), minor(st.st_dev),
                static_cast<unsigned long>(st.st_ino));
  std::ifstream locks("/proc/locks");
  for (std::string line; std::getline(locks, line);) {
    std::istringstream fields(line);
    std::string number, kind, advisory, access, file;
    long pid = -1;
    fields >> number >> kind >> advisory >> access >> pid >> file;
    if (kind == "POSIX" && file == where) return static_cast<pid_t>(pid);
  }
  return -1;
}

std::string in_use_message(const std::string& device) {
  const pid_t holder = device_lock_holder(device);
  return device + " is in use by " +
         (holder > 0 ? "pid " + std::to_string(holder) + " (another behaved?)"
                     : std::string("another program"));
}

Status claim_device(int fd, const std::string& device) {
  ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  if (::fcntl(fd, F_SETLK, &lock) != 0) {
    if (errno == EACCES || errno == EAGAIN) return Error{in_use_message(device)};
    // No locking here (some file systems): TIOCEXCL alone still keeps others out.
  }
  ::ioctl(fd, TIOCEXCL);
  return {};
}

void release_device(int fd) {
  if (fd >= 0) ::ioctl(fd, TIOCNXCL);
}

}  // namespace behave::io
