#pragma once
// Phase alignment of the control loop to frame arrival: the next deadline moves (by at most
// `max_step`, half the error at a time) towards "a frame's arrival + align_after", so the
// loop decides on a fresh frame. The period is kept; only the phase moves.
#include <algorithm>
#include <chrono>

#include "behave/sensor_frame.hpp"

namespace behave::core {

constexpr TimePoint align_deadline(
    TimePoint deadline, TimePoint frame_stamp, std::chrono::nanoseconds period,
    std::chrono::nanoseconds align_after,
    std::chrono::nanoseconds max_step = std::chrono::milliseconds(1)) {
  if (align_after.count() <= 0 || period.count() <= 0) return deadline;
  auto phase = (deadline - frame_stamp) % period;  // where the deadline falls after a frame
  if (phase.count() < 0) phase += period;
  auto error = align_after - phase;
  if (error > period / 2) error -= period;
  if (error < -period / 2) error += period;
  return deadline + std::clamp<std::chrono::nanoseconds>(error / 2, -max_step, max_step);
}

}  // namespace behave::core
