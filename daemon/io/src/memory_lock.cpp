// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/memory_lock.hpp"

#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

namespace behave::io {
namespace {

constexpr int cap_ipc_lock = 14;  // linux/capability.h

// A field of /proc/self/status ("VmSize:  1234 kB", "CapEff: 0000003fffffffff").
std::string status_field(const std::string& key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) == 0) return line.substr(key.size() + 1);
  }
  return {};
}

bool has_ipc_lock_capability() {
  const auto text = status_field("CapEff");
  if (text.empty()) return false;
  return (std::stoull(text, nullptr, 16) >> cap_ipc_lock) & 1U;
}

std::size_t mapped_bytes() {
  const auto text = status_field("VmSize");
  return text.empty() ? 0 : std::stoull(text) * 1024;
}

std::string mib(std::size_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

}  // namespace

MemoryLockOutcome lock_memory_within_limits(std::size_t headroom_bytes) {
  rlimit limit{};
  ::getrlimit(RLIMIT_MEMLOCK, &limit);
  if (limit.rlim_cur != RLIM_INFINITY && !has_ipc_lock_capability()) {
    const std::size_t needed = mapped_bytes() + headroom_bytes;
    if (limit.rlim_cur < needed) {
      return {false, "control.lock_memory: not locking memory: RLIMIT_MEMLOCK is " +
                         mib(limit.rlim_cur) + ", it needs about " + mib(needed) +
                         " (LimitMEMLOCK= in the unit, or CAP_IPC_LOCK); the control thread "
                         "may page-fault"};
    }
  }
  // Locked as each page is first touched (MCL_ONFAULT, Linux 4.4): what the hot path uses is
  // resident and never paged out, and the libraries' code it never runs is not read in
  // and pinned; mlockall without it made 12 MiB resident where 7 are used.
  if (::mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) != 0 &&
      (errno != EINVAL || ::mlockall(MCL_CURRENT | MCL_FUTURE) != 0)) {
    return {false, std::string("control.lock_memory: mlockall refused (") + std::strerror(errno) +
                       "): the control thread may page-fault"};
  }
  return {true, {}};
}

void unlock_memory() {
  ::munlockall();
}

}  // namespace behave::io
