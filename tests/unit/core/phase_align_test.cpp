#include "behave/core/phase_align.hpp"

#include <gtest/gtest.h>

namespace behave::core {
namespace {

using namespace std::chrono_literals;

TEST(PhaseAlign, ConvergesToTickJustAfterEachFrame) {
  // Frames arrive at 15 ms multiples + 4 ms; the loop starts 10 ms out of phase.
  TimePoint deadline(10ms);
  for (int tick = 0; tick < 40; ++tick) {
    const TimePoint last_frame(
        std::chrono::milliseconds(4 + 15 * ((deadline.time_since_epoch() - 4ms) / 15ms)));
    deadline = align_deadline(deadline + 15ms, last_frame, 15ms, 1ms);
  }
  const auto phase = (deadline.time_since_epoch() - 4ms) % 15ms;
  using Ms = std::chrono::duration<double, std::milli>;
  EXPECT_NEAR(Ms(phase).count(), 1.0, 0.05);
}

TEST(PhaseAlign, NeverMovesADeadlineByMoreThanTheMaximumStep) {
  const TimePoint deadline(100ms);
  const auto moved = align_deadline(deadline, TimePoint(92ms), 15ms, 1ms) - deadline;
  EXPECT_LE(std::chrono::abs(moved), 1ms);
}

TEST(PhaseAlign, AlignedAlreadyStaysPut) {
  const TimePoint deadline(101ms);
  EXPECT_EQ(align_deadline(deadline, TimePoint(100ms), 15ms, 1ms), deadline);
}

TEST(PhaseAlign, OffMeansNoChange) {
  const TimePoint deadline(107ms);
  EXPECT_EQ(align_deadline(deadline, TimePoint(100ms), 15ms, 0ms), deadline);
}

}  // namespace
}  // namespace behave::core
