// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The robot's serial descriptor, written by both hot threads. The control thread writes its
// tick's commands itself, at once, with no hop to the I/O thread: the drive goes out
// microseconds after the frame it answers. It does so only whole (one write() of every
// command of the tick), only while the I/O thread is not writing, and only once all it
// handed over before has gone out; otherwise the I/O thread writes them, in order. So
// commands never interleave and never overtake one another.
#include <atomic>
#include <cstdint>

#include "behave/oi/command.hpp"

namespace behave::io {

class RobotWire {
 public:
  // Bytes already queued in the tty beyond which the control thread does not write: a link
  // that backed up is the I/O thread's to wait on.
  static constexpr int max_queued_bytes = 256;

  // Control thread. True if every command was written; false (nothing written) if the wire
  // is busy, closed or backed up: the caller hands the commands over and says so.
  bool try_write(const oi::CommandList& commands);
  void handed_over() { handed_.fetch_add(1, std::memory_order_release); }
  std::uint64_t partial_writes() const { return partial_writes_.load(std::memory_order_relaxed); }

  // I/O thread. lock() waits out the control thread's one write() (yielding).
  void lock();
  void unlock() { busy_.store(false, std::memory_order_release); }
  void set_fd(int fd) { fd_ = fd; }  // with the lock held
  std::uint64_t handed() const { return handed_.load(std::memory_order_acquire); }
  // Everything counted by handed() up to `upto` has been written (or dropped with the port).
  void flushed(std::uint64_t upto) { flushed_.store(upto, std::memory_order_release); }

 private:
  bool write_whole(const std::uint8_t* bytes, std::size_t size);

  std::atomic<bool> busy_{false};
  int fd_ = -1;  // guarded by busy_
  std::atomic<std::uint64_t> handed_{0};
  std::atomic<std::uint64_t> flushed_{0};
  std::atomic<std::uint64_t> partial_writes_{0};
};

}  // namespace behave::io
