// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The lineup docking strategy's phases (lineup.hpp says what each does).
#include "lineup.hpp"

#include <algorithm>

namespace behave::plugins {

// Tuning the strategy's geometry needs no param for; each says why it is this value.
namespace lineup_tuning {
constexpr double facing_tolerance_deg = 2.0;   // a turn to a heading is done within this
constexpr double slow_turn_within_deg = 20.0;  // turns slow down this close to the target
constexpr double min_turn_share = 0.25;        // ... to this share of rotate_mm_s, not stalling
constexpr double max_hold_omega_rad_s = 0.6;   // steering while driving: gentle, no spin
constexpr double one_sided_arc = 0.5;          // mean resultant length of an omni arc narrow
                                               // enough to be a bearing (< 120° wide)
constexpr int strip_lost_ticks = 3;            // a dropped character is one tick: 3 is past it
constexpr double back_to_near_parts = 3.0;     // back at most max_cross_mm / this
constexpr double recentre_done_mm = 5.0;       // close enough to the strip's middle
constexpr double recentre_gain = 2.0;          // mm/s per mm still to go
constexpr double orbit_wide = 1.5;             // radius share while the omni sees the field
constexpr double orbit_tight = 0.6;            // ... and while it does not
constexpr double beam_margin_mm = 50.0;        // past the omni's lead, to be in the beam
constexpr double wall_beside_signal = 100.0;   // a side light bump over this: a wall there
}  // namespace lineup_tuning

std::optional<Proposal> Lineup::step(const Context& ctx) {
  return reversal_guard_.apply(decide(ctx), ctx.frame);
}

std::optional<Proposal> Lineup::decide(const Context& ctx) {
  const auto& f = ctx.frame;
  odometry_.update(f);
  if (f.is_charging()) {
    phase_ = Phase::idle;
    return Proposal{DriveCommand::stop(), "charging"};
  }
  omni_ = f.ir_omni.dock();
  left_ = f.ir_left.dock();
  right_ = f.ir_right.dock();
  const bool seen = omni_.any() || left_.any() || right_.any();
  if (seen) last_seen_ = ctx.now;
  field_seen_ = field_seen_ || near_dock();
  wall_left_ = std::max(f.light_bump_left_signal, f.light_bump_front_left_signal) >
               lineup_tuning::wall_beside_signal;
  wall_right_ = std::max(f.light_bump_right_signal, f.light_bump_front_right_signal) >
                lineup_tuning::wall_beside_signal;
  if (phase_ == Phase::rest) {
    if (ctx.now < rest_until_) return std::nullopt;
    phase_ = Phase::idle;
  }
  if (phase_ == Phase::idle) {
    if (!seen) return std::nullopt;
    sweeps_ = 0;
    closed_in_ = false;
    recentred_ = false;
    bumps_on_the_way_ = 0;
    detours_ = 0;
    crossing_blocked_ = false;
    retreats_ = 0;
    field_seen_ = false;
    start_sweep();
  } else if (driving() && ctx.now - last_seen_ > seconds(s_.lost_after_s)) {
    if (phase_ != Phase::cross || closed_in_) {
      phase_ = Phase::idle;
      return std::nullopt;
    }
    // Lost while crossing: the robot was at the beams' range, where turning away loses
    // them. Face the dock again and close in along the beam, then start over from there.
    closed_in_ = true;
    last_seen_ = ctx.now;
    phase_ = Phase::turn_back;
  }
  if (phase_ == Phase::sweep && sweeps_ > s_.max_sweeps) return out_of_sweeps(ctx);
  // A cliff is met like a bump (docking is the highest priority: nothing else would back
  // it off a stair edge): back off, then plan again from a sweep.
  if ((f.any_bump() || f.any_cliff()) && phase_ != Phase::back_off) on_bump(f);
  return act(ctx);
}

std::optional<Proposal> Lineup::rest(const Context& ctx) {
  phase_ = Phase::rest;
  rest_until_ = ctx.now + seconds(s_.rest_s);
  return std::nullopt;
}

std::optional<Proposal> Lineup::out_of_sweeps(const Context& ctx) {
  if (!field_seen_ || retreats_ >= s_.max_retreats) return rest(ctx);
  ++retreats_;
  sweeps_ = 0;
  field_seen_ = false;
  // Facing away from the dock: the bearing the last sweep found, turned round.
  bearing_ = heading() + wrap_rad(bearing_ + std::numbers::pi - heading());
  phase_ = Phase::retreat_turn;
  return turn_then(bearing_, Phase::retreat, "retreat_from_dock");
}

std::optional<Proposal> Lineup::retreat() {
  if (travelled() - phase_from_mm_ >= s_.retreat_mm) return sweep_again("retreat_from_dock");
  return hold_heading(bearing_, s_.cross_mm_s, "retreat_from_dock");
}

Proposal Lineup::sweep_again(Label action, double dir) {
  start_sweep(dir);
  return Proposal{DriveCommand::stop(), action};
}

void Lineup::start_sweep(double dir) {
  // One side receiver seeing the dock: towards it, the sweep ends on the two arcs' inner
  // edges (inner_edges_bearing) within a quarter of a turn; the other way round, a whole.
  if (left_.any() != right_.any()) dir = left_.any() ? 1.0 : -1.0;
  ++sweeps_;
  phase_ = Phase::sweep;
  sweep_.start(heading(), dir);
}

void Lineup::on_bump(const SensorFrame& f) {
  if (phase_ == Phase::orbit) orbit_dir_ = -orbit_dir_;  // the wall: go round the other way
  // Met on the way in, outside the force field, an obstacle is not the dock: go round it.
  // A stair edge or a dark carpet met on the way is gone round the same way, away from the
  // side that saw it: otherwise the next sweep finds the same bearing and the robot meets
  // the same edge again (27 times in one stairs-landing trial). Inside the field a bump
  // most likely is the dock, and a cliff there leaves no room to go round.
  const bool on_the_way = phase_ == Phase::approach || phase_ == Phase::close_in ||
                          phase_ == Phase::cross || phase_ == Phase::detour ||
                          phase_ == Phase::detour_pass;
  // The first crossing blocked in an attempt (a rug or furniture between the robot and the
  // line) is tried again nearer the dock, where the way across is shorter: going round on
  // the crossing heading leads on across what blocked it (a dining table's legs, session 20).
  after_back_off_ = AfterBackOff::sweep;
  if (phase_ == Phase::cross && !near_dock() && !crossing_blocked_) {
    crossing_blocked_ = true;
    after_back_off_ = AfterBackOff::close_in;
  } else if (on_the_way && !near_dock()) {
    after_back_off_ = ++detours_ > s_.max_detours ? AfterBackOff::rest : AfterBackOff::detour;
    // Only bumps back off further each time: the robot has no cliff sensor behind it, and
    // backing the way it came is known floor only as far as it came.
    if (f.any_bump()) ++bumps_on_the_way_;
    const bool left = f.any_bump() ? f.bump_left : f.cliff_left || f.cliff_front_left;
    const bool right = f.any_bump() ? f.bump_right : f.cliff_right || f.cliff_front_right;
    if (left != right) {
      detour_dir_ = left ? -1.0 : 1.0;  // met on the left: turn right (clockwise)
    } else {
      detour_dir_ = -detour_dir_;
    }
    detour_from_heading_ = heading();
    detour_heading_ = heading() + detour_dir_ * radians(s_.detour_deg);
  }
  phase_ = Phase::back_off;
  phase_from_mm_ = travelled();
}

std::optional<Proposal> Lineup::act(const Context& ctx) {
  switch (phase_) {
    case Phase::sweep:
      return sweep(ctx);
    case Phase::face:
      return turn_then(bearing_, Phase::sample, "face_dock");
    case Phase::sample:
      return sample();
    case Phase::turn_to_cross:
      return turn_then(crossing_.heading, crossing_.to_line ? Phase::cross : Phase::orbit,
                       "turn_to_line");
    case Phase::turn_back:
      return turn_then(approach_heading_, Phase::close_in, "close_in");
    case Phase::close_in:
      return close_in();
    case Phase::back_to_near:
      return back_to_near_side();
    case Phase::cross:
      return cross();
    case Phase::recentre:
      return recentre();
    case Phase::approach:
      return approach();
    case Phase::orbit:
      return orbit();
    case Phase::back_off:
      return back_off(ctx);
    case Phase::detour_turn:
      return turn_then(detour_heading_, Phase::detour, "detour");
    case Phase::detour:
      return detour();
    case Phase::detour_turn_back:
      return turn_then(detour_from_heading_, Phase::detour_pass, "detour");
    case Phase::detour_pass:
      return detour_pass();
    case Phase::retreat_turn:
      return turn_then(bearing_, Phase::retreat, "retreat_from_dock");
    case Phase::retreat:
      return retreat();
    case Phase::idle:
    case Phase::rest:
      break;
  }
  return std::nullopt;
}

std::optional<double> Lineup::dock_bearing(const SweepArcs& arcs) const {
  if (!arcs.left() && !arcs.right()) {
    // Out of the side receivers' range (they may reach less far than the omni). The omni
    // leads the centre, so at the edge of its own range it sees the dock only while the
    // robot faces it: a one-sided omni arc is a bearing to close in along.
    if (arcs.omni_ticks == 0 ||
        std::hypot(arcs.omni_x, arcs.omni_y) < lineup_tuning::one_sided_arc * arcs.omni_ticks)
      return std::nullopt;
    return std::atan2(arcs.omni_y, arcs.omni_x);
  }
  // Each arc's middle is side_yaw off the emitter; with both, their mean cancels the yaw.
  const double left_mid = std::atan2(arcs.left_y, arcs.left_x) + radians(s_.side_yaw_deg);
  const double right_mid = std::atan2(arcs.right_y, arcs.right_x) - radians(s_.side_yaw_deg);
  if (!arcs.left()) return right_mid;
  if (!arcs.right()) return left_mid;
  return std::atan2(std::sin(left_mid) + std::sin(right_mid),
                    std::cos(left_mid) + std::cos(right_mid));
}

std::optional<Proposal> Lineup::sweep(const Context& ctx) {
  const double h = heading();
  sweep_.add(h, {.left = left_.any(),
                 .right = right_.any(),
                 .omni = omni_.any(),
                 .omni_buoy = omni_.red_buoy || omni_.green_buoy});
  const Proposal spin{DriveCommand::spin(sweep_.dir() * s_.sweep_mm_s), "sweep_for_dock"};
  std::optional<double> inner;  // the bearing from the arcs' inner edges, before one turn
  if (!sweep_.turned_once(h)) {
    inner = sweep_.inner_edges_bearing();
    if (!inner && !sweep_.side_arcs_whole()) return spin;
  } else {
    if (!sweep_.decided()) sweep_.decide(h, dock_bearing(sweep_.arcs()));
    if (sweep_.waiting(h)) return spin;
  }
  const auto arcs = sweep_.arcs();
  const auto bearing = inner ? inner : dock_bearing(arcs);
  if (!bearing) return rest(ctx);
  bearing_ = h + sweep_.encoder_turn_to(h, *bearing);
  if (!arcs.left() && !arcs.right()) {
    approach_heading_ = bearing_;
    if (!arcs.omni_buoy) {
      // The force field alone: beside the dock (along its wall, say), not in front of it
      // at the beams' range, and closing in would run into the wall or the dock's side.
      // Face it and sample: the field alone starts an orbit round into the beams.
      phase_ = Phase::face;
      return turn_then(bearing_, Phase::sample, "face_dock");
    }
    phase_ = Phase::turn_back;  // face it, then close in
    return turn_then(bearing_, Phase::close_in, "close_in");
  }
  phase_ = Phase::face;
  return turn_then(bearing_, Phase::sample, "face_dock");
}

std::optional<Proposal> Lineup::turn_then(double target, Phase next, Label action) {
  const double error = wrap_rad(target - heading());
  if (std::abs(error) < radians(lineup_tuning::facing_tolerance_deg)) {
    phase_ = next;
    samples_ = 0;
    colour_ = {};
    phase_from_mm_ = travelled();
    return Proposal{DriveCommand::stop(), action};
  }
  const double speed = std::clamp(std::abs(error) / radians(lineup_tuning::slow_turn_within_deg),
                                  lineup_tuning::min_turn_share, 1.0) *
                       s_.rotate_mm_s;
  return Proposal{DriveCommand::spin(error > 0 ? speed : -speed), action};
}

std::optional<Proposal> Lineup::sample() {
  colour_ = fuse(colour_, omni_);
  if (++samples_ < s_.samples) return Proposal{DriveCommand::stop(), "sample_dock"};
  approach_heading_ = heading();
  if (!colour_.any()) {
    // Facing the dock and seeing nothing: at the edge of the beams' range. Close in along
    // the bearing the sweep found, then look again.
    phase_ = Phase::close_in;
    phase_from_mm_ = travelled();
    return close_in();
  }
  if (colour_.red_buoy && colour_.green_buoy) {
    sweeps_ = 0;
    phase_ = Phase::approach;
    return approach();
  }
  if ((colour_.red_buoy || colour_.green_buoy) && recentred_) {
    // Crossed once already: what is left is the error in the omni receiver's lead, tens of
    // millimetres. Crossing again would overshoot by the same error the other way; lean in.
    phase_ = Phase::approach;
    return approach();
  }
  if (colour_.red_buoy || colour_.green_buoy) {
    // Facing the dock, only red means the robot is right of the line: cross to the left.
    crossing_.dir = colour_.red_buoy ? 1.0 : -1.0;
    crossing_.to_line = true;
    crossing_.checked = false;
    crossing_.in_strip = false;
    crossing_.off_strip_ticks = 0;
  } else {
    // Round the dock, starting away from a wall beside the robot (the dock's own wall, met
    // coming along it), not into it.
    if (wall_left_ != wall_right_) orbit_dir_ = wall_left_ ? -1.0 : 1.0;
    crossing_.dir = orbit_dir_;
    crossing_.to_line = false;
    orbit_until_mm_ = -1.0;
  }
  // Across the line, but not square to the emitter: an omni receiver that sees less than
  // all round (create2-oi.md §5) would lose the dock behind it. An orbit starts square.
  const double off_deg = crossing_.to_line ? s_.cross_angle_deg : 90.0;
  crossing_.heading = heading() + crossing_.dir * radians(off_deg);
  phase_ = Phase::turn_to_cross;
  return turn_then(crossing_.heading, crossing_.to_line ? Phase::cross : Phase::orbit,
                   "turn_to_line");
}

std::optional<Proposal> Lineup::close_in() {
  if (travelled() - phase_from_mm_ > s_.close_in_mm) {
    return sweep_again("close_in");
  }
  // A close-in after a blocked crossing can start just outside the force field: slow in it,
  // as the approach does, in case the dock's body is what it meets.
  return hold_heading(approach_heading_, inward_mm_s(), "close_in");
}

std::optional<Proposal> Lineup::back_to_near_side() {
  const bool near_only =
      crossing_.dir > 0 ? omni_.red_buoy && !omni_.green_buoy : omni_.green_buoy && !omni_.red_buoy;
  if (near_only) {
    phase_ = Phase::cross;
    crossing_.checked = true;
    phase_from_mm_ = travelled();
    return cross();
  }
  if (phase_from_mm_ - travelled() > s_.max_cross_mm / lineup_tuning::back_to_near_parts) {
    return sweep_towards_dock("cross_to_line");
  }
  return hold_heading(crossing_.heading, -s_.back_mm_s, "cross_to_line");
}

std::optional<Proposal> Lineup::cross() {
  const bool centre = omni_.red_buoy && omni_.green_buoy;
  const bool far_side =
      crossing_.dir > 0 ? omni_.green_buoy && !omni_.red_buoy : omni_.red_buoy && !omni_.green_buoy;
  if (!crossing_.checked) {
    crossing_.checked = true;
    if (centre || far_side) {
      phase_ = Phase::back_to_near;
      phase_from_mm_ = travelled();
      return back_to_near_side();
    }
  }
  if (centre) {
    if (!crossing_.in_strip) crossing_.strip_entered_mm = travelled();
    crossing_.in_strip = true;
    crossing_.strip_last_mm = travelled();
    crossing_.off_strip_ticks = 0;
  } else if (crossing_.in_strip) {
    ++crossing_.off_strip_ticks;
  }
  // Past the strip (the far colour, or a few ticks without both: a dropped character is
  // one tick): back up to its middle, or to here if it was never seen.
  if (far_side || crossing_.off_strip_ticks >= lineup_tuning::strip_lost_ticks) {
    // The omni receiver saw the strip; the robot's centre is omni_forward_mm behind it.
    crossing_.recentre_to_mm =
        (crossing_.in_strip ? (crossing_.strip_entered_mm + crossing_.strip_last_mm) / 2.0
                            : travelled()) +
        s_.omni_forward_mm;
    phase_ = Phase::recentre;
    return recentre();
  }
  if (travelled() - phase_from_mm_ > s_.max_cross_mm) {
    return sweep_towards_dock("cross_to_line");
  }
  return hold_heading(crossing_.heading, s_.cross_mm_s, "cross_to_line");
}

std::optional<Proposal> Lineup::recentre() {
  const double to_go_mm = crossing_.recentre_to_mm - travelled();
  if (std::abs(to_go_mm) < lineup_tuning::recentre_done_mm) {
    recentred_ = true;
    sweeps_ = 0;  // on the line: the sweeps so far were not wasted
    return sweep_towards_dock("centre_on_line");
  }
  const double v =
      std::clamp(to_go_mm * lineup_tuning::recentre_gain, -s_.back_mm_s, s_.cross_mm_s);
  return hold_heading(crossing_.heading, v, "centre_on_line");
}

std::optional<Proposal> Lineup::approach() {
  double lean = 0.0;
  if (omni_.red_buoy && !omni_.green_buoy) lean = radians(s_.lean_deg);  // right of the line
  if (omni_.green_buoy && !omni_.red_buoy) lean = -radians(s_.lean_deg);
  return hold_heading(approach_heading_ + lean, inward_mm_s(),
                      lean == 0.0 ? "approach_on_line" : "approach_to_line");
}

std::optional<Proposal> Lineup::orbit() {
  // The omni receiver leads the robot's centre by omni_forward_mm: on the first colour,
  // carry on that far (and a little) so the whole robot is in the beam before sweeping.
  if ((omni_.red_buoy || omni_.green_buoy) && orbit_until_mm_ < 0)
    orbit_until_mm_ = travelled() + s_.omni_forward_mm + lineup_tuning::beam_margin_mm;
  const bool in_beam = orbit_until_mm_ >= 0 && travelled() >= orbit_until_mm_;
  if (in_beam || travelled() - phase_from_mm_ > s_.orbit_mm) {
    // in a beam at last (or far enough round): find the line from here
    return sweep_towards_dock("orbit_dock");
  }
  const double radius_mm = s_.orbit_radius_mm * (omni_.force_field ? lineup_tuning::orbit_wide
                                                                   : lineup_tuning::orbit_tight);
  const double omega = -crossing_.dir * s_.cross_mm_s / radius_mm;  // curving back round
  const double half = omega * create2::wheelbase_mm / 2.0;
  return Proposal{DriveCommand{s_.cross_mm_s - half, s_.cross_mm_s + half}, "orbit_dock"};
}

std::optional<Proposal> Lineup::back_off(const Context& ctx) {
  // Bumped again on the way in: the robot may be under a chair or in a pocket it drove
  // into along this bearing. Each bump backs it further out the way it came.
  const bool detour =
      after_back_off_ == AfterBackOff::detour || after_back_off_ == AfterBackOff::rest;
  const double back_mm = s_.back_off_mm * (detour ? std::clamp(bumps_on_the_way_, 1, 4) : 1);
  if (phase_from_mm_ - travelled() >= back_mm) {
    switch (after_back_off_) {
      case AfterBackOff::sweep:
        return sweep_again("drive_back");
      case AfterBackOff::close_in:
        phase_ = Phase::turn_back;
        return turn_then(approach_heading_, Phase::close_in, "close_in");
      case AfterBackOff::detour:
        phase_ = Phase::detour_turn;
        return turn_then(detour_heading_, Phase::detour, "detour");
      case AfterBackOff::rest:
        return rest(ctx);
    }
  }
  return Proposal{DriveCommand::straight(-s_.back_mm_s), "drive_back"};
}

// Aside, then on past the obstacle on the old heading (a leg of a rectangle round it), so
// that the next sweep starts beside it and nearer the dock, not behind it on the same line.
std::optional<Proposal> Lineup::detour() {
  if (travelled() - phase_from_mm_ >= s_.detour_mm) {
    if (s_.detour_pass_mm <= 0) return sweep_again("detour");
    phase_ = Phase::detour_turn_back;
    return turn_then(detour_from_heading_, Phase::detour_pass, "detour");
  }
  return hold_heading(detour_heading_, s_.forward_mm_s, "detour");
}

std::optional<Proposal> Lineup::detour_pass() {
  if (travelled() - phase_from_mm_ >= s_.detour_pass_mm) return sweep_again("detour");
  return hold_heading(detour_from_heading_, s_.forward_mm_s, "detour");
}

Proposal Lineup::hold_heading(double target, double v, Label action) const {
  const double omega =
      std::clamp(s_.heading_gain * wrap_rad(target - heading()),
                 -lineup_tuning::max_hold_omega_rad_s, lineup_tuning::max_hold_omega_rad_s);
  const double half = omega * create2::wheelbase_mm / 2.0;
  return Proposal{DriveCommand{v - half, v + half}, action};
}

}  // namespace behave::plugins
