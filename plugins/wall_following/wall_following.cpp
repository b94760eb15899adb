// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Wall following on either side: a PID on the side light-bump signal holds the wall at a
// set signal (straight walls and convex turns), a PD on the front light-bump signals turns
// away from a wall ahead (concave turns), and with no wall for seek_after_s it drives
// straight to find one. Turning back and forth in an acute corner is detected and broken by
// a turn away from the wall.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "../common/doorways.hpp"
#include "../common/turn_history.hpp"
#include "../common/units.hpp"
#include "../common/visit_map.hpp"
#include "../common/wall_marks.hpp"
#include "behave/encoder_odometry.hpp"
#include "behave/frame_interval.hpp"
#include "behave/geometry.hpp"
#include "behave/param_binder.hpp"
#include "behave/plugin.hpp"
#include "pid.hpp"

namespace {

using behave::Context;
using behave::DriveCommand;
using behave::Proposal;
using behave::TimePoint;
using behave::plugins::Pid;
using behave::plugins::PidGains;
using behave::plugins::radians;
using behave::plugins::seconds;
using behave::plugins::turn_time;
using behave::plugins::wrap_rad;

// Turns on the spot (escapes, narrows, leaving a wall, turning along a cliff) use this share
// of max_turn_rad_s: fast enough to get out, with headroom so the wheels stay under the
// speed limit while the turn is timed from in-place kinematics.
constexpr double spot_turn_share = 0.75;
// Slowing down in turns: at full turn rate the speed drops by this share, never below
// min_speed_share, so tight corners stay tight and the robot keeps moving.
constexpr double turn_slowdown = 0.7;
constexpr double min_speed_share = 0.3;
// A turn faster than this share of max_turn_rad_s counts as a hard turn, whose reversals
// are the corner oscillation.
constexpr double hard_turn_share = 0.4;
// Turning on the spot to a heading (along a cliff, into a passage): gain (rad/s per rad)
// and when the heading is reached.
constexpr double heading_gain = 3.0;
constexpr double heading_done_rad = 0.05;
constexpr double passage_margin_deg = 15.0;  // past square, into a passage (turn_into_passage)
constexpr double stopped_mm_s = 20.0;        // slower than this is stopped
// A wall lost this recently is rounded (a convex corner), not searched for, for at most
// this much turn.
constexpr double round_within_s = 1.0;
constexpr double round_max_deg = 300.0;
// A full turn towards the wall, less what odometry and the outline's own wiggles take off.
constexpr double island_turns = 0.9;
// Where a held wall is marked: this far out from the robot's centre towards it (the radius,
// the gap held and a little), and a wall met head on this far ahead.
constexpr double wall_mark_mm = 250.0;
constexpr double wall_ahead_mark_mm = 220.0;
// Leaving a wall: each 400 mm of a way out that a known wall blocks counts as much as this
// many visits, so open ground wins over any ground merely known.
constexpr int blocked_cost = 32;
constexpr double visit_cell_mm = 400.0;
// A way out is looked along from this far out (the robot's own radius).
constexpr double look_from_mm = 180.0;

struct Settings {
  bool left_side = false;          // side: "right" (default) or "left"
  double speed_mm_s = 300.0;       // speed_mm_s: along a straight wall
  double setpoint = 700.0;         // setpoint: side signal to hold (≈ 50 mm in the default sim)
  double wall_seen = 40.0;         // wall_seen: a side signal above this is a wall
  double front_seen = 150.0;       // front_seen: a front signal above this is a wall ahead
  double front_stop = 1500.0;      // front_stop: above this, turn on the spot (≈ 30 mm away)
  double signal_filter = 0.5;      // signal_filter: weight of each new light-bump reading
  double narrow_signal = 700.0;    // narrow_signal: the far side this close too: narrows
  double search_turn_rad = 5.0;    // search_turn_rad: turning this far for a lost wall: seek
  double max_turn_rad_s = 2.0;     // max_turn_rad_s
  double seek_after_s = 3.0;       // seek_after_s: no wall this long: drive straight to find one
  double round_mm_s = 150.0;       // round_mm_s: speed round a convex corner
  double round_radius_mm = 240.0;  // round_radius_mm: its radius (robot radius + the gap)
  double round_after_mm = 90.0;    // round_after_mm: driven on past the wall's end first
  // through_deg: a wall's end rounded this far with no wall in sight is a doorway or a
  // partition's end. The first time at each, go straight on through and cross what lies
  // beyond (a room's middle, which a dock's beams reach into) rather than follow the wall
  // round into it; 0: always round. doorway_known_mm: one this near a doorway gone through
  // before is that one, rounded as before. passage_mm: a crossing that meets something
  // ahead within this is into a passage (a bed or a wardrobe beside the door), not a room:
  // turn into it on the spot towards the followed side, as the rounding would have gone.
  double through_deg = 90.0;
  double doorway_known_mm = 600.0;
  double passage_mm = 600.0;
  PidGains side{1.2, 0.3, 0.08, 1.0, 2.0};   // kp, ki, kd on the normalised side signal
  PidGains front{2.5, 0.0, 0.15, 0.0, 2.0};  // kp, kd on the normalised front signal
  int oscillation_flips = 6;                 // oscillation_flips: this many turn reversals ...
  double oscillation_window_s = 4.0;         // ... within this window is an oscillation
  double escape_deg = 100.0;  // escape_deg: the turn away from the wall that breaks it
  // Leaving a wall: back within island_closes_mm of where following began after at least
  // island_min_mm along it (circling an island, a sofa), or after leave_after_s of following
  // without a break (0 = never), turn away by a random angle in [leave_min_deg,
  // leave_max_deg] and seek another wall, so the rest of the room gets explored.
  double island_min_mm = 2000.0;
  double island_closes_mm = 400.0;
  double island_within_mm = 20000.0;  // island_within_mm: the full turn counts within this
  double leave_after_s = 600.0;
  double leave_min_deg = 60.0;
  double leave_max_deg = 150.0;
  // A loop of several walls (between a stair edge and the furniture, round a table and its
  // chairs) is no island to one stretch of following: when loop_share of the path's last
  // 16 samples (one every 400 mm) fell where it had been before, and it has gone
  // loop_min_mm since it last left a wall, leave this one. Leaving, of leave_choices
  // random angles take the one whose next look_ahead_mm it knows least.
  double loop_share = 0.8;
  double loop_min_mm = 3000.0;
  int leave_choices = 8;
  double look_ahead_mm = 2400.0;
  double cliff_clear_deg = 20.0;  // cliff_clear_deg: leave a cliff's edge this far off parallel
  bool reverse_at_cliff = true;   // reverse_at_cliff: a wall that ends in a drop is followed back
  // corner_bumps, corner_window_s: this many bumps this soon is a corner to escape;
  // corner_escape_deg: at most this far away from the wall then, towards the least covered
  // ground (drawn as a leave's turn is, from leave_min_deg or this, whichever is less).
  int corner_bumps = 3;
  double corner_window_s = 12.0;
  double corner_escape_deg = 150.0;
};

// The six light-bump signals, each filtered: x += a (raw − x).
struct LightBumps {
  double left = 0, front_left = 0, centre_left = 0, centre_right = 0, front_right = 0, right = 0;
  bool started = false;
  void update(const behave::SensorFrame& f, double a) {
    if (!started) a = 1.0;
    started = true;
    const auto follow = [a](double& x, double raw) { x += a * (raw - x); };
    follow(left, f.light_bump_left_signal);
    follow(front_left, f.light_bump_front_left_signal);
    follow(centre_left, f.light_bump_centre_left_signal);
    follow(centre_right, f.light_bump_centre_right_signal);
    follow(front_right, f.light_bump_front_right_signal);
    follow(right, f.light_bump_right_signal);
  }
};

class WallFollowing : public behave::Behaviour {
 public:
  behave::Status configure(const behave::Params& p) override {
    std::string side = s_.left_side ? "left" : "right";
    behave::ParamBinder bind(p);
    bind.choice("side", side, {"right", "left"})
        .number("speed_mm_s", s_.speed_mm_s, {.above = 0, .max = 500})
        .number("setpoint", s_.setpoint, {.above = 0, .max = 4095})
        .number("wall_seen", s_.wall_seen, {.min = 0, .max = 4095})
        .number("front_seen", s_.front_seen, {.min = 0, .max = 4095})
        .number("front_stop", s_.front_stop, {.min = 0, .max = 4095})
        .number("narrow_signal", s_.narrow_signal, {.min = 0, .max = 4095})
        .number("signal_filter", s_.signal_filter, {.above = 0, .max = 1})
        .number("search_turn_rad", s_.search_turn_rad, {.above = 0, .max = 100})
        .number("max_turn_rad_s", s_.max_turn_rad_s, {.above = 0, .max = 10})
        .number("seek_after_s", s_.seek_after_s, {.min = 0, .max = 3600})
        .number("round_mm_s", s_.round_mm_s, {.above = 0, .max = 500})
        .number("round_radius_mm", s_.round_radius_mm, {.above = 0, .max = 5000})
        .number("round_after_mm", s_.round_after_mm, {.min = 0, .max = 1000})
        .number("through_deg", s_.through_deg, {.min = 0, .max = round_max_deg})
        .number("doorway_known_mm", s_.doorway_known_mm, {.min = 0, .max = 10000})
        .number("passage_mm", s_.passage_mm, {.min = 0, .max = 10000})
        .number("kp", s_.side.kp, {.min = 0, .max = 100})
        .number("ki", s_.side.ki, {.min = 0, .max = 100})
        .number("kd", s_.side.kd, {.min = 0, .max = 100})
        .number("front_kp", s_.front.kp, {.min = 0, .max = 100})
        .number("front_kd", s_.front.kd, {.min = 0, .max = 100})
        .integer("oscillation_flips", s_.oscillation_flips, 2, 16)
        .number("oscillation_window_s", s_.oscillation_window_s, {.above = 0, .max = 60})
        .number("escape_deg", s_.escape_deg, {.above = 0, .max = 360})
        .number("leave_after_s", s_.leave_after_s, {.min = 0, .max = 86400})
        .number("island_min_mm", s_.island_min_mm, {.min = 0, .max = 1e6})
        .number("island_closes_mm", s_.island_closes_mm, {.min = 0, .max = 1e5})
        .number("island_within_mm", s_.island_within_mm, {.min = 0, .max = 1e6})
        .integer("corner_bumps", s_.corner_bumps, 2, 8)
        .number("corner_window_s", s_.corner_window_s, {.above = 0, .max = 600})
        .number("corner_escape_deg", s_.corner_escape_deg, {.above = 0, .max = 360})
        .number("leave_min_deg", s_.leave_min_deg, {.above = 0, .max = 360})
        .number("leave_max_deg", s_.leave_max_deg, {.above = 0, .max = 360})
        .number("loop_share", s_.loop_share, {.above = 0, .max = 1})
        .number("cliff_clear_deg", s_.cliff_clear_deg, {.min = 0, .max = 80})
        .flag("reverse_at_cliff", s_.reverse_at_cliff)
        .number("loop_min_mm", s_.loop_min_mm, {.min = 0, .max = 1e6})
        .integer("leave_choices", s_.leave_choices, 1, 32)
        .number("look_ahead_mm", s_.look_ahead_mm, {.min = 0, .max = 20000})
        .require(s_.leave_min_deg <= s_.leave_max_deg, "leave_min_deg must be <= leave_max_deg");
    if (const auto status = bind.status(); !status) return status;
    s_.left_side = side == "left";
    s_.side.output_limit = s_.front.output_limit = s_.max_turn_rad_s;
    doorways_.set_known_mm(s_.doorway_known_mm);
    side_pid_ = Pid(s_.side);
    front_pid_ = Pid(s_.front);
    return {};
  }
  void on_deactivate() override {
    reset();
    frame_interval_.reset();  // back in the set, the first frame is no rate's interval
  }

