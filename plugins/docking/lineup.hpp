// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The `lineup` docking strategy: find the emitter's bearing, move sideways onto the dock's
// centre line, then drive in along it. Written because steering at the dock from wherever
// the robot happens to be (the table, and `homing`) reaches the contacts off-centre and
// bumps the dock's body; the contacts need the robot within ±35 mm and ±20° of the line.
//
//   sweep     spin a full turn, noting at which headings (encoder odometry) each side
//             receiver sees the dock, or less: it spins towards the receiver that sees,
//             or after crossing or orbiting towards the side the dock is on, and ends on
//             the two arcs' inner edges, midway between which the emitter lies (or once
//             both arcs are whole: sweep_record.hpp); after a whole turn it lies midway
//             between the two arcs (or
//             side_yaw from the one arc when parallax hides the other receiver); with
//             no side arc, the omni arc's middle: a colour in it → close in along it, the
//             force field alone → face it and sample (an orbit, not into the dock's wall);
//             on a rug it goes on until an arc's edge comes round again, to measure the
//             wheels' slip (sweep_record.hpp), and no wheel is reversed while it still
//             turns (reversal_guard.hpp): the encoders count the commanded direction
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
//   back off  after a bump or a cliff: reverse, then sweep again
//   detour    after a bump or a cliff on the way in, outside the dock's force field (a
//             chair leg, a table, a stair edge beside the line): back off (further with
//             each such bump in the attempt, out of a pocket or from under a chair the way
//             it came; a cliff's back-off never grows: nothing senses a cliff behind),
//             turn detour_deg away from the side that met it and drive detour_mm, turn
//             back to the old heading and drive detour_pass_mm past it, then sweep again,
//             so that the next approach starts beside the obstacle and nearer the dock
//             instead of behind it on the same bearing; but the first crossing blocked
//             in an attempt backs off, closes in along the bearing close_in_mm and sweeps
//             again: nearer the dock the way across is shorter, and may pass what blocked it
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "../common/units.hpp"
#include "behave/behaviour.hpp"
#include "behave/encoder_odometry.hpp"
#include "reversal_guard.hpp"
#include "sweep_record.hpp"

namespace behave::plugins {

struct LineupSettings {
  // The sweep at 1.5 rad/s. Session 14 found 180 bumped the dock in 40% of dock-approach
  // trials, from the encoders' miscount of a wheel reversed while turning; with the
  // reversal guard none do, and each sweep is 2 s shorter. At 240 the bearings at the
  // beams' extremes are worse (bench/RESULTS.md, session 16). Turning to a heading, crossing
  // and approaching at 180 as well: medians 3-8 s shorter and none fewer docked (session
  // 18); inside the force field the approach slows to close_forward_mm_s, 100 (the original
  // table's 60: medians 1-4 s longer and none more docked, in every world and at the beams'
  // worst ends, session 19).
  double sweep_mm_s = 180.0;          // sweep_mm_s: each wheel during the bearing sweep
  double rotate_mm_s = 180.0;         // rotate_mm_s: each wheel turning to a heading
  double cross_mm_s = 180.0;          // cross_mm_s: driving onto the centre line
  double forward_mm_s = 180.0;        // forward_mm_s: the approach
  double close_forward_mm_s = 100.0;  // close_forward_mm_s: inside the force field
  double back_mm_s = 100.0;           // back_mm_s
  double back_off_mm = 150.0;         // back_off_mm: after a bump
  double detour_mm = 450.0;           // detour_mm: aside, round an obstacle met on the way
  double detour_deg = 90.0;           // detour_deg: turned away from the bumped side first
  double detour_pass_mm = 500.0;      // detour_pass_mm: then on past it on the old heading
  double orbit_mm = 1200.0;           // orbit_mm: at most this far round the dock per sweep
  double orbit_radius_mm = 550.0;     // orbit_radius_mm: about the force field's radius
  double max_cross_mm = 1500.0;       // max_cross_mm: no centre strip by then: start again
  double close_in_mm = 500.0;         // close_in_mm: along the beam when lost crossing at range
  double cross_angle_deg = 70.0;      // cross_angle_deg: crossing heading off the emitter's
  double omni_forward_mm = 145.0;     // omni_forward_mm: the omni receiver ahead of the centre
  double side_yaw_deg = 35.0;         // side_yaw_deg: the side receivers' yaw (one-arc bearing)
  double lean_deg = 10.0;             // lean_deg: approach heading offset towards the strip
  double heading_gain = 2.5;          // heading_gain: rad/s per rad of heading error
  double lost_after_s = 1.5;          // lost_after_s: no IR this long ends the attempt
  double rest_s = 5.0;                // rest_s: after a sweep that found no bearing
  int samples = 3;                    // samples: omni characters fused for the colour
  int max_sweeps = 4;                 // max_sweeps: sweeps without reaching the line, then rest
  // retreat_mm: after max_sweeps close to the dock (its force field seen), back out this far
  // from it along the bearing and start afresh, where the beams are wider apart, rather
  // than rest there (wall following would drive it on past the dock); max_retreats per
  // attempt, then rest.
  double retreat_mm = 700.0;
  int max_retreats = 2;
  // max_detours: obstacles gone round in one attempt; met once more, back off and rest.
  // Between a cot's legs and a toy, or a rug read as a drop, a close-in along a skewed
  // bearing went bump, detour, bump for the rest of the trial, blind (nursery, session 21).
  int max_detours = 4;
};

class Lineup {
 public:
  explicit Lineup(LineupSettings s = {}) : s_(s) {}

  std::optional<Proposal> step(const Context& ctx);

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
    back_off,
    detour_turn,
    detour,
    detour_turn_back,
    detour_pass,
    retreat_turn,
    retreat
  };

