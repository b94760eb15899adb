// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// What a bearing sweep saw, heading by heading, and the true turn behind its encoder turn.
//
// On a rug the wheels slip: spinning on the spot, the encoders count more turn than the
// robot makes (15% on a thick pile). An encoder turn is then short of a true turn, an arc
// that runs across the sweep's end is cut, and a bearing reached by turning on past where
// the sweep began is off by the whole shortfall (54° at 15%). Turning back to a bearing is
// not: it retraces the same floor. So when the dock lies ahead past the start, or a receiver
// ends the turn seeing otherwise than it began (an encoder turn that was not a true one), or
// an arc that began in the turn still runs at its end (it may have been cut), the sweep goes
// on until the first clean edge of an arc (a receiver starting or ceasing to see the dock)
// comes round again. The encoder turn between the two is one true turn, and it scales every
// heading the sweep logged. Otherwise the sweep ends after one encoder turn, unscaled, as it
// did before, at no cost in time.
//
// A sweep spins either way. Its record is kept in its own frame, where the turn is positive
// (headings times the direction, and left and right swapped when clockwise), so the edge and
// arc rules are written once; every heading and bearing in and out is in the robot's frame.
#include <cstddef>
#include <optional>
#include <vector>

namespace behave::plugins {

// Which receivers see the dock this tick.
struct Sighting {
  bool left = false, right = false, omni = false;
  bool omni_buoy = false;  // a buoy's colour on the omni, not the force field alone
};

// Sums of the unit headings (true frame) at which each receiver saw the dock over one true
// turn: an arc's middle is their mean direction.
struct SweepArcs {
  double left_x = 0.0, left_y = 0.0, right_x = 0.0, right_y = 0.0;
  double omni_x = 0.0, omni_y = 0.0;
  int omni_ticks = 0;
  bool omni_buoy = false;
  bool left() const { return left_x != 0.0 || left_y != 0.0; }
  bool right() const { return right_x != 0.0 || right_y != 0.0; }
};

class SweepRecord {
 public:
  SweepRecord() { log_.reserve(capacity); }

  // A sweep from encoder heading `from_rad`, spinning counter-clockwise (dir 1) or
  // clockwise (dir -1).
  void start(double from_rad, double dir = 1.0);
  double dir() const { return dir_; }
  // Each tick of the sweep: the encoder heading (unwrapped) and what was seen there.
  void add(double heading_rad, Sighting seen);
  bool turned_once(double heading_rad) const { return turned_once_own(own(heading_rad)); }
  // Both side receivers began the sweep blind and have each seen one whole arc since, with
  // nothing on now: those arcs give the bearing (dock_bearing uses the omni arc only when
  // there is no side arc), so the rest of the turn adds nothing. Turning back to it retraces
  // the same floor, so no slip needs measuring (a rug scales the arcs and the turn back
  // alike). One turn from a start 90° off the dock is then about 200° (1.5 s shorter), and
  // the turn back to face it 110° instead of 90° after a whole one.
  bool side_arcs_whole() const;
  // Spinning towards the dock (in the sweep's frame, to the left), the turn carries it from
  // the left receiver's field into the right's. Once the left's arc (seen from the start or
  // not) has ended and the right, blind at the start, has begun seeing it, the right's first
  // sighting and the left's last lie either side of the bearing, as far as the receivers
  // are alike (their fields overlap there, or leave a gap, by |fov/2 - yaw| each side): the
  // bearing is midway between them, whatever the yaw and field of view, and the rest of
  // the turn is not needed.
  std::optional<double> inner_edges_bearing() const;
  // Once turned once, at `heading_rad`, told the bearing the record gives so far (none:
  // no bearing yet): whether to go on for the first edge's return.
  bool decided() const { return decided_; }
  void decide(double heading_rad, std::optional<double> bearing_rad);
  // Going on for it (until it comes round, or cannot any more).
  bool waiting(double heading_rad) const { return waiting_own(own(heading_rad)); }

  // True turn per encoder turn, measured from an edge's return; 1 when not measured.
  double scale() const { return scale_; }
  // An encoder heading in the true frame (which agrees with it where the sweep began).
  double true_heading(double heading_rad) const { return dir_ * true_own(own(heading_rad)); }
  // The encoder turn, from `heading_rad`, that faces true heading `target_rad`.
  double encoder_turn_to(double heading_rad, double target_rad) const {
    return dir_ * encoder_turn_own(own(heading_rad), own(target_rad));
  }
  // The arcs over one true turn, in the true frame.
  SweepArcs arcs() const;

 private:
  struct Logged {
    double heading_rad;
    Sighting seen;
  };
  enum class Receiver { left, right, omni };
  struct Edge {
    Receiver receiver;
    bool rising;
    double heading_rad;
  };
  // One receiver's run of equal ticks, for its clean edges: a change is an edge once the
  // state before held `before` ticks and the new one has held `after`. A change must hold
  // two ticks to count: a beam's one-tick dropout (or glimpse) is no edge and breaks no run.
  struct Runs {
    bool on = false;
    int held = 0;         // ticks in the current state
    int held_before = 0;  // ticks in the state before it
    int against = 0;      // ticks in a row that disagree with it
    double changed_at = 0.0, against_from = 0.0;
    bool edge_told = true;        // the sweep's first state is no edge
    bool began_in_sweep = false;  // the current run began after the first tick
    bool began_on = false;        // the sweep's first state (debounced) was on
    int changes = 0;              // debounced changes of state in the sweep
    bool began_seeing = false;    // on at the start, or within blind_ticks of it
    int whole_arcs = 0;           // arcs ended by a clean falling edge, the first at fell_at
    double rose_at = 0.0;         // where it first came on (once changes > 0)
    bool rise_held = false;       // and held on_after_rising ticks then
    double fell_at = 0.0;
  };
  static constexpr std::size_t capacity = 4096;  // ticks; a slow full turn is ~800

  // Everything below is in the sweep's own frame (see the top): `own` maps a heading into
  // it and back (its own inverse).
  double own(double heading_rad) const { return dir_ * heading_rad; }
  bool turned_once_own(double heading_rad) const;
  bool waiting_own(double heading_rad) const;
  double true_own(double heading_rad) const;
  double encoder_turn_own(double heading_rad, double target_rad) const;
  void track(Receiver r, bool on, double heading_rad);
  void on_edge(const Edge& e);

  std::vector<Logged> log_;  // own frame: own headings, left the receiver on the turn's side
  double dir_ = 1.0;
  double from_rad_ = 0.0;
  Runs runs_[3];
  std::optional<Edge> first_;   // the first clean edge
  std::optional<double> back_;  // where the same edge came round again
  bool decided_ = false, waiting_ = false;
  double scale_ = 1.0;
};

}  // namespace behave::plugins
