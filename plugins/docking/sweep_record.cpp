// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "sweep_record.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace behave::plugins {
namespace {

constexpr double turn = 2.0 * std::numbers::pi;
// A change holds this long to be one: a beam's one-tick dropout or glimpse is not.
constexpr int change_ticks = 2;
// An edge is clean when the receiver was off (or on) this many ticks before it and holds
// the new state this many after: a real gap between arcs is at least 26° (20 ticks at the
// shipped sweep's ~1.3° a tick). An arc may end just after the start: two ticks on will do.
constexpr int off_before_rising = 20, on_after_rising = 3;
constexpr int on_before_falling = change_ticks, off_after_falling = 20;
// A side receiver that saw the dock no later than this into the sweep may have begun inside
// its arc, blinded at the start by a dropout (a 10% dropout gives three in a row 0.1% of the
// time): its arc is not known to be whole before the turn is.
constexpr int blind_ticks = 3;
// The inner edges of the two side arcs lie 2 × |fov/2 - yaw| apart: 30° for the Create 2's
// 100° receivers at 35°, 60° at the ends of the plausible ranges. Farther apart, they are
// not the two sides of one dock's bearing.
constexpr double max_inner_edges_apart_rad = 90.0 * std::numbers::pi / 180.0;
// An arc begun in the turn and narrower than this is a glimpse, not a receiver's field
// swept across the emitter (60° at the narrowest plausible field, less some parallax): a
// receiver at a beam's edge, in the beam for a few degrees of the turn. Its end is no inner
// edge: in nursery, a 4° glimpse and the other receiver's field gave a bearing 43° off.
constexpr double min_inner_arc_rad = 20.0 * std::numbers::pi / 180.0;
// A slipping wheel makes the encoders count more turn, never less: the edge's return is
// looked for between a little under one turn (edge jitter) and half a turn more (a slip of
// a third), past which the sweep gives up waiting.
constexpr double min_return = 0.9 * turn, max_return = 1.5 * turn;
constexpr double min_scale = 1.0 / 1.5;
// An edge comes back a few ticks early or late where the beam is noisy: a scale this near
// one is that, not a rug, and scaling by it would turn a good bearing a few degrees off.
constexpr double max_slipping_scale = 0.95;
// Going on for the first edge's return is worth it when the edge came no later than the
// turn on to the dock would reach anyway (and a little), or at any point in the turn when
// the receivers ended it seeing otherwise than they began: that encoder turn was not a
// true one, and on a floor that grips it happens only where an arc's edge lies at the start.
constexpr double lead_past_the_turn_rad = 40.0 * std::numbers::pi / 180.0;
// An arc that began in the turn and runs on at its end may have been cut by the shortfall:
// worth the wait if the first edge (most often that arc's end, past the start) came early.
constexpr double lead_when_arc_at_the_end_rad = 60.0 * std::numbers::pi / 180.0;
// The wait for the return also allows the ticks that confirm it, at the sweep's own pace.
constexpr int confirm_allowance_ticks = off_after_falling + change_ticks;

}  // namespace

void SweepRecord::start(double from_rad, double dir) {
  log_.clear();
  dir_ = dir < 0.0 ? -1.0 : 1.0;
  from_rad_ = own(from_rad);
  for (auto& r : runs_)
    r = Runs{};
  first_.reset();
  back_.reset();
  scale_ = 1.0;
  decided_ = waiting_ = false;
}

void SweepRecord::add(double encoder_heading_rad, Sighting seen) {
  const double heading_rad = own(encoder_heading_rad);
  if (dir_ < 0.0) std::swap(seen.left, seen.right);  // the turn's side is the left
  if (log_.size() < capacity) log_.push_back({heading_rad, seen});
  track(Receiver::left, seen.left, heading_rad);
  track(Receiver::right, seen.right, heading_rad);
  track(Receiver::omni, seen.omni, heading_rad);
}

void SweepRecord::track(Receiver r, bool on, double heading_rad) {
  auto& run = runs_[static_cast<int>(r)];
  ++run.held;
  if (on == run.on) {
    run.against = 0;
  } else if (run.against++ == 0) {
    run.against_from = heading_rad;
  }
  if (run.against == change_ticks) {
    run.held_before = run.held - change_ticks;
    run.held = change_ticks;
    run.on = on;
    run.changed_at = run.against_from;
    run.against = 0;
    run.edge_told = false;
    run.began_in_sweep = run.held_before > 0;
    run.began_on = run.began_on || (on && !run.began_in_sweep);
    // Seeing the dock within a few ticks of the start may be a dropout at the start inside
    // an arc that runs on across it; any later arc began in the sweep (no clean edge needed).
    run.began_seeing =
        run.began_seeing || (on && run.changes == 0 && run.held_before < blind_ticks);
    if (run.changes++ == 0) run.rose_at = run.changed_at;  // off at first: a change is a rise
  }
  if (run.on && run.changes == 1 && run.held >= on_after_rising) run.rise_held = true;
  if (run.edge_told) return;
  const bool clean = run.on ? run.held >= on_after_rising && run.held_before >= off_before_rising
                            : run.held >= off_after_falling && run.held_before >= on_before_falling;
  if (!clean) return;
  run.edge_told = true;
  // Every fall follows a rise (each run starts off), so each clean one ends a whole arc.
  if (!run.on && run.whole_arcs++ == 0) run.fell_at = run.changed_at;
  on_edge({r, run.on, run.changed_at});
}