  // One tick: the phase decides, the timed turn (an escape or the start of leaving) runs
  // on top of it, and following is the default.
  std::optional<Proposal> step(const Context& ctx) override {
    const auto& f = ctx.frame;
    ctx_now_ = ctx.now;
    frame_dt_s_ = frame_interval_.seconds_since_last(ctx);
    // "No wall for seek_after_s" and "following for leave_after_s" count from the first
    // step, not from the clock's epoch: on the robot CLOCK_MONOTONIC is the board's uptime,
    // and the follower would seek at once and leave the first wall it found.
    if (!started_) {
      started_ = true;
      started_at_ = following_since_ = ctx.now;
    }
    odometry_.update(f);
    visits_.visit(odometry_.x_mm(), odometry_.y_mm());
    turns_.update(odometry_.driven_mm(), odometry_.heading_rad());
    remember_cliff(f);
    note_bump(f.any_bump(), ctx.now);
    if (ctx.preempted) reset();  // a higher behaviour took over: start afresh
    // Light-bump signals, low-passed (one pole) so sensor noise does not reach the PID's
    // derivative or trip the thresholds; at the default weight the lag is about one tick.
    lights_.update(f, s_.signal_filter);
    const Sides sides = sides_seen();
    mark_walls(sides);
    if (corner_escape_pending_ && ctx.won_last_tick && !f.any_bump()) {
      corner_escape_pending_ = false;
      return leave_wall(ctx, s_.corner_escape_deg);
    }
    if (phase_ == Phase::cliff_turn) return turn_along_cliff();
    if (phase_ == Phase::passage_turn) return turn_into_passage();
    if (ctx.now < escape_until_) return turn(escape_sign_ * spot_turn_rad_s(), 0.0, escape_label_);
    if (leave_when_back_ && ctx.won_last_tick && !f.any_cliff()) {
      leave_when_back_ = false;
      // The wall followed ran into a drop, which ends it: go back along it the other way
      // (the wall on the other side), to whatever its other end leads to.
      if (cliff_ended_the_wall_ && s_.reverse_at_cliff) return reverse_along_wall(ctx);
      // Met while seeking: treat the cliff as a wall ahead, which the light bumps cannot
      // see: face away from it, along its edge, and seek.
      phase_ = Phase::cliff_turn;
      return turn_along_cliff();
    }
    if (auto seek = find_wall(ctx, sides)) return seek;
    if (went_round_an_island() || in_a_loop() ||
        (s_.leave_after_s > 0 && ctx.now - following_since_ > seconds(s_.leave_after_s)))
      return leave_wall(ctx, s_.leave_max_deg);
    return follow(ctx, sides);
  }

