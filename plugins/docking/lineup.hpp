#pragma once
// The `lineup` docking strategy: find the emitter's bearing, move sideways onto the dock's
// centre line, then drive in along it. Written because steering at the dock from wherever
// the robot happens to be (the table, and `homing`) reaches the contacts off-centre and
// bumps the dock's body; the contacts need the robot within ±35 mm and ±20° of the line.
//
//   sweep     spin a full turn, noting at which headings (encoder odometry) each side
//             receiver sees the dock; the emitter lies midway between the two arcs (or
//             side_yaw from the one arc when parallax hides the other receiver)
//   face      turn to that bearing, then sample the omni receiver's colour there:
//             red+green → on the centre strip → approach;
//             only red  → right of the line as the robot faces the dock → cross to the left;
//             only green → cross to the right; force field only → orbit
//   cross     turn 90° and drive until the omni has crossed the centre strip, then reverse
//             to the middle of it and sweep again (from there the dock is straight ahead)
//   approach  drive at the emitter holding the heading, leaning a few degrees towards the
//             strip when the omni sees only one colour
//   orbit     beside the dock, inside the force field but outside the beams: turn 90° off
//             the emitter's bearing and circle it along the field's edge until a colour
//             appears; a bump (the wall) reverses the direction
//   back off  after a bump: reverse, then sweep again
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "../common/encoder_odometry.hpp"
#include "../common/units.hpp"
#include "behave/behaviour.hpp"

namespace behave::plugins {

struct LineupSettings {
  double sweep_mm_s = 120.0;         // sweep_mm_s: each wheel during the bearing sweep
  double rotate_mm_s = 100.0;        // rotate_mm_s: each wheel turning to a heading
  double cross_mm_s = 120.0;         // cross_mm_s: driving onto the centre line
  double forward_mm_s = 120.0;       // forward_mm_s: the approach
  double close_forward_mm_s = 60.0;  // close_forward_mm_s: inside the force field
  double back_mm_s = 100.0;          // back_mm_s
  double back_off_mm = 150.0;        // back_off_mm: after a bump
  double orbit_mm = 1200.0;          // orbit_mm: at most this far round the dock per sweep
  double orbit_radius_mm = 550.0;    // orbit_radius_mm: about the force field's radius
  double max_cross_mm = 1500.0;      // max_cross_mm: no centre strip by then: start again
  double close_in_mm = 500.0;        // close_in_mm: along the beam when lost crossing at range
  double cross_angle_deg = 70.0;     // cross_angle_deg: crossing heading off the emitter's
  double omni_forward_mm = 145.0;    // omni_forward_mm: the omni receiver ahead of the centre
  double side_yaw_deg = 35.0;        // side_yaw_deg: the side receivers' yaw (one-arc bearing)
  double lean_deg = 10.0;            // lean_deg: approach heading offset towards the strip
  double heading_gain = 2.5;         // heading_gain: rad/s per rad of heading error
  double lost_after_s = 1.5;         // lost_after_s: no IR this long ends the attempt
  double rest_s = 5.0;               // rest_s: after a sweep that found no bearing
  int samples = 3;                   // samples: omni characters fused for the colour
  int max_sweeps = 4;                // max_sweeps: sweeps without reaching the line, then rest
};

class Lineup {
 public:
  explicit Lineup(LineupSettings s = {}) : s_(s) {}

