// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// One daemon per robot: the serial device is claimed with an advisory write lock (which a
// second behaved finds, and whose holder /proc/locks names) and TIOCEXCL (which keeps
// every other program's open() out). The exclusive flag outlives a close on some devices
// (pseudo-terminals), so every way out of the daemon that it controls releases it.
#include <sys/types.h>
#include <string>

#include "behave/result.hpp"

namespace behave::io {

// Claims the open device `fd` (also marks it close-on-exec: no child may write to the
// robot). The error names the holder when another process has it.
Status claim_device(int fd, const std::string& device);
// Lets other programs open it again (TIOCNXCL); async-signal-safe.
void release_device(int fd);
// The process holding a POSIX lock on `device`, from /proc/locks; -1 if none is found.
pid_t device_lock_holder(const std::string& device);
// Why the device cannot be had, naming the holder if there is one.
std::string in_use_message(const std::string& device);

}  // namespace behave::io
