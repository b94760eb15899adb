// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// mlockall, only where the process may lock what it will map. With CAP_IPC_LOCK or an
// unlimited RLIMIT_MEMLOCK it always may. Otherwise every mapping made after
// mlockall(MCL_FUTURE), thread stacks and malloc arenas included, counts against the limit
// and fails once it is reached, so the lock is taken only when the limit leaves
// `headroom_bytes` above what is mapped already.
#include <cstddef>
#include <string>

namespace behave::io {

struct MemoryLockOutcome {
  bool locked = false;
  std::string warning;  // why not, when not
};

MemoryLockOutcome lock_memory_within_limits(std::size_t headroom_bytes);

// Undoes it (a thread that could not be created under the lock).
void unlock_memory();

}  // namespace behave::io