  std::optional<Proposal> step(const Context& ctx) {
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
    if (phase_ == Phase::rest) {
      if (ctx.now < rest_until_) return std::nullopt;
      phase_ = Phase::idle;
    }
    if (phase_ == Phase::idle) {
      if (!seen) return std::nullopt;
      sweeps_ = 0;
      closed_in_ = false;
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
    if (phase_ == Phase::sweep && sweeps_ > s_.max_sweeps) return rest(ctx);
    if (f.any_bump() && phase_ != Phase::back_off) on_bump();
    return act(ctx);
  }

  void reset() { phase_ = Phase::idle; }

 private:
  enum class Phase {
    idle,
    rest,
    sweep,
    face,
    sample,
    turn_back,
    close_in,
    turn_to_cross,
    back_to_near,
    cross,
    recentre,
    approach,
    orbit,
    back_off
  };

  double heading() const { return odometry_.heading_rad(); }
  double travelled() const { return odometry_.travelled_mm(); }

  // Lost IR ends the attempt only when moving off: on the spot, the omni receiver swings in
  // and out of a beam's edge, and a sweep or a turn needs to finish to be of use.
  bool driving() const { return phase_ == Phase::approach || phase_ == Phase::cross; }
  std::optional<Proposal> rest(const Context& ctx) {
    phase_ = Phase::rest;
    rest_until_ = ctx.now + seconds(s_.rest_s);
    return std::nullopt;
  }
  // Stops for this tick and starts a new sweep from here.
  Proposal sweep_again(Label action) {
    start_sweep();
    return Proposal{DriveCommand::stop(), action};
  }
  void start_sweep() {
    ++sweeps_;
    phase_ = Phase::sweep;
    sweep_from_ = heading();
    left_x_ = left_y_ = right_x_ = right_y_ = omni_x_ = omni_y_ = 0.0;
    omni_ticks_ = 0;
  }
  void on_bump() {
    if (phase_ == Phase::orbit) orbit_dir_ = -orbit_dir_;  // the wall: go round the other way
    phase_ = Phase::back_off;
    mark_ = travelled();
  }

  std::optional<Proposal> act(const Context& ctx) {
    switch (phase_) {
      case Phase::sweep:
        return sweep(ctx);
      case Phase::face:
        return turn_then(bearing_, Phase::sample, "face_dock");
      case Phase::sample:
        return sample();
      case Phase::turn_to_cross:
        return turn_then(cross_heading_, crossing_to_line_ ? Phase::cross : Phase::orbit,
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
        return back_off();
      case Phase::idle:
      case Phase::rest:
        break;
    }
    return std::nullopt;
  }

  std::optional<Proposal> sweep(const Context& ctx) {
    const double h = heading();
    if (left_.any()) {
      left_x_ += std::cos(h);
      left_y_ += std::sin(h);
    }
    if (right_.any()) {
      right_x_ += std::cos(h);
      right_y_ += std::sin(h);
    }
    if (omni_.any()) {
      omni_x_ += std::cos(h);
      omni_y_ += std::sin(h);
      ++omni_ticks_;
    }
    if (h - sweep_from_ < 2.0 * std::numbers::pi)
      return Proposal{DriveCommand::spin(s_.sweep_mm_s), "sweep_for_dock"};
    const bool left_arc = left_x_ != 0.0 || left_y_ != 0.0;
    const bool right_arc = right_x_ != 0.0 || right_y_ != 0.0;
    if (!left_arc && !right_arc) {
      // Out of the side receivers' range (they may reach less far than the omni). The omni
      // leads the centre, so at the edge of its own range it sees the dock only while the
      // robot faces it: a one-sided omni arc is a bearing to close in along. Else rest.
      if (omni_ticks_ == 0 || std::hypot(omni_x_, omni_y_) < 0.5 * omni_ticks_) return rest(ctx);
      bearing_ = h + wrap_rad(std::atan2(omni_y_, omni_x_) - h);
      approach_heading_ = bearing_;
      phase_ = Phase::turn_back;  // face it, then close in
      return turn_then(bearing_, Phase::close_in, "close_in");
    }
    // Each arc's middle is side_yaw off the emitter; with both, their mean cancels the yaw.
    const double left_mid = std::atan2(left_y_, left_x_) + radians(s_.side_yaw_deg);
    const double right_mid = std::atan2(right_y_, right_x_) - radians(s_.side_yaw_deg);
    double b = left_arc ? left_mid : right_mid;
    if (left_arc && right_arc)
      b = std::atan2(std::sin(left_mid) + std::sin(right_mid),
                     std::cos(left_mid) + std::cos(right_mid));
    bearing_ = h + wrap_rad(b - h);
    phase_ = Phase::face;
    return turn_then(bearing_, Phase::sample, "face_dock");
  }

  // Turns on the spot to `target`, slowing near it; then enters `next`.
  std::optional<Proposal> turn_then(double target, Phase next, Label action) {
    const double error = wrap_rad(target - heading());
    if (std::abs(error) < radians(2.0)) {
      phase_ = next;
      samples_ = 0;
      colour_ = {};
      mark_ = travelled();
      return Proposal{DriveCommand::stop(), action};
    }
    const double speed = std::clamp(std::abs(error) / radians(20.0), 0.25, 1.0) * s_.rotate_mm_s;
    return Proposal{DriveCommand::spin(error > 0 ? speed : -speed), action};
  }

  std::optional<Proposal> sample() {
    colour_ = fuse(colour_, omni_);
    if (++samples_ < s_.samples) return Proposal{DriveCommand::stop(), "sample_dock"};
    approach_heading_ = heading();
    if (!colour_.any()) {
      // Facing the dock and seeing nothing: at the edge of the beams' range. Close in along
      // the bearing the sweep found, then look again.
      phase_ = Phase::close_in;
      mark_ = travelled();
      return close_in();
    }
    if (colour_.red_buoy && colour_.green_buoy) {
      sweeps_ = 0;
      phase_ = Phase::approach;
      return approach();
    }
    if (colour_.red_buoy || colour_.green_buoy) {
      // Facing the dock, only red means the robot is right of the line: cross to the left.
      cross_dir_ = colour_.red_buoy ? 1.0 : -1.0;
      crossing_to_line_ = true;
      cross_checked_ = false;
      in_strip_ = false;
      off_strip_ticks_ = 0;
    } else {
      cross_dir_ = orbit_dir_;
      crossing_to_line_ = false;
      orbit_until_mm_ = -1.0;
    }
    // Across the line, but not square to the emitter: an omni receiver that sees less than
    // all round (create2-oi.md §5) would lose the dock behind it. An orbit starts square.
    const double off_deg = crossing_to_line_ ? s_.cross_angle_deg : 90.0;
    cross_heading_ = heading() + cross_dir_ * radians(off_deg);
    phase_ = Phase::turn_to_cross;
    return turn_then(cross_heading_, crossing_to_line_ ? Phase::cross : Phase::orbit,
                     "turn_to_line");
  }

  std::optional<Proposal> close_in() {
    if (travelled() - mark_ > s_.close_in_mm) {
      return sweep_again("close_in");
    }
    return hold_heading(approach_heading_, s_.forward_mm_s, "close_in");
  }

  // Facing across, the omni receiver sits omni_forward_mm nearer the line than when facing
  // the dock: within that of the line it starts in the strip or past it, and the strip's
  // near edge would be missed. Back up until it sees the near colour alone, then cross.
  std::optional<Proposal> back_to_near_side() {
    const bool near_only =
        cross_dir_ > 0 ? omni_.red_buoy && !omni_.green_buoy : omni_.green_buoy && !omni_.red_buoy;
    if (near_only) {
      phase_ = Phase::cross;
      cross_checked_ = true;
      mark_ = travelled();
      return cross();
    }
    if (mark_ - travelled() > s_.max_cross_mm / 3.0) {
      return sweep_again("cross_to_line");
    }
    return hold_heading(cross_heading_, -s_.back_mm_s, "cross_to_line");
  }

  std::optional<Proposal> cross() {
    const bool centre = omni_.red_buoy && omni_.green_buoy;
    const bool far_side =
        cross_dir_ > 0 ? omni_.green_buoy && !omni_.red_buoy : omni_.red_buoy && !omni_.green_buoy;
    if (!cross_checked_) {
      cross_checked_ = true;
      if (centre || far_side) {
        phase_ = Phase::back_to_near;
        mark_ = travelled();
        return back_to_near_side();
      }
    }
    if (centre) {
      if (!in_strip_) strip_entered_mm_ = travelled();
      in_strip_ = true;
      strip_last_mm_ = travelled();
      off_strip_ticks_ = 0;
    } else if (in_strip_) {
      ++off_strip_ticks_;
    }
    // Past the strip (the far colour, or a few ticks without both: a dropped character is
    // one tick): back up to its middle, or to here if it was never seen.
    if (far_side || off_strip_ticks_ >= 3) {
      // The omni receiver saw the strip; the robot's centre is omni_forward_mm behind it.
      recentre_to_mm_ = (in_strip_ ? (strip_entered_mm_ + strip_last_mm_) / 2.0 : travelled()) +
                        s_.omni_forward_mm;
      phase_ = Phase::recentre;
      return recentre();
    }
    if (travelled() - mark_ > s_.max_cross_mm) {
      return sweep_again("cross_to_line");
    }
    return hold_heading(cross_heading_, s_.cross_mm_s, "cross_to_line");
  }

  std::optional<Proposal> recentre() {
    const double to_go_mm = recentre_to_mm_ - travelled();
    if (std::abs(to_go_mm) < 5.0) {
      return sweep_again("centre_on_line");
    }
    const double v = std::clamp(to_go_mm * 2.0, -s_.back_mm_s, s_.cross_mm_s);
    return hold_heading(cross_heading_, v, "centre_on_line");
  }

  std::optional<Proposal> approach() {
    double lean = 0.0;
    if (omni_.red_buoy && !omni_.green_buoy) lean = radians(s_.lean_deg);  // right of the line
    if (omni_.green_buoy && !omni_.red_buoy) lean = -radians(s_.lean_deg);
    const bool close = omni_.force_field || left_.force_field || right_.force_field;
    return hold_heading(approach_heading_ + lean, close ? s_.close_forward_mm_s : s_.forward_mm_s,
                        lean == 0.0 ? "approach_on_line" : "approach_to_line");
  }

  // Round the emitter along the force field's edge: wider while the omni sees the field,
  // tighter when it does not, so the robot neither leaves the field nor runs into the dock.
  std::optional<Proposal> orbit() {
    // The omni receiver leads the robot's centre by omni_forward_mm: on the first colour,
    // carry on that far (and a little) so the whole robot is in the beam before sweeping.
    if ((omni_.red_buoy || omni_.green_buoy) && orbit_until_mm_ < 0)
      orbit_until_mm_ = travelled() + s_.omni_forward_mm + 50.0;
    const bool in_beam = orbit_until_mm_ >= 0 && travelled() >= orbit_until_mm_;
    if (in_beam || travelled() - mark_ > s_.orbit_mm) {
      // in a beam at last (or far enough round): find the line from here
      return sweep_again("orbit_dock");
    }
    const double radius_mm = s_.orbit_radius_mm * (omni_.force_field ? 1.5 : 0.6);
    const double omega = -cross_dir_ * s_.cross_mm_s / radius_mm;  // curving back round
    const double half = omega * create2::wheelbase_mm / 2.0;
    return Proposal{DriveCommand{s_.cross_mm_s - half, s_.cross_mm_s + half}, "orbit_dock"};
  }

  std::optional<Proposal> back_off() {
    if (mark_ - travelled() >= s_.back_off_mm) {
      return sweep_again("drive_back");
    }
    return Proposal{DriveCommand::straight(-s_.back_mm_s), "drive_back"};
  }

  // Drives at `v` (negative: backwards) steering to `target` heading.
  Proposal hold_heading(double target, double v, Label action) const {
    const double omega = std::clamp(s_.heading_gain * wrap_rad(target - heading()), -0.6, 0.6);
    const double half = omega * create2::wheelbase_mm / 2.0;
    return Proposal{DriveCommand{v - half, v + half}, action};
  }

  LineupSettings s_;
  EncoderOdometry odometry_;
  Phase phase_ = Phase::idle;
  DockBeams omni_, left_, right_, colour_;
  TimePoint last_seen_{}, rest_until_{};
  double sweep_from_ = 0.0, left_x_ = 0.0, left_y_ = 0.0, right_x_ = 0.0, right_y_ = 0.0;
  double omni_x_ = 0.0, omni_y_ = 0.0;
  int omni_ticks_ = 0;
  double bearing_ = 0.0, approach_heading_ = 0.0, cross_heading_ = 0.0, cross_dir_ = 1.0;
  double orbit_dir_ = 1.0;
  double orbit_until_mm_ = -1.0;  // where the orbit ends once a colour is seen; -1: none yet
  double mark_ = 0.0, strip_entered_mm_ = 0.0, strip_last_mm_ = 0.0, recentre_to_mm_ = 0.0;
  int off_strip_ticks_ = 0;
  bool crossing_to_line_ = false, in_strip_ = false, cross_checked_ = false;
  int samples_ = 0;
  int sweeps_ = 0;
  bool closed_in_ =
      false;  // once per attempt  // since the attempt began or the robot was last on the line
};

}  // namespace behave::plugins