 private:
  // follow: hold the wall. leave: drive straight until the next wall (after leaving one, or
  // giving up on a lost one). cliff_turn: turn along a cliff's edge, then leave.
  // passage_turn: turn into the passage a doorway opened onto, then seek along it.
  enum class Phase { follow, leave, cliff_turn, passage_turn };

  // The filtered signals on the followed side and ahead.
  struct Sides {
    double side = 0, front_side = 0, front = 0, far_side = 0;
    bool wall = false;  // a wall beside or ahead
    bool near = false;  // one within about the followed distance
  };
  Sides sides_seen() const {
    Sides v;
    v.side = s_.left_side ? lights_.left : lights_.right;
    v.front_side = s_.left_side ? lights_.front_left : lights_.front_right;
    v.front = std::max({v.front_side, lights_.centre_left, lights_.centre_right});
    v.far_side = s_.left_side ? lights_.right : lights_.left;
    v.wall = v.side > s_.wall_seen || v.front > s_.front_seen || v.front_side > s_.wall_seen;
    v.near = v.side > s_.setpoint / 2.0 || v.front_side > s_.setpoint / 2.0;
    return v;
  }
  // The walls held and met, for the ways out of a later leave.
  void mark_walls(const Sides& v) {
    const double x = odometry_.x_mm(), y = odometry_.y_mm(), h = odometry_.heading_rad();
    if (phase_ == Phase::follow && v.side > s_.setpoint / 2.0) {
      const double side = h + toward() * std::numbers::pi / 2.0;
      walls_.mark(x + wall_mark_mm * std::cos(side), y + wall_mark_mm * std::sin(side));
    }
    if (v.front > s_.front_stop)
      walls_.mark(x + wall_ahead_mark_mm * std::cos(h), y + wall_ahead_mark_mm * std::sin(h));
  }

