// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A value that changes only when N consecutive fresh frames agree on the new one, so that
// no mode change (and no OI mode command) rests on one frame: a corrupt frame that passed
// every check is still only one frame.
#include <cstdint>

namespace behave::core {

template <class T>
class Evidence {
 public:
  explicit Evidence(T initial = {}, int frames_needed = 3)
      : agreed_(initial), candidate_(initial), needed_(frames_needed) {}

  // One fresh frame's observation; returns the agreed value.
  const T& observe(const T& seen) {
    if (seen == agreed_) {
      run_ = 0;
    } else if (run_ > 0 && seen == candidate_) {
      ++run_;
    } else {
      candidate_ = seen;
      run_ = 1;
    }
    if (run_ >= needed_) {
      agreed_ = seen;
      run_ = 0;
    }
    return agreed_;
  }
  const T& agreed() const { return agreed_; }
  void set_needed(int frames) { needed_ = frames; }

 private:
  T agreed_;
  T candidate_;
  int needed_;
  int run_ = 0;
};

}  // namespace behave::core
