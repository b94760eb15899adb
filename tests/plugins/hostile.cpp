// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// A behaviour that drives, then misbehaves the way third-party code can, for the
// supervisor's tests:
//   fault = "loop" (spins in step for ever) | "sleep" (sleeps sleep_ms in every step) |
//           "block" (waits for ever on a value nobody sets) | "exit" | "quick_exit" (status 0,
//           from step) | "abort" | "terminate" | "segfault" | "leak" (keeps leak_bytes more every
//           step) | "exit_in_configure" | "slow_configure" (configure takes configure_ms, then it
//           behaves)
//   after_steps: how many good steps (driving at drive_mm_s) before the fault starts
#include <sys/mman.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <future>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "behave/plugin.hpp"

namespace {

class Hostile : public behave::Behaviour {
 public:
  behave::Status configure(const behave::Params& p) override {
    fault_ = p.text("fault", "loop");
    if (fault_ == "exit_in_configure") std::exit(0);
    after_steps_ = p.integer("after_steps", 20);
    drive_mm_s_ = p.number("drive_mm_s", 200);
    sleep_ = std::chrono::milliseconds(p.integer("sleep_ms", 500));
    leak_bytes_ = static_cast<std::size_t>(p.integer("leak_bytes", 1 << 20));
    const auto configure_for = std::chrono::milliseconds(p.integer("configure_ms", 3000));
    if (fault_ == "slow_configure") {
      std::this_thread::sleep_for(configure_for);
      after_steps_ = std::numeric_limits<std::int64_t>::max();
    }
    return {};
  }
  std::optional<behave::Proposal> step(const behave::Context&) override {
    if (steps_++ >= after_steps_) misbehave();
    return behave::Proposal{behave::DriveCommand::straight(drive_mm_s_), "hostile_drive"};
  }

 private:
  void misbehave() {
    if (fault_ == "exit") std::exit(0);
    if (fault_ == "quick_exit") std::quick_exit(0);
    if (fault_ == "abort") std::abort();
    if (fault_ == "terminate") std::terminate();
    if (fault_ == "segfault") {
      // A real fault, on a page with no access (not a null store, which UBSan would report
      // first).
      void* page = ::mmap(nullptr, 4096, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      *static_cast<volatile int*>(page) = 1;
    }
    if (fault_ == "leak") {
      // Touched, so that it is really memory and not just address space.
      leaked_.push_back(std::make_unique<char[]>(leak_bytes_));
      std::memset(leaked_.back().get(), 1, leak_bytes_);
      return;
    }
    if (fault_ == "sleep") {
      std::this_thread::sleep_for(sleep_);
    } else if (fault_ == "block") {
      // Waits for a value nobody will ever set (a lock held elsewhere, a read that never
      // returns: the same to the daemon).
      static std::promise<void> never;
      never.get_future().wait();
    } else {
      volatile std::uint64_t spin = 0;
      while (true)
        spin = spin + 1;
    }
  }

  std::string fault_;
  std::int64_t after_steps_ = 20, steps_ = 0;
  double drive_mm_s_ = 200;
  std::chrono::milliseconds sleep_{500};
  std::size_t leak_bytes_ = 1 << 20;
  std::vector<std::unique_ptr<char[]>> leaked_;
};

}  // namespace

BEHAVE_PLUGIN(Hostile, "hostile", "drives, then loops, sleeps or blocks in step (tests only)")