  // Turns towards the followed side (CCW is positive).
  double toward() const { return s_.left_side ? 1.0 : -1.0; }
  double spot_turn_rad_s() const { return s_.max_turn_rad_s * spot_turn_share; }

  // A wall followed into a cliff (a stair edge the light bumps cannot see) would be
  // followed straight back into it once obstacle avoidance has turned the robot away:
  // leave that wall instead, as soon as this behaviour drives again.
  void remember_cliff(const behave::SensorFrame& f) {
    if (f.any_cliff() && !leave_when_back_) {
      leave_when_back_ = true;
      cliff_ended_the_wall_ = phase_ == Phase::follow && ctx_now_ - last_wall_ < seconds(1.0);
      cliff_heading_rad_ = odometry_.heading_rad();
    }
  }

  // Leaving ends at the next wall: one ahead, or one near after the old one was lost (a
  // glimpse of a far one would only start the search for it again). Seeks (drives
  // straight) while leaving or with no wall for seek_after_s; nullopt: a wall to follow.
  std::optional<Proposal> find_wall(const Context& ctx, const Sides& v) {
    if (phase_ == Phase::leave) {
      if (!v.wall) lost_old_wall_ = true;
      if (v.front > s_.front_seen || (v.near && lost_old_wall_)) {
        phase_ = Phase::follow;
        if (v.front > s_.front_seen && into_a_passage()) {
          phase_ = Phase::passage_turn;
          passage_heading_rad_ =
              crossing_heading_rad_ + toward() * radians(90.0 + passage_margin_deg);
          passage_at_mm_ = -std::numeric_limits<double>::infinity();  // stop first
          return turn_into_passage();
        }
      }
    }
    if (phase_ != Phase::leave) crossing_ = false;
    if (v.wall && phase_ == Phase::follow) {
      if (no_wall_for(ctx.now) > seconds(s_.seek_after_s)) start_following(ctx.now);
      last_wall_ = ctx.now;
    }
    if (phase_ == Phase::leave || (!v.wall && no_wall_for(ctx.now) > seconds(s_.seek_after_s)))
      return seek();
    return std::nullopt;
  }
  std::optional<Proposal> seek() {
    reset_controllers();
    return drive(DriveCommand::straight(s_.speed_mm_s), "seek_wall");
  }

