// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The daemon's own allocator hooks: every operator new and delete in the process is counted
// against the thread that calls it, so the guard can see what a behaviour's step kept
// (what it allocated and did not free) on the control thread. Memory a plugin takes with
// malloc directly is not seen here; MemoryMax= in the unit bounds the whole process.
#include <cstdint>

namespace behave::alloc {

// Bytes this thread has allocated with operator new and not freed (it can go negative:
// memory freed here that another thread allocated).
std::int64_t thread_held_bytes();

}  // namespace behave::alloc
