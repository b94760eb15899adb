// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// What happened in a tick, for logs and the API; a fixed list, so the control thread
// never allocates to report it.
#include <array>
#include <cstdint>

namespace behave::core {

enum class EventKind : std::uint8_t {
  mode_changed,
  docked,
  undocked,       // left the contacts when asked
  contact_lost,   // left the contacts unasked: docking resumes
  quarantined,    // `index` is the behaviour
  stale_sensors,  // no fresh frame: the robot is stopped
  sensors_fresh,
  safety_hold,  // a wheel is dropped: waiting before re-entering Safe
};

struct Event {
  EventKind kind{};
  int index = -1;
};

class EventList {
 public:
  static constexpr std::size_t capacity = 16;
  void push(Event e) {
    if (size_ < capacity) events_[size_++] = e;
  }
  const Event* begin() const { return events_.data(); }
  const Event* end() const { return events_.data() + size_; }
  std::size_t size() const { return size_; }
  bool contains(EventKind kind) const {
    for (const auto& e : *this) {
      if (e.kind == kind) return true;
    }
    return false;
  }

 private:
  std::array<Event, capacity> events_{};
  std::size_t size_ = 0;
};

}  // namespace behave::core
