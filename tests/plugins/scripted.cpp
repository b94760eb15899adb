// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// A behaviour whose conduct is set by its params, for the host's and the arbiter's tests:
//   fault = "none" | "throw" | "nan" | "too_fast" | "overrun" | "throw_configure" | "refuse"
//   propose = always | on_bump | never; left_mm_s, right_mm_s, action; overrun_us
// Its action says what the host told it: "fresh_start" (on_bump, had not won the last
// tick), "told_preempted" (Context::preempted).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "behave/plugin.hpp"

namespace {

class Scripted : public behave::Behaviour {
 public:
  behave::Status configure(const behave::Params& p) override {
    fault_ = p.text("fault", "none");
    propose_ = p.text("propose", "always");
    drive_ = {p.number("left_mm_s", 100), p.number("right_mm_s", 100)};
    action_ = behave::Label(p.text("action", "scripted"));
    overrun_ = std::chrono::microseconds(p.integer("overrun_us", 5000));
    report_period_ = p.text("report", "none") == "period";
    if (fault_ == "throw_configure") throw std::runtime_error("configure exploded");
    if (fault_ == "refuse") return behave::Error{"refusing: fault = refuse"};
    return {};
  }
  void on_activate() override { ++activations_; }
  void on_deactivate() override { ++deactivations_; }

  std::optional<behave::Proposal> step(const behave::Context& ctx) override {
    if (fault_ == "throw") throw std::runtime_error("step exploded");
    if (fault_ == "overrun") {
      // Really slow: spins past the host's budget (the host times it with its own clock).
      const auto until = std::chrono::steady_clock::now() + overrun_;
      while (std::chrono::steady_clock::now() < until) {
      }
    }
    const bool wants = propose_ == "always" || (propose_ == "on_bump" && ctx.frame.any_bump());
    if (!wants) return std::nullopt;
    behave::Proposal p{drive_, action_};
    if (fault_ == "nan") p.drive.left_mm_s = std::numeric_limits<double>::quiet_NaN();
    if (fault_ == "too_fast") p.drive.right_mm_s = 900;
    // Report what the host told it, so tests can see won_last_tick through the action.
    if (propose_ == "on_bump" && !ctx.won_last_tick) p.action = "fresh_start";
    if (ctx.preempted) p.action = "told_preempted";
    if (report_period_) {
      char text[32];
      std::snprintf(text, sizeof text, "period_%lld_ms",
                    static_cast<long long>(ctx.period / std::chrono::milliseconds(1)));
      p.action = behave::Label(text);
    }
    return p;
  }

 private:
  std::string fault_, propose_;
  behave::DriveCommand drive_;
  behave::Label action_;
  std::chrono::microseconds overrun_{0};
  bool report_period_ = false;  // report = "period": the action names the context's period
  int activations_ = 0, deactivations_ = 0;
};

}  // namespace

BEHAVE_PLUGIN(Scripted, "scripted", "a test behaviour driven by its params")
