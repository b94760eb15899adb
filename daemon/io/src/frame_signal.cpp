// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/frame_signal.hpp"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>

namespace behave::io {
namespace {

// The futex word is the atomic's own storage: lock-free, with the layout of its value.
std::uint32_t* word(std::atomic<std::uint32_t>& a) {
  return reinterpret_cast<std::uint32_t*>(&a);
}

}  // namespace

void FrameSignal::notify() {
  sequence_.fetch_add(1, std::memory_order_release);
  ::syscall(SYS_futex, word(sequence_), FUTEX_WAKE_PRIVATE, 1, nullptr, nullptr, 0);
}

bool FrameSignal::wait_until(std::uint32_t seen, TimePoint deadline) {
  const auto ns = deadline.time_since_epoch().count();
  const timespec at{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  while (sequence() == seen) {
    // WAIT_BITSET takes an absolute CLOCK_MONOTONIC time (steady_clock's); it returns at
    // once (EAGAIN) if the word moved on before the call, so no notify is missed.
    const long rc = ::syscall(SYS_futex, word(sequence_), FUTEX_WAIT_BITSET_PRIVATE, seen, &at,
                              nullptr, FUTEX_BITSET_MATCH_ANY);
    if (rc != 0 && errno == ETIMEDOUT) return sequence() != seen;
  }
  return true;
}

}  // namespace behave::io