  // Side PID on the signal normalised by the setpoint: too far (below 1) turns towards the
  // wall, too close turns away; losing the wall round a convex corner turns towards it. A
  // wall ahead turns away harder (PD on the front signal); narrows and the corner
  // oscillation turn on the spot.
  std::optional<Proposal> follow(const Context& ctx, const Sides& v) {
    const double dt = frame_dt_s_;
    if (v.near) {
      last_near_ = ctx.now;
      near_at_mm_ = odometry_.driven_mm();
      near_heading_rad_ = odometry_.heading_rad();
    }
    if (gave_up_the_search(v)) return drive(DriveCommand::straight(s_.speed_mm_s), "seek_wall");
    // The wall just ended beside the robot (a convex corner, a door jamb, a partition's
    // end): arc round it at the followed distance. The PID would saturate into a spin on
    // the spot, face the end, turn away from it and take the flips for the corner
    // oscillation. The side light bump looks ahead of the centre (it is at 70°), so the
    // end is still beside the robot when the wall is lost: first drive on past it.
    if (v.wall) rounding_ = false;
    if (!v.wall && !rounding_ && ctx.now - last_near_ < seconds(round_within_s)) {
      rounding_ = true;
      through_decided_ = false;
      round_from_rad_ = odometry_.heading_rad();
    }
    // Round until the wall is seen again, or most of a full turn without it (then seek).
    if (rounding_ && std::abs(odometry_.heading_rad() - round_from_rad_) < radians(round_max_deg)) {
      side_pid_.reset();
      last_wall_ = ctx.now;  // still following: no seek meanwhile
      if (at_a_new_doorway()) return go_through();
      search_from_rad_ = odometry_.heading_rad();
      if (odometry_.driven_mm() - near_at_mm_ < s_.round_after_mm)
        return drive(DriveCommand::straight(s_.round_mm_s), "round_corner");
      return turn(toward() * s_.round_mm_s / s_.round_radius_mm, s_.round_mm_s, "round_corner");
    }
    rounding_ = false;
    double omega = toward() * side_pid_.update(1.0, v.side / s_.setpoint, dt);
    const char* action = "follow_wall";
    if (v.front > s_.front_seen) {
      const double turn_away = std::max(0.0, front_pid_.update(0.0, -v.front / s_.setpoint, dt));
      omega = -toward() * std::max(turn_away, -toward() * omega);
      action = "turn_from_wall";
    } else {
      front_pid_.reset();
    }
    // Walls close on both sides (the narrowing part of an acute corner): going on would
    // pinch the robot between them, so turn on the spot away from the followed wall.
    if (v.far_side > s_.narrow_signal && v.side > s_.wall_seen)
      return turn(-toward() * spot_turn_rad_s(), 0.0, "turn_in_narrows");
    if (detect_oscillation(omega, ctx.now)) {
      timed_turn(ctx, s_.escape_deg, -toward(), "escape_corner");
      return turn(-toward() * spot_turn_rad_s(), 0.0, "escape_corner");
    }
    // Slow down in proportion to how hard it turns, so tight corners stay tight; with a wall
    // close ahead (the tip of an acute corner) turn on the spot rather than push into it.
    const double share = 1.0 - std::abs(omega) / s_.max_turn_rad_s * turn_slowdown;
    const double v_mm_s =
        v.front > s_.front_stop ? 0.0 : s_.speed_mm_s * std::clamp(share, min_speed_share, 1.0);
    return turn(omega, v_mm_s, action);
  }