  // What the strategy would do this tick, before the reversal guard.
  std::optional<Proposal> decide(const Context& ctx);
  double heading() const { return odometry_.heading_rad(); }
  double travelled() const { return odometry_.travelled_mm(); }
  // In the dock's force field, by any receiver: what is met there is most likely the dock.
  bool near_dock() const { return omni_.force_field || left_.force_field || right_.force_field; }
  // Driving in towards the dock (the approach, a close-in): slower in its force field.
  double inward_mm_s() const { return near_dock() ? s_.close_forward_mm_s : s_.forward_mm_s; }

  // Lost IR ends the attempt only when moving off: on the spot, the omni receiver swings in
  // and out of a beam's edge, and a sweep or a turn needs to finish to be of use.
  bool driving() const { return phase_ == Phase::approach || phase_ == Phase::cross; }
  std::optional<Proposal> rest(const Context& ctx);
  // Stops for this tick and starts a new sweep from here, spinning `dir` (+1 CCW, -1 CW).
  Proposal sweep_again(Label action, double dir = 1.0);
  // From beside the line or round the dock, where the dock lies to the side it crossed or
  // orbited away from: spinning that way, the sweep reaches the arcs' inner edges in about
  // 110° instead of going round the long way first.
  Proposal sweep_towards_dock(Label action) { return sweep_again(action, -crossing_.dir); }
  void start_sweep(double dir = 1.0);
  void on_bump(const SensorFrame& f);

  std::optional<Proposal> act(const Context& ctx);

  std::optional<Proposal> sweep(const Context& ctx);
  // Where the sweep's arcs put the emitter (true frame), if anywhere.
  std::optional<double> dock_bearing(const SweepArcs& arcs) const;

  // Turns on the spot to `target`, slowing near it; then enters `next`.
  std::optional<Proposal> turn_then(double target, Phase next, Label action);

  std::optional<Proposal> sample();

  std::optional<Proposal> close_in();

  // Facing across, the omni receiver sits omni_forward_mm nearer the line than when facing
  // the dock: within that of the line it starts in the strip or past it, and the strip's
  // near edge would be missed. Back up until it sees the near colour alone, then cross.
  std::optional<Proposal> back_to_near_side();

  std::optional<Proposal> cross();

  std::optional<Proposal> recentre();

  std::optional<Proposal> approach();

  // Round the emitter along the force field's edge: wider while the omni sees the field,
  // tighter when it does not, so the robot neither leaves the field nor runs into the dock.
  std::optional<Proposal> orbit();

  std::optional<Proposal> back_off(const Context& ctx);
  std::optional<Proposal> detour();
  std::optional<Proposal> detour_pass();
  std::optional<Proposal> retreat();
  // Out of sweeps: near the dock, back out and start afresh; farther, rest.
  std::optional<Proposal> out_of_sweeps(const Context& ctx);

  // Drives at `v` (negative: backwards) steering to `target` heading.
  Proposal hold_heading(double target, double v, Label action) const;

  LineupSettings s_;
  EncoderOdometry odometry_;
  Phase phase_ = Phase::idle;
  DockBeams omni_, left_, right_, colour_;  // this tick's characters; colour_: fused samples
  TimePoint last_seen_{}, rest_until_{};
  double phase_from_mm_ = 0.0;     // odometry distance when the phase began (or the bump came)
  int samples_ = 0;                // omni characters fused so far
  int sweeps_ = 0;                 // since the attempt began or the robot was last on the line
  bool closed_in_ = false;         // closing in along the beam is tried once per attempt
  bool crossing_blocked_ = false;  // a bump or cliff met crossing to the line, this attempt
  bool recentred_ = false;         // crossed onto the line once in this attempt
  int retreats_ = 0;               // in this attempt
  bool field_seen_ = false;        // the force field, since the attempt (or retreat) began
  // A wall beside the robot (its light bumps), on the left and on the right: an orbit
  // round the dock starts away from it, not into it.
  bool wall_left_ = false, wall_right_ = false;
  SweepRecord sweep_;  // the sweep under way, or the last one
  ReversalGuard reversal_guard_;
  double bearing_ = 0.0, approach_heading_ = 0.0;
  // cross, back_to_near, recentre: onto the centre strip and back to its middle
  struct Crossing {
    double dir = 1.0;      // +1: to the left facing the dock (CCW)
    double heading = 0.0;  // held while crossing
    bool to_line = false;  // false: an orbit, not a crossing
    bool checked = false;  // whether the start was on the near side was checked
    bool in_strip = false;
    double strip_entered_mm = 0.0, strip_last_mm = 0.0, recentre_to_mm = 0.0;
    int off_strip_ticks = 0;
  } crossing_;
  // orbit: the direction round the dock, and where it ends once a colour is seen (-1: none)
  double orbit_dir_ = 1.0;
  double orbit_until_mm_ = -1.0;
  // What the back-off is followed by: a sweep (near the dock), a close-in along the dock's
  // bearing (the first crossing blocked), a detour round what was met on the way, or, out of
  // detours, a rest that leaves the robot to the other behaviours.
  enum class AfterBackOff { sweep, close_in, detour, rest };
  AfterBackOff after_back_off_ = AfterBackOff::sweep;
  // detour: its heading, and which way the last went (a bump on both sides alternates)
  int bumps_on_the_way_ = 0;  // in this attempt: each backs off further, out of a trap
  int detours_ = 0;           // in this attempt
  double detour_heading_ = 0.0;
  double detour_from_heading_ = 0.0;  // the heading the obstacle was met on
  double detour_dir_ = 1.0;
};

}  // namespace behave::plugins
