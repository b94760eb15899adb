// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/robot_wire.hpp"

#include <poll.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace behave::io {

bool RobotWire::try_write(const oi::CommandList& commands) {
  if (flushed_.load(std::memory_order_acquire) != handed_.load(std::memory_order_relaxed))
    return false;  // what was handed over must go out first
  if (busy_.exchange(true, std::memory_order_acquire)) return false;
  bool written = false;
  int queued = 0;
  if (fd_ >= 0 && ::ioctl(fd_, TIOCOUTQ, &queued) == 0 && queued <= max_queued_bytes) {
    std::array<std::uint8_t, oi::CommandList::capacity * oi::Command::capacity> bytes{};
    std::size_t size = 0;
    for (const auto& c : commands) {
      std::memcpy(bytes.data() + size, c.bytes.data(), c.size);
      size += c.size;
    }
    written = write_whole(bytes.data(), size);
  }
  unlock();
  return written;
}

// With a few bytes queued every tty driver takes a tick's 5-48 bytes whole or not at all. If
// one ever takes part, the rest must follow before anything else or the OI reads the next
// command's bytes as this one's: it is finished here, waiting at most 5 ms.
bool RobotWire::write_whole(const std::uint8_t* bytes, std::size_t size) {
  auto n = ::write(fd_, bytes, size);
  if (n <= 0) return false;
  if (static_cast<std::size_t>(n) == size) return true;
  partial_writes_.fetch_add(1, std::memory_order_relaxed);
  std::size_t done = static_cast<std::size_t>(n);
  for (int tries = 0; done < size && tries < 5; ++tries) {
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, 1) < 0 && errno != EINTR) break;
    n = ::write(fd_, bytes + done, size - done);
    if (n > 0) done += static_cast<std::size_t>(n);
  }
  return true;  // as far as order goes it was written here; the rest of a jam is the link's
}

void RobotWire::lock() {
  while (busy_.exchange(true, std::memory_order_acquire))
    ::sched_yield();  // the control thread is inside one write(): microseconds
}

}  // namespace behave::io
