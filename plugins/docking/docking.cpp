// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Docking, the highest-priority behaviour. Two strategies, chosen by the `strategy` param:
//   "lineup" (the default, lineup.hpp): find the emitter's bearing, move onto the dock's
//            centre line, drive in along it; written because the table below cannot reach
//            the measured goals (bench/RESULTS.md has both side by side);
//   "seed"   the original program's decision table, kept as it was specified.
//
// The `seed` strategy, as the original program specified it: inactive until the
// dock's IR is seen; samples the left and right IR characters `samples` times, fusing each
// character's beams into the sample; then takes the first row of the decision table whose
// condition holds (* = needs no sample, checked every tick):
//   1 terminate*        charging in any state
//   2 drive backwards*  a bump; or close to the dock with the wrong rotation
//   3 drive forward     red and green on the fused sample; or correct rotation and close*;
//                       or nothing determined and the previous action was forward
//   4 rotate clockwise  only green, seen on the right
//   5 rotate ccw        only red, seen on the left
//   6 repeat previous   dock seen, its centre already lost, nothing determined
//   7 random rotate     dock seen, centre just lost, nothing determined, previous was await
//   8 reverse previous  dock seen, centre just lost, nothing determined
//   9 await             the dock's IR was lost, or nothing else holds: no opinion, so the
//                       lower behaviours keep moving the robot until an action can be derived
// Terms, from the receivers' geometry (facing the dock, green is on the robot's left and red
// on its right; create2-oi.md §6):
//   close            = the force field is seen by any receiver;
//   correct rotation = the left receiver sees green and the right one red (facing the dock);
//   wrong rotation   = the left receiver sees only red, or the right one only green;
//   centre lost      = the omni receiver's fused sample lacks red+green (the centre strip);
//                      "just lost" = it had them in the previous sample, "already lost" =
//                      not in that one either. (With the left/right fusion instead, row 7
//                      could never be reached: a centre there always means forward first.)
#include <optional>
#include <string>

#include "behave/param_binder.hpp"
#include "behave/plugin.hpp"
#include "lineup.hpp"

namespace {

using behave::Context;
using behave::DockBeams;
using behave::DriveCommand;
using behave::Proposal;

enum class Action { none, terminate, back, forward, rotate_cw, rotate_ccw, await };

constexpr const char* label(Action a) {
  switch (a) {
    case Action::terminate:
      return "charging";
    case Action::back:
      return "drive_back";
    case Action::forward:
      return "drive_forward";
    case Action::rotate_cw:
      return "rotate_cw";
    case Action::rotate_ccw:
      return "rotate_ccw";
    case Action::await:
      return "await";
    case Action::none:
      break;
  }
  return "none";
}

constexpr Action reverse(Action a) {
  switch (a) {
    case Action::forward:
      return Action::back;
    case Action::back:
      return Action::forward;
    case Action::rotate_cw:
      return Action::rotate_ccw;
    case Action::rotate_ccw:
      return Action::rotate_cw;
    default:
      return a;
  }
}

struct Settings {
  int samples = 3;                   // samples: IR characters fused per decision
  double forward_mm_s = 120.0;       // forward_mm_s
  double close_forward_mm_s = 60.0;  // close_forward_mm_s: inside the force field
  double back_mm_s = 100.0;          // back_mm_s
  double rotate_mm_s = 40.0;         // rotate_mm_s: each wheel while rotating
};

class Docking : public behave::Behaviour {
 public:
  // Each strategy reads only its own params, so one meant for the other is reported unused.
  behave::Status configure(const behave::Params& p) override {
    std::string strategy = "lineup";
    int samples = s_.samples;
    behave::ParamBinder bind(p);
    bind.choice("strategy", strategy, {"lineup", "seed"}).integer("samples", samples, 1, 100);
    if (const auto status = bind.status(); !status) return status;
    lineup_ = strategy == "lineup";
    return lineup_ ? configure_lineup(p, samples) : configure_seed(p, samples);
  }
  void on_deactivate() override { reset(); }

  std::optional<Proposal> step(const Context& ctx) override {
    if (lineup_) return lineup_strategy_.step(ctx);
    const auto& f = ctx.frame;
    const DockBeams left = f.ir_left.dock(), right = f.ir_right.dock(), omni = f.ir_omni.dock();
    const bool close = left.force_field || right.force_field || omni.force_field;
    const bool seen = left.any() || right.any() || omni.any();
    if (f.is_charging()) return act(Action::terminate, close);  // 1
    const bool wrong_rotation =
        (left.red_buoy && !left.green_buoy) || (right.green_buoy && !right.red_buoy);
    // 2, and a cliff, which the original never read: back away rather than repeat the move.
    if (f.any_bump() || f.any_cliff() || (close && wrong_rotation)) return act(Action::back, close);
    if (close && left.green_buoy && right.red_buoy) return act(Action::forward, close);  // 3b
    sample_left_ = behave::fuse(sample_left_, left);
    sample_right_ = behave::fuse(sample_right_, right);
    sample_omni_ = behave::fuse(sample_omni_, omni);
    sample_seen_ = sample_seen_ || seen;
    if (++sampled_ >= s_.samples) decide(ctx);
    // 9: awaiting is no opinion, so lower behaviours keep the robot moving meanwhile.
    if (current_ == Action::none || current_ == Action::await) return std::nullopt;
    return act(current_, close);
  }

 private:
  void reset() {
    lineup_strategy_.reset();
    sample_left_ = sample_right_ = sample_omni_ = {};
    sample_seen_ = false;
    sampled_ = 0;
    centre_last_sample_ = false;
    current_ = previous_ = Action::none;
  }