  // Rounded through_deg past a wall's end with nothing in sight, at a doorway not gone
  // through before. Decided once a rounding, there: further round, the robot is elsewhere.
  // The turn counts from the heading along the wall, before the fading signal turned the
  // robot towards it: through_deg 90 crosses square to the wall.
  bool at_a_new_doorway() {
    if (s_.through_deg <= 0 || through_decided_ ||
        std::abs(odometry_.heading_rad() - near_heading_rad_) < radians(s_.through_deg))
      return false;
    through_decided_ = true;
    return doorways_.first_time_at(odometry_.x_mm(), odometry_.y_mm());
  }
  // Straight on across what lies beyond until the next wall, driven as a leave is. It is no
  // leave: the loop and island checks go on counting from where they were.
  std::optional<Proposal> go_through() {
    crossing_ = true;
    crossing_from_mm_ = odometry_.driven_mm();
    crossing_heading_rad_ = odometry_.heading_rad();
    rounding_ = false;
    phase_ = Phase::leave;
    lost_old_wall_ = false;
    reset_controllers();
    return drive(DriveCommand::straight(s_.speed_mm_s), "through_doorway");
  }

  // A doorway's crossing stopped short by something ahead: the doorway opens onto a
  // passage beside it, which the crossing would leave by turning away from the followed
  // side, back out through the doorway.
  bool into_a_passage() const {
    return crossing_ && odometry_.driven_mm() - crossing_from_mm_ < s_.passage_mm;
  }

  // Turning towards a wall that never comes back (a glimpse of one at an angle) circles on
  // the spot: after most of a turn without the wall, go and seek one instead.
  bool gave_up_the_search(const Sides& v) {
    if (v.side > s_.setpoint / 2.0 || v.front > s_.front_seen) {
      search_from_rad_ = odometry_.heading_rad();
      return false;
    }
    if (std::abs(odometry_.heading_rad() - search_from_rad_) <= s_.search_turn_rad) return false;
    search_from_rad_ = odometry_.heading_rad();
    phase_ = Phase::leave;
    lost_old_wall_ = true;
    return true;
  }

  std::optional<Proposal> drive(DriveCommand d, behave::Label action) {
    return Proposal{d, action};
  }
  std::optional<Proposal> turn(double omega_rad_s, double v_mm_s, behave::Label action) {
    const double half = omega_rad_s * behave::create2::wheelbase_mm / 2.0;
    return drive({v_mm_s - half, v_mm_s + half}, action);
  }

  // Along the edge, and a little away from it: straight along it, one cliff sensor runs a
  // few centimetres from the drop, and a few degrees of odometry error put it over again.
  std::optional<Proposal> turn_along_cliff() {
    const double target =
        cliff_heading_rad_ - toward() * (std::numbers::pi / 2.0 + radians(s_.cliff_clear_deg));
    if (auto turning = turn_to(target, "turn_along_cliff")) return turning;
    phase_ = Phase::leave;
    lost_old_wall_ = false;
    return drive(DriveCommand::straight(s_.speed_mm_s), "seek_wall");
  }
  // On the spot towards `target_rad`; nullopt once it is reached.
  std::optional<Proposal> turn_to(double target_rad, behave::Label action) {
    const double error = wrap_rad(target_rad - odometry_.heading_rad());
    if (std::abs(error) < heading_done_rad) return std::nullopt;
    const double omega =
        std::clamp(heading_gain * error, -s_.max_turn_rad_s, s_.max_turn_rad_s) * spot_turn_share;
    return turn(omega, 0.0, action);
  }

  // From a stop, on the spot towards the followed side: along the passage, with the wall
  // whose end was rounded on that side. The robot's encoders count in the commanded
  // direction, so a wheel reversed while still rolling forward counts the wrong way (a
  // turn begun at 300 mm/s came out 15° short): stop first. Then a quarter turn and
  // passage_margin_deg more, so what error is left errs towards the wall rounded, which the
  // side light bump picks up, not into what stopped the crossing. Then straight on until a
  // wall is near.
  std::optional<Proposal> turn_into_passage() {
    const double moved_mm = std::abs(odometry_.driven_mm() - passage_at_mm_);
    passage_at_mm_ = odometry_.driven_mm();
    if (moved_mm > stopped_mm_s * frame_dt_s_)
      return drive(DriveCommand::straight(0.0), "turn_into_passage");
    if (auto turning = turn_to(passage_heading_rad_, "turn_into_passage")) return turning;
    phase_ = Phase::leave;
    lost_old_wall_ = true;
    return drive(DriveCommand::straight(s_.speed_mm_s), "seek_wall");
  }

  // Since a wall was last seen, or since the first step if none has been.
  std::chrono::nanoseconds no_wall_for(TimePoint now) const {
    return now - std::max(last_wall_, started_at_);
  }

