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

// The frames after the last one on the robot's schedule, `since` after that frame's place on
// it. A frame's latency is never less than the link's least, so measured from the schedule a
// frame is only ever late: late by up to 90% of a frame is still the next one (a loaded host
// reads a frame late far more often than a frame goes missing), and a frame that never came
// leaves at least two frames. 0 for a `since` that is not positive.
inline std::int64_t frames_after_schedule(std::chrono::nanoseconds since) {
  if (since <= std::chrono::nanoseconds::zero()) return 0;
  const auto allowed_lateness = std::chrono::nanoseconds(stream_frame_period) * 9 / 10;
  if (since < allowed_lateness) return 1;
  return 1 + (since - allowed_lateness) / stream_frame_period;
}

// The seconds of robot time since the last frame it was given, in whole frames (a frame
// passed over counts), from the frames' stamps measured against the robot's 15 ms schedule:
// a frame read late and the next one on time are a frame apart each, not two and then one.
// 0 for the first frame and for the same frame again. Frames with no stamp (a hand-made
// test frame) fall back on the tick's period.
class FrameInterval {
 public:
  double seconds_since_last(const SensorFrame& frame, std::chrono::nanoseconds tick_period) {
    std::int64_t frames = 0;
    if (frame.stamp == TimePoint{}) {
      frames = whole_frames(tick_period);
    } else if (frame.stamp > last_stamp_) {
      if (last_stamp_ == TimePoint{}) {
        schedule_ = frame.stamp;
      } else {
        frames = frames_after_schedule(frame.stamp - schedule_);
        follow_schedule(frame.stamp, frames);
      }
      last_stamp_ = frame.stamp;
    }
    return std::chrono::duration<double>(frames * stream_frame_period).count();
  }
  double seconds_since_last(const Context& ctx) {
    return seconds_since_last(ctx.frame, ctx.period);
  }
  // The next frame starts afresh (0 s), as after a pause in which frames were not seen.
  void reset() { last_stamp_ = schedule_ = TimePoint{}; }

 private:
  // The frame's place on the schedule. A frame earlier than that moves the schedule to it
  // (the first frames' latency was more than the least, or the robot's clock runs fast); a
  // late one moves it by 1/32 of its lateness, so that the schedule follows a robot clock
  // that runs slow and one late frame does not move it far.
  void follow_schedule(TimePoint stamp, std::int64_t frames) {
    const TimePoint on_schedule = schedule_ + frames * stream_frame_period;
    schedule_ = stamp <= on_schedule ? stamp : on_schedule + (stamp - on_schedule) / 32;
  }

  TimePoint last_stamp_{};
  TimePoint schedule_{};  // the last frame's place on the robot's 15 ms schedule
};

}  // namespace behave