  behave::Status configure_seed(const behave::Params& p, int samples) {
    s_.samples = samples;
    behave::ParamBinder bind(p);
    bind.number("forward_mm_s", s_.forward_mm_s, speed)
        .number("close_forward_mm_s", s_.close_forward_mm_s, speed)
        .number("back_mm_s", s_.back_mm_s, speed)
        .number("rotate_mm_s", s_.rotate_mm_s, speed);
    return bind.status();
  }

  behave::Status configure_lineup(const behave::Params& p, int samples) {
    behave::plugins::LineupSettings l;
    l.samples = samples;
    const behave::Bounds distance{.above = 0, .max = 10000};
    behave::ParamBinder bind(p);
    bind.number("forward_mm_s", l.forward_mm_s, speed)
        .number("close_forward_mm_s", l.close_forward_mm_s, speed)
        .number("back_mm_s", l.back_mm_s, speed)
        .number("rotate_mm_s", l.rotate_mm_s, speed)
        .number("sweep_mm_s", l.sweep_mm_s, speed)
        .number("cross_mm_s", l.cross_mm_s, speed)
        .number("back_off_mm", l.back_off_mm, distance)
        .number("detour_mm", l.detour_mm, {.min = 0, .max = 10000})
        .number("detour_deg", l.detour_deg, {.min = 0, .max = 120})
        .number("detour_pass_mm", l.detour_pass_mm, {.min = 0, .max = 10000})
        .number("orbit_mm", l.orbit_mm, distance)
        .number("orbit_radius_mm", l.orbit_radius_mm, distance)
        .number("max_cross_mm", l.max_cross_mm, distance)
        .number("close_in_mm", l.close_in_mm, distance)
        .number("side_yaw_deg", l.side_yaw_deg, {.min = 0, .max = 90})
        .number("omni_forward_mm", l.omni_forward_mm, {.min = 0, .max = 300})
        .number("cross_angle_deg", l.cross_angle_deg, {.min = 30, .max = 90})
        .number("lean_deg", l.lean_deg, {.min = 0, .max = 45})
        .number("heading_gain", l.heading_gain, {.above = 0, .max = 100})
        .number("lost_after_s", l.lost_after_s, {.above = 0, .max = 600})
        .number("rest_s", l.rest_s, {.min = 0, .max = 3600})
        .integer("max_sweeps", l.max_sweeps, 1, 100)
        .number("retreat_mm", l.retreat_mm, {.min = 0, .max = 5000})
        .integer("max_retreats", l.max_retreats, 0, 100)
        .integer("max_detours", l.max_detours, 0, 100);
    if (const auto status = bind.status(); !status) return status;
    lineup_strategy_ = behave::plugins::Lineup(l);
    return {};
  }

  static constexpr behave::Bounds speed{.above = 0, .max = 500};  // mm/s, each wheel

  // The sampled rows, once `samples` characters are fused.
  void decide(const Context& ctx) {
    const DockBeams fused = behave::fuse(sample_left_, sample_right_);
    const bool centre = sample_omni_.red_buoy && sample_omni_.green_buoy;
    const bool just_lost = !centre && centre_last_sample_;
    Action next = Action::none;
    if (fused.red_buoy && fused.green_buoy) {
      next = Action::forward;  // 3a
    } else if (sample_right_.green_buoy && !fused.red_buoy) {
      next = Action::rotate_cw;  // 4
    } else if (sample_left_.red_buoy && !fused.green_buoy) {
      next = Action::rotate_ccw;  // 5
    } else if (previous_ == Action::forward) {
      next = Action::forward;  // 3c
    } else if (sample_seen_ && !centre && !just_lost) {
      next = previous_ == Action::none ? Action::await : previous_;  // 6
    } else if (sample_seen_ && previous_ == Action::await) {
      next = std::uniform_int_distribution<int>(0, 1)(ctx.rng) ? Action::rotate_cw
                                                               : Action::rotate_ccw;  // 7
    } else if (sample_seen_ && just_lost) {
      next = reverse(previous_);  // 8
    } else {
      next = Action::await;  // 9
    }
    centre_last_sample_ = centre;
    current_ = next;
    if (next == Action::await) previous_ = Action::await;
    sample_left_ = sample_right_ = sample_omni_ = {};
    sample_seen_ = false;
    sampled_ = 0;
  }

  std::optional<Proposal> act(Action a, bool close) {
    if (a != Action::terminate) previous_ = a;
    DriveCommand d;
    switch (a) {
      case Action::back:
        d = DriveCommand::straight(-s_.back_mm_s);
        break;
      case Action::forward:
        d = DriveCommand::straight(close ? s_.close_forward_mm_s : s_.forward_mm_s);
        break;
      case Action::rotate_cw:
        d = DriveCommand::spin(-s_.rotate_mm_s);
        break;
      case Action::rotate_ccw:
        d = DriveCommand::spin(s_.rotate_mm_s);
        break;
      default:
        d = DriveCommand::stop();
        break;
    }
    return Proposal{d, label(a)};
  }

  Settings s_;
  bool lineup_ = true;
  behave::plugins::Lineup lineup_strategy_;
  DockBeams sample_left_, sample_right_, sample_omni_;
  bool sample_seen_ = false;
  int sampled_ = 0;
  bool centre_last_sample_ = false;
  Action current_ = Action::none;
  Action previous_ = Action::none;
};

}  // namespace

BEHAVE_PLUGIN(Docking, "docking",
              "dock on the IR buoys until charging: lineup (default) or the original table (seed)")