void SweepRecord::on_edge(const Edge& e) {
  if (back_) return;
  if (!first_) {
    if (e.heading_rad - from_rad_ < turn) first_ = e;
    return;
  }
  if (e.receiver != first_->receiver || e.rising != first_->rising) return;
  const double encoder_turn = e.heading_rad - first_->heading_rad;
  if (encoder_turn < min_return || encoder_turn > max_return) return;
  back_ = e.heading_rad;
  const double measured = std::clamp(turn / encoder_turn, min_scale, 1.0);
  scale_ = measured < max_slipping_scale ? measured : 1.0;
}

bool SweepRecord::turned_once_own(double heading_rad) const {
  return heading_rad - from_rad_ >= turn;
}

bool SweepRecord::side_arcs_whole() const {
  return std::all_of(runs_, runs_ + 2, [](const Runs& r) {
    return !r.began_seeing && !r.on && r.against == 0 && r.whole_arcs > 0;
  });
}

std::optional<double> SweepRecord::inner_edges_bearing() const {
  const auto& seeing = runs_[static_cast<int>(Receiver::left)];
  const auto& blind = runs_[static_cast<int>(Receiver::right)];
  // The first has seen one arc (from the start or not) and its end: on, then off, cleanly.
  if (seeing.whole_arcs == 0 || seeing.on || seeing.changes != 2) return std::nullopt;
  if (!seeing.began_on && seeing.fell_at - seeing.rose_at < min_inner_arc_rad) return std::nullopt;
  // The other began blind, and began seeing after the first did.
  if (blind.began_seeing || !blind.rise_held || blind.rose_at < seeing.rose_at) return std::nullopt;
  if (std::abs(seeing.fell_at - blind.rose_at) > max_inner_edges_apart_rad) return std::nullopt;
  return own((seeing.fell_at + blind.rose_at) / 2.0);
}

void SweepRecord::decide(double heading_rad, std::optional<double> bearing_rad) {
  decided_ = true;
  if (!first_ || log_.empty()) return;
  // The turn on to the dock: positive when it lies on, past where the sweep began.
  const double forward_turn_rad =
      bearing_rad ? encoder_turn_own(own(heading_rad), own(*bearing_rad)) : 0.0;
  // Both ends debounced alike: a one-tick glimpse at the start is no state to end in.
  const bool consistent = std::all_of(std::begin(runs_), std::end(runs_),
                                      [](const Runs& r) { return r.began_on == r.on; });
  const double lead = first_->heading_rad - from_rad_;
  const bool arc_at_the_end = std::any_of(std::begin(runs_), std::end(runs_),
                                          [](const Runs& r) { return r.on && r.began_in_sweep; });
  waiting_ = !consistent || (arc_at_the_end && lead <= lead_when_arc_at_the_end_rad) ||
             (forward_turn_rad > 0.0 && lead <= forward_turn_rad + lead_past_the_turn_rad);
}

bool SweepRecord::waiting_own(double heading_rad) const {
  if (!waiting_ || back_) return false;
  const double per_tick = (heading_rad - from_rad_) / static_cast<double>(log_.size());
  return heading_rad - first_->heading_rad <= max_return + confirm_allowance_ticks * per_tick &&
         log_.size() < capacity;
}

double SweepRecord::true_own(double heading_rad) const {
  return from_rad_ + (heading_rad - from_rad_) * scale_;
}

double SweepRecord::encoder_turn_own(double heading_rad, double target_rad) const {
  return std::remainder(target_rad - true_own(heading_rad), turn) / scale_;
}

SweepArcs SweepRecord::arcs() const {
  SweepArcs a;
  for (const auto& l : log_) {
    const double h = true_own(l.heading_rad);
    if (h - from_rad_ >= turn) break;  // one true turn: the rest went round again
    const double c = std::cos(h), s = std::sin(h);
    if (l.seen.left) {
      a.left_x += c;
      a.left_y += s;
    }
    if (l.seen.right) {
      a.right_x += c;
      a.right_y += s;
    }
    if (l.seen.omni) {
      a.omni_x += c;
      a.omni_y += s;
      ++a.omni_ticks;
      a.omni_buoy = a.omni_buoy || l.seen.omni_buoy;
    }
  }
  if (dir_ < 0.0) {  // back to the true frame: mirror the headings, unswap the receivers
    std::swap(a.left_x, a.right_x);
    std::swap(a.left_y, a.right_y);
    a.left_y = -a.left_y;
    a.right_y = -a.right_y;
    a.omni_y = -a.omni_y;
  }
  return a;
}

}  // namespace behave::plugins
