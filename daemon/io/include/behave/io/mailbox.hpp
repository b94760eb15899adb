// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// What crosses between the I/O thread and the control thread: a latest-value mailbox and a
// bounded single-producer single-consumer queue. Wait-free, no locks; each owns its storage,
// so nothing is allocated after start and nothing crosses as a raw pointer.
#include <array>
#include <atomic>
#include <cstdint>
#include <utility>

namespace behave::io {

// Triple buffer: one writer, one reader; the reader always gets the newest whole value.
template <class T>
class LatestValue {
 public:
  void publish(const T& value) {
    slots_[back_] = value;
    back_ =
        middle_.exchange(static_cast<std::uint8_t>(back_ | fresh_bit), std::memory_order_acq_rel) &
        index_mask;
  }
  // Copies the newest value into `out` if one was published since the last take.
  bool take(T& out) {
    if ((middle_.load(std::memory_order_relaxed) & fresh_bit) == 0) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & index_mask;
    out = slots_[front_];
    return true;
  }

 private:
  static constexpr std::uint8_t fresh_bit = 4;
  static constexpr std::uint8_t index_mask = 3;
  std::array<T, 3> slots_{};
  std::atomic<std::uint8_t> middle_{1};
  std::uint8_t back_ = 0;   // the writer's
  std::uint8_t front_ = 2;  // the reader's
};

// A bounded ring; push fails (returns false, and the value stays with the caller) when full
// rather than wait. Move-only values (a behaviour set being handed over) move through it.
template <class T, std::size_t Capacity>
class SpscQueue {
  static_assert((Capacity & (Capacity - 1)) == 0, "capacity must be a power of two");

 public:
  bool push(T&& value) {
    const auto head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == Capacity) return false;
    slots_[head & (Capacity - 1)] = std::move(value);
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  bool push(const T& value) {  // copied straight into its slot (the control thread's outputs)
    const auto head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == Capacity) return false;
    slots_[head & (Capacity - 1)] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  bool pop(T& out) {
    const auto tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = std::move(slots_[tail & (Capacity - 1)]);
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }
  static constexpr std::size_t capacity() { return Capacity; }

 private:
  std::array<T, Capacity> slots_{};
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
};

}  // namespace behave::io