  void start_following(TimePoint now) {
    following_since_ = now;
    loop_x_mm_ = odometry_.x_mm();
    loop_y_mm_ = odometry_.y_mm();
    loop_from_mm_ = odometry_.travelled_mm();
  }
  // Back where this stretch of wall following began, after going some way: the wall is an
  // island (a sofa in the middle of the room), which following will only circle again.
  // Or it has turned a full turn towards the wall within island_within_mm (the island's
  // outline, however the stretches of following round it were broken up, and wherever the
  // odometry's position has drifted).
  bool went_round_an_island() const {
    if (turns_.turned(toward(), island_turns, s_.island_within_mm, odometry_.driven_mm(),
                      odometry_.heading_rad()))
      return true;
    if (odometry_.travelled_mm() - loop_from_mm_ < s_.island_min_mm) return false;
    return std::hypot(odometry_.x_mm() - loop_x_mm_, odometry_.y_mm() - loop_y_mm_) <
           s_.island_closes_mm;
  }

  // A turn on the spot for `angle_deg`, timed from in-place kinematics, in `sign`'s sense.
  void timed_turn(const Context& ctx, double angle_deg, double sign, behave::Label label) {
    escape_until_ = ctx.now + turn_time(radians(angle_deg), spot_turn_rad_s());
    escape_sign_ = sign;
    escape_label_ = label;
  }

  // Follows the same wall back the other way: it is on the other side once turned round.
  std::optional<Proposal> reverse_along_wall(const Context& ctx) {
    s_.left_side = !s_.left_side;
    turns_.clear();  // towards the wall is the other way now
    reset_controllers();
    phase_ = Phase::follow;
    timed_turn(ctx, 180.0, toward(), "reverse_along_wall");  // turning away from the wall
    start_following(ctx.now);
    return turn(escape_sign_ * spot_turn_rad_s(), 0.0, escape_label_);
  }

  // Going round the same ground again: the path's recent samples nearly all fell where it
  // had been, some way after it last left a wall.
  bool in_a_loop() const {
    return phase_ == Phase::follow && visits_.revisit_share() >= s_.loop_share &&
           odometry_.travelled_mm() - left_at_mm_ >= s_.loop_min_mm;
  }

  // Turns by a random angle towards the most open and least known ground of a few drawn,
  // then seeks straight until another wall. The turns are away from the wall; with no wall
  // beside the robot (leaving as it rounds a wall's end) they may be towards that side too,
  // on round the end: in a pocket between a wall and a sofa, away is back to the wall it
  // came down, into the pocket again.
  // The turn is at most `max_deg`: leave_max_deg, or corner_escape_deg for a corner escape.
  std::optional<Proposal> leave_wall(const Context& ctx, double max_deg) {
    const bool side_clear = sides_seen().side <= s_.wall_seen;
    std::uniform_real_distribution<double> draw(std::min(s_.leave_min_deg, max_deg), max_deg);
    double best_deg = 0.0;
    int best_known = std::numeric_limits<int>::max();
    for (int i = 0; i < s_.leave_choices; ++i) {
      // Away for the even draws; towards for the odd ones when the side is clear.
      const double sign = (i % 2 == 1 && side_clear) ? -1.0 : 1.0;
      const double angle_deg = sign * draw(ctx.rng);
      const int known = known_after_turning(angle_deg);
      if (known < best_known) {
        best_deg = angle_deg;
        best_known = known;
      }
    }
    return turn_away_and_seek(ctx, best_deg);
  }
  // How well the path knows the ground ahead once turned `angle_deg` away from the wall,
  // and how much of it a wall followed before blocks.
  int known_after_turning(double angle_deg) const {
    const double heading = odometry_.heading_rad() - toward() * radians(angle_deg);
    const double x = odometry_.x_mm(), y = odometry_.y_mm();
    const double open_mm = walls_.free_mm(x, y, heading, s_.look_ahead_mm, look_from_mm);
    const int blocked_cells = static_cast<int>((s_.look_ahead_mm - open_mm) / visit_cell_mm);
    return visits_.known_along(x, y, heading, open_mm) + blocked_cost * blocked_cells;
  }
  // A negative angle turns towards the wall's side.
  std::optional<Proposal> turn_away_and_seek(const Context& ctx, double angle_deg) {
    timed_turn(ctx, std::abs(angle_deg), angle_deg < 0 ? toward() : -toward(), "leave_wall");
    if (phase_ != Phase::cliff_turn) phase_ = Phase::leave;  // a cliff turn leaves when done
    lost_old_wall_ = false;
    left_at_mm_ = odometry_.travelled_mm();
    turns_.clear();  // the turn that led here is spent
    start_following(ctx.now);
    return turn(escape_sign_ * spot_turn_rad_s(), 0.0, "leave_wall");
  }

