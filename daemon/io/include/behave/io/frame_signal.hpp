// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The I/O thread's word to the control thread that a proven frame has been published: a
// sequence number with a futex on it, so that the control thread sleeps until a frame lands
// or an absolute deadline passes, whichever is first, without a lock or an allocation.
#include <atomic>
#include <cstdint>

#include "behave/sensor_frame.hpp"

namespace behave::io {

class FrameSignal {
 public:
  // After LatestValue::publish, on the I/O thread.
  void notify();
  std::uint32_t sequence() const { return sequence_.load(std::memory_order_acquire); }
  // Sleeps until the sequence is no longer `seen` (true) or `deadline` passes (false);
  // returns at once if it already moved on.
  bool wait_until(std::uint32_t seen, TimePoint deadline);

 private:
  std::atomic<std::uint32_t> sequence_{0};
  static_assert(std::atomic<std::uint32_t>::is_always_lock_free);
};

}  // namespace behave::io
