// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The robot's own time between the frames a behaviour sees, for rates (a derivative, an
// integral, a filter's time constant). The robot samples its sensors once per 15 ms stream
// frame; the tick's measured period (Context::period) adds the host's wake jitter to that,
// which a derivative over one frame would take for a change in the wall. The frames' stamps
// carry much less of it, and whole frames between them carry none.
#include <algorithm>
#include <chrono>
#include <cstdint>

#include "behave/behaviour.hpp"
#include "behave/sensor_frame.hpp"

namespace behave {

// The OI's sensor stream sends one frame every 15 ms.
inline constexpr std::chrono::milliseconds stream_frame_period{15};

// The whole stream frames an interval spans, at least one: a frame late or early by less
// than half a frame is still the next one. 0 for an interval that is not positive.
inline std::int64_t whole_frames(std::chrono::nanoseconds interval) {
  if (interval <= std::chrono::nanoseconds::zero()) return 0;
  const auto half = std::chrono::nanoseconds(stream_frame_period) / 2;
  return std::max<std::int64_t>(1, (interval + half) / stream_frame_period);
}

// The seconds of robot time since the last frame it was given, from the frames' stamps:
// whole frames (a frame passed over counts), 0 for the first frame and for the same frame
// again. Frames with no stamp (a hand-made test frame) fall back on the tick's period.
class FrameInterval {
 public:
  double seconds_since_last(const SensorFrame& frame, std::chrono::nanoseconds tick_period) {
    std::int64_t frames = 0;
    if (frame.stamp == TimePoint{}) {
      frames = whole_frames(tick_period);
    } else {
      if (last_stamp_ != TimePoint{}) frames = whole_frames(frame.stamp - last_stamp_);
      last_stamp_ = std::max(last_stamp_, frame.stamp);
    }
    return std::chrono::duration<double>(frames * stream_frame_period).count();
  }
  double seconds_since_last(const Context& ctx) {
    return seconds_since_last(ctx.frame, ctx.period);
  }
  // The next frame starts afresh (0 s), as after a pause in which frames were not seen.
  void reset() { last_stamp_ = TimePoint{}; }

 private:
  TimePoint last_stamp_{};
};

}  // namespace behave