  // Obstacle avoidance turns away from the side bumped, this behaviour back towards its
  // wall: in an acute corner the two would take turns for ever. Bumps coming this often
  // mean such a corner; once back in control, turn well away from the wall and leave it.
  void note_bump(bool bump, TimePoint now) {
    if (bump && !bumped_) {
      bump_times_[bump_count_++ % bump_times_.size()] = now;
      const auto n = static_cast<std::size_t>(s_.corner_bumps);
      if (bump_count_ >= n &&
          now - bump_times_[(bump_count_ - n) % bump_times_.size()] < seconds(s_.corner_window_s)) {
        corner_escape_pending_ = true;
        bump_count_ = 0;
      }
    }
    bumped_ = bump;
  }

  // Counts reversals of a hard turn; too many in the window is the corner oscillation.
  bool detect_oscillation(double omega, TimePoint now) {
    const int sign = omega > hard_turn_share * s_.max_turn_rad_s    ? 1
                     : omega < -hard_turn_share * s_.max_turn_rad_s ? -1
                                                                    : 0;
    if (sign != 0 && sign != last_sign_) {
      if (last_sign_ != 0) {
        flips_[flip_count_ % flips_.size()] = now;
        ++flip_count_;
      }
      last_sign_ = sign;
    }
    const int needed = std::min<int>(s_.oscillation_flips, static_cast<int>(flips_.size()));
    if (flip_count_ < static_cast<std::size_t>(needed)) return false;
    const TimePoint oldest =
        flips_[(flip_count_ - static_cast<std::size_t>(needed)) % flips_.size()];
    if (now - oldest > seconds(s_.oscillation_window_s)) return false;
    flip_count_ = 0;
    last_sign_ = 0;
    return true;
  }

  void reset_controllers() {
    side_pid_.reset();
    front_pid_.reset();
  }
  void reset() {
    reset_controllers();
    rounding_ = false;
    crossing_ = false;
    phase_ = Phase::follow;
    flip_count_ = 0;
    last_sign_ = 0;
  }

  Settings s_;
  Pid side_pid_, front_pid_;
  behave::FrameInterval frame_interval_;  // the PIDs' rates take the robot's frame interval
  double frame_dt_s_ = 0.0;
  TimePoint last_wall_{};
  TimePoint last_near_{};          // a wall last within about the followed distance
  double near_at_mm_ = 0.0;        // and the odometry's distance driven then
  double near_heading_rad_ = 0.0;  // and its heading: along the wall
  bool rounding_ = false;          // round a wall's end, from this heading
  double round_from_rad_ = 0.0;
  bool through_decided_ = false;  // this rounding has passed through_deg
  bool crossing_ = false;         // going through a doorway, from this distance driven
  double crossing_from_mm_ = 0.0;
  double crossing_heading_rad_ = 0.0;
  double passage_heading_rad_ = 0.0;  // passage_turn's target
  double passage_at_mm_ = 0.0;        // the distance driven at the last tick of its stop
  TimePoint escape_until_{};
  double escape_sign_ = 1.0;  // the timed turn's sense (CCW positive)
  behave::Label escape_label_ = "escape_corner";
  TimePoint ctx_now_{};  // this tick's time, for the helpers that read no context
  TimePoint following_since_{};
  bool started_ = false;  // stepped at least once
  TimePoint started_at_{};
  double search_from_rad_ = 0.0;
  double loop_x_mm_ = 0.0, loop_y_mm_ = 0.0, loop_from_mm_ = 0.0;
  Phase phase_ = Phase::follow;
  bool leave_when_back_ = false;       // a cliff was met: leave along its edge once in control
  bool cliff_ended_the_wall_ = false;  // ... while following a wall
  bool lost_old_wall_ = false;         // leaving: the wall left behind is out of sight
  bool corner_escape_pending_ = false, bumped_ = false;
  std::array<TimePoint, 8> bump_times_{};
  std::size_t bump_count_ = 0;
  double cliff_heading_rad_ = 0.0;
  behave::EncoderOdometry odometry_;
  behave::plugins::VisitMap visits_{visit_cell_mm};
  behave::plugins::WallMarks walls_;
  behave::plugins::TurnHistory turns_;
  behave::plugins::Doorways doorways_;
  double left_at_mm_ = 0.0;  // odometry's travel when it last left a wall
  LightBumps lights_;
  std::array<TimePoint, 16> flips_{};
  std::size_t flip_count_ = 0;
  int last_sign_ = 0;
};

}  // namespace

BEHAVE_PLUGIN(WallFollowing, "wall_following",
              "follow a wall on either side with PID on the side light bump and PD on the front")
