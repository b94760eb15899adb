// The control thread, really threaded: what it hands over is counted when nobody takes it.
#include "behave/io/control_loop.hpp"

#include <gtest/gtest.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <chrono>

namespace behave::io {
namespace {

using namespace std::chrono_literals;

std::chrono::nanoseconds steady_now() {
  return Clock::now().time_since_epoch();
}

// Waits (bounded) for a status snapshot that satisfies `done`.
template <class Done>
bool wait_for_status(LoopChannels& channels, StatusSnapshot& status, Done done) {
  const auto deadline = Clock::now() + 20s;
  while (Clock::now() < deadline) {
    if (channels.status.take(status) && done(status)) return true;
    std::uint64_t wakes = 0;
    [[maybe_unused]] const auto n = ::read(channels.wake_io_fd, &wakes, sizeof wakes);
  }
  return false;
}

TEST(ControlLoop, AFullOutputQueueIsCountedNotSilentlyDropped) {
  core::Controller controller({}, {}, steady_now);
  LoopChannels channels;
  channels.wake_io_fd = ::eventfd(0, EFD_CLOEXEC);
  ControlLoop loop(controller, 1ms, channels);
  EXPECT_TRUE(loop.start(0, false).empty());
  // Nobody pops the outputs: after 64 ticks the queue is full and each further tick counts.
  StatusSnapshot status;
  EXPECT_TRUE(wait_for_status(
      channels, status, [](const StatusSnapshot& s) { return s.stats.outputs_dropped >= 10; }))
      << "ticks " << status.stats.ticks;
  EXPECT_GE(status.stats.ticks, 64U + status.stats.outputs_dropped);
  loop.stop();
  ::close(channels.wake_io_fd);
}

TEST(ControlLoop, RequestsAreAnsweredInTheOutputOfTheTickThatTookThem) {
  core::Controller controller({}, {}, steady_now);
  LoopChannels channels;
  channels.wake_io_fd = ::eventfd(0, EFD_CLOEXEC);
  ControlLoop loop(controller, 1ms, channels);
  EXPECT_TRUE(loop.start(0, false).empty());
  core::ControlRequest idle;
  idle.mode = core::ModeRequest::idle;
  idle.ticket = 42;
  ASSERT_TRUE(channels.requests.push(idle));
  core::ControlOutput out;
  bool answered = false;
  const auto deadline = Clock::now() + 20s;
  while (!answered && Clock::now() < deadline) {
    while (channels.outputs.pop(out)) {
      for (const auto& reply : out.replies) {
        answered = reply.ticket == 42;
        EXPECT_EQ(reply.mode, core::DaemonMode::idle);
      }
    }
    std::uint64_t wakes = 0;
    [[maybe_unused]] const auto n = ::read(channels.wake_io_fd, &wakes, sizeof wakes);
  }
  EXPECT_TRUE(answered);
  loop.stop();
  ::close(channels.wake_io_fd);
}

}  // namespace
}  // namespace behave::io
