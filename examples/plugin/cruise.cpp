// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// cruise: drive straight ahead at a set speed, slowing down as the light bumps see something
// in front. Put it last in the config: anything above it (docking, obstacle avoidance) wins.
#include <algorithm>

#include <behave/plugin.hpp>

namespace {

class Cruise : public behave::Behaviour {
 public:
  behave::Status configure(const behave::Params& params) override {
    // Each key bound once to its field, with its bounds; NaN and out-of-range values are
    // refused with the key's name.
    behave::ParamBinder bind(params);
    bind.number("speed_mm_s", speed_mm_s_, {.above = 0, .max = 500});
    return bind.status();
  }

  std::optional<behave::Proposal> step(const behave::Context& context) override {
    const auto& frame = context.frame;
    // The centre light bumps read about 0 in open space and rise towards 4095 near a wall.
    const double nearest =
        std::max(frame.light_bump_centre_left_signal, frame.light_bump_centre_right_signal);
    const double slowdown = std::clamp(1.0 - nearest / 2000.0, 0.25, 1.0);
    return behave::Proposal{behave::DriveCommand::straight(speed_mm_s_ * slowdown), "cruise"};
  }

 private:
  double speed_mm_s_ = 150.0;
};

}  // namespace

BEHAVE_PLUGIN(Cruise, "cruise", "drive straight ahead, slowing near walls")
