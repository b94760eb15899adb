// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Obstacle avoidance: on a bump or a cliff, back off and rotate away from the side hit for a
// random time between bounds derived from in-place rotation kinematics (ω = 2v/b); on a
// wheel drop, stop and hold until the wheels are down. Repeated hits soon after one another
// keep the turning direction and widen the turn, so an acute corner cannot trap the robot
// between turning clockwise and counter-clockwise. Pinned (hit after hit in one small
// place: a pocket, a wedge between two contacts 136° apart, where every turn or back-off
// drives into the other contact) it retraces the path it came in by, out of the pocket.
// A cliff still seen after the back-off (an edge met at a glancing angle) is backed away
// from further, straight, the way the robot came: in Safe mode it trips to Passive if it
// turns on the spot with a cliff seen, so the turn waits until the cliff sensors are clear.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "../common/trail.hpp"
#include "../common/units.hpp"
#include "behave/encoder_odometry.hpp"
#include "behave/geometry.hpp"
#include "behave/param_binder.hpp"
#include "behave/plugin.hpp"

namespace {

using behave::Context;
using behave::DriveCommand;
using behave::Proposal;
using behave::TimePoint;
using behave::plugins::radians;
using behave::plugins::seconds;
using behave::plugins::turn_time;
using std::chrono::nanoseconds;

enum class Side { left, right, both };
enum class Phase { idle, back_off, clear_cliff, rotate, retrace };

struct Settings {
  double back_off_speed_mm_s = 100.0;  // back_off_speed_mm_s
  double back_off_mm = 40.0;           // back_off_mm: how far to reverse first
  double spin_speed_mm_s = 150.0;      // spin_speed_mm_s: each wheel while rotating
  double min_turn_deg = 45.0;          // min_turn_deg, max_turn_deg: the random turn's bounds
  double max_turn_deg = 135.0;
  double widen_deg = 45.0;       // widen_deg: added per repeated hit, up to 180
  double repeat_window_s = 3.0;  // repeat_window_s: a hit this soon after the last repeats
  // Pinned: pinned_hits bumps (not cliffs) within pinned_window_s, all within
  // pinned_radius_mm of here.
  // Then retrace the path back until retrace_mm (straight line) from here, at
  // retrace_mm_s, for at most retrace_s.
  int pinned_hits = 4;
  double pinned_window_s = 20.0;
  double pinned_radius_mm = 350.0;
  double retrace_mm = 800.0;
  double retrace_mm_s = 150.0;
  double retrace_s = 15.0;
  // A drop seen within drop_memory_mm of here in the last drop_memory_s decides which way
  // a turn goes, away from it; and a bump with one just behind backs off not at all: the
  // cliff sensors are all in front, so reversing would put a wheel over it unseen.
  double drop_memory_mm = 400.0;
  double drop_memory_s = 60.0;
};

// Steering back along the trail: a point is reached within this; farther off the heading
// than this, turn on the spot first; the gain and its limit while driving.
constexpr double trail_reached_mm = 80.0;
constexpr double spot_turn_above_rad = 0.5;
constexpr double retrace_gain = 2.5;
constexpr double retrace_max_omega_rad_s = 1.2;
// Odometry's drift since a drop was seen, allowed for when backing off towards it.
constexpr double drop_margin_mm = 60.0;
// Backing away from a cliff still seen goes at most this far.
constexpr double clear_cliff_max_mm = 400.0;

// Which side the hazard is on, if any.
std::optional<Side> hazard_side(const behave::SensorFrame& f) {
  const bool left = f.bump_left || f.cliff_left || f.cliff_front_left;
  const bool right = f.bump_right || f.cliff_right || f.cliff_front_right;
  if (left && right) return Side::both;
  if (left) return Side::left;
  if (right) return Side::right;
  return std::nullopt;
}

class ObstacleAvoidance : public behave::Behaviour {
 public:
  behave::Status configure(const behave::Params& p) override {
    behave::ParamBinder bind(p);
    bind.number("back_off_speed_mm_s", s_.back_off_speed_mm_s, {.above = 0, .max = 500})
        .number("back_off_mm", s_.back_off_mm, {.min = 0, .max = 1000})
        .number("spin_speed_mm_s", s_.spin_speed_mm_s, {.above = 0, .max = 500})
        .number("min_turn_deg", s_.min_turn_deg, {.above = 0, .max = 360})
        .number("max_turn_deg", s_.max_turn_deg, {.above = 0, .max = 360})
        .number("widen_deg", s_.widen_deg, {.min = 0, .max = 180})
        .number("repeat_window_s", s_.repeat_window_s, {.min = 0, .max = 60})
        .integer("pinned_hits", s_.pinned_hits, 2, static_cast<int>(hits_.size()))
        .number("pinned_window_s", s_.pinned_window_s, {.above = 0, .max = 600})
        .number("pinned_radius_mm", s_.pinned_radius_mm, {.min = 0, .max = 5000})
        .number("retrace_mm", s_.retrace_mm, {.min = 0, .max = 5000})
        .number("retrace_mm_s", s_.retrace_mm_s, {.above = 0, .max = 500})
        .number("retrace_s", s_.retrace_s, {.min = 0, .max = 600})
        .number("drop_memory_mm", s_.drop_memory_mm, {.min = 0, .max = 5000})
        .number("drop_memory_s", s_.drop_memory_s, {.min = 0, .max = 600})
        .require(s_.min_turn_deg <= s_.max_turn_deg, "min_turn_deg must be <= max_turn_deg");
    return bind.status();
  }
  void on_deactivate() override { phase_ = Phase::idle; }

  std::optional<Proposal> step(const Context& ctx) override {
    const bool preempted = ctx.preempted;
    if (ctx.frame.any_wheel_drop()) {  // unsafe: nothing moves until the wheels are down
      phase_ = Phase::idle;
      return propose(DriveCommand::stop(), "hold_wheel_drop");
    }
    if (preempted) phase_ = Phase::idle;  // a higher behaviour took over: start afresh
    odometry_.update(ctx.frame);
    remember_drops(ctx.frame, ctx.now);
    if (phase_ != Phase::retrace) trail_.add(odometry_.x_mm(), odometry_.y_mm());
    const auto side = hazard_side(ctx.frame);
    if (phase_ == Phase::retrace) {
      // A drop on the way out ends it: backing off and turning away is the only move there.
      if (!ctx.frame.any_cliff() && (!side || hazard_last_)) {
        hazard_last_ = side.has_value();
        if (auto p = retrace(ctx)) return p;
      } else {
        phase_ = Phase::idle;  // a new hit on the way out: deal with it as any other
        hits_in_a_row_ = 0;
      }
    }
    if (phase_ == Phase::back_off && ctx.now >= phase_end_) {
      if (back_sign_ < 0 && ctx.frame.any_cliff() && !a_drop_behind(ctx.now)) {
        phase_ = Phase::clear_cliff;
        clear_from_mm_ = odometry_.driven_mm();
      } else {
        // Still pressed after backing off: pinched (a wedge narrower behind than ahead), so
        // the next back-off goes the other way.
        if (side) back_sign_ = -back_sign_;
        start_rotating(ctx.now);
      }
    }
    if (phase_ == Phase::clear_cliff &&
        (!ctx.frame.any_cliff() || a_drop_behind(ctx.now) ||
         odometry_.driven_mm() - clear_from_mm_ >= clear_cliff_max_mm))
      start_rotating(ctx.now);
    if (phase_ == Phase::rotate && ctx.now >= phase_end_) {
      if (!side) back_sign_ = -1.0;  // free again
      phase_ = Phase::idle;
      last_end_ = ctx.now;
    }
    // A new hazard starts a manoeuvre, and so does one still there when the last has ended;
    // one that persists through the back-off (wedged in a narrow corner, the bumper stays
    // pressed) does not restart it, or the robot would back off for ever: the rotation is
    // what moves the contact off the bumper.
    if (side && (phase_ == Phase::idle || !hazard_last_)) {
      if (phase_ != Phase::back_off) start(*side, ctx);
      if (pinned(ctx.now)) start_retrace(ctx);
    }
    hazard_last_ = side.has_value();
    switch (phase_) {
      case Phase::back_off:
        return propose(DriveCommand::straight(back_sign_ * s_.back_off_speed_mm_s),
                       back_sign_ < 0 ? "back_off" : "push_out");
      case Phase::clear_cliff:
        return propose(DriveCommand::straight(-s_.back_off_speed_mm_s), "back_from_cliff");
      case Phase::rotate:
        return propose(DriveCommand::spin(turn_sign_ * s_.spin_speed_mm_s),
                       turn_sign_ > 0 ? "rotate_ccw" : "rotate_cw");
      case Phase::retrace:
      case Phase::idle:
        break;
    }
    if (phase_ == Phase::retrace) return retrace(ctx);
    return std::nullopt;
  }

 private:
  std::optional<Proposal> propose(DriveCommand drive, behave::Label action) {
    return Proposal{drive, action};
  }

  // A turn of a random angle in [min, max] (widened on repeats) at the spin speed takes
  // θ / ω seconds, ω = 2v / b.
  void start(Side side, const Context& ctx) {
    const bool repeat =
        ctx.now - last_end_ < seconds(s_.repeat_window_s) && last_end_ != TimePoint{};
    repeats_ = repeat ? repeats_ + 1 : 0;
    if (!repeat) {
      // Away from the side hit: a hit on the left turns clockwise.
      turn_sign_ = side == Side::left ? -1.0
                   : side == Side::right
                       ? 1.0
                       : (std::uniform_int_distribution<int>(0, 1)(ctx.rng) ? 1.0 : -1.0);
    }
    // A drop met just now close by outranks the side hit: turning towards it sweeps the
    // cliff sensors over it, and in a corner between a wall and a stair edge the robot would
    // be left with the wall behind and the drop beside, where Safe mode lets nothing move.
    if (const auto away = away_from_a_drop_near(ctx.now)) turn_sign_ = *away;
    std::uniform_real_distribution<double> angle(s_.min_turn_deg, s_.max_turn_deg);
    const double turn_deg = std::min(180.0, angle(ctx.rng) + repeats_ * s_.widen_deg);
    const double omega = behave::create2::spin_rate_rad_s(s_.spin_speed_mm_s);
    rotate_time_ = turn_time(radians(turn_deg), omega);
    // Pinned by contacts, not drops: beside a stair edge the way back may run along it.
    if (!ctx.frame.any_cliff()) note_hit(ctx.now);
    // A bump with a drop behind: turn on the spot. A drop ahead still backs off, to take
    // the cliff sensors off the edge before turning.
    if (back_sign_ < 0 && !ctx.frame.any_cliff() && a_drop_behind(ctx.now)) {
      phase_ = Phase::rotate;
      phase_end_ = ctx.now + rotate_time_;
      return;
    }
    phase_ = Phase::back_off;
    phase_end_ = ctx.now + seconds(s_.back_off_mm / s_.back_off_speed_mm_s);
  }

  void start_rotating(TimePoint now) {
    phase_ = Phase::rotate;
    phase_end_ = now + rotate_time_;
  }

  // Pinned: the last pinned_hits hits came within the window, all near here.
  bool pinned(TimePoint now) const {
    const auto n = static_cast<std::size_t>(s_.pinned_hits);
    if (hits_in_a_row_ < n) return false;
    for (std::size_t i = 0; i < n; ++i) {
      const Hit& h = hits_[(hit_count_ + hits_.size() - 1 - i) % hits_.size()];
      if (now - h.at > seconds(s_.pinned_window_s)) return false;
      if (std::hypot(h.x_mm - odometry_.x_mm(), h.y_mm - odometry_.y_mm()) > s_.pinned_radius_mm)
        return false;
    }
    return true;
  }
  void note_hit(TimePoint now) {
    hits_[hit_count_++ % hits_.size()] = {now, odometry_.x_mm(), odometry_.y_mm()};
    ++hits_in_a_row_;
  }

  void start_retrace(const Context& ctx) {
    const auto end = trail_.first_beyond(odometry_.x_mm(), odometry_.y_mm(), s_.retrace_mm);
    if (!end) return;  // the whole trail is in here: turning it is
    phase_ = Phase::retrace;
    retrace_to_ = *end;
    retrace_at_ = 0;
    phase_end_ = ctx.now + seconds(s_.retrace_s);
    hits_in_a_row_ = 0;
  }

  // Back along the trail, point by point, facing each: the way the robot came in.
  std::optional<Proposal> retrace(const Context& ctx) {
    while (retrace_at_ <= retrace_to_ && retrace_at_ < trail_.size()) {
      const auto& p = trail_.at(retrace_at_);
      if (std::hypot(p.x_mm - odometry_.x_mm(), p.y_mm - odometry_.y_mm()) > trail_reached_mm)
        break;
      ++retrace_at_;
    }
    if (retrace_at_ > retrace_to_ || retrace_at_ >= trail_.size() || ctx.now >= phase_end_) {
      phase_ = Phase::idle;
      last_end_ = ctx.now;
      trail_.clear();  // the way out is behind it now; the pocket is not the way on
      return std::nullopt;
    }
    const auto& p = trail_.at(retrace_at_);
    const double bearing = std::atan2(p.y_mm - odometry_.y_mm(), p.x_mm - odometry_.x_mm());
    const double error = behave::plugins::wrap_rad(bearing - odometry_.heading_rad());
    if (std::abs(error) > spot_turn_above_rad)
      return propose(DriveCommand::spin(error > 0 ? s_.spin_speed_mm_s : -s_.spin_speed_mm_s),
                     "retrace");
    const double omega =
        std::clamp(retrace_gain * error, -retrace_max_omega_rad_s, retrace_max_omega_rad_s);
    const double half = omega * behave::create2::wheelbase_mm / 2.0;
    return propose({s_.retrace_mm_s - half, s_.retrace_mm_s + half}, "retrace");
  }

  // Where the cliff sensors saw a drop (odometry coordinates), and when.
  void remember_drops(const behave::SensorFrame& f, TimePoint now) {
    static constexpr std::array<std::array<double, 2>, 4> at{
        {{70.0, 140.0}, {150.0, 40.0}, {150.0, -40.0}, {70.0, -140.0}}};  // L, FL, FR, R
    const std::array<bool, 4> seen{f.cliff_left, f.cliff_front_left, f.cliff_front_right,
                                   f.cliff_right};
    const double h = odometry_.heading_rad(), c = std::cos(h), sn = std::sin(h);
    for (std::size_t i = 0; i < at.size(); ++i) {
      if (!seen[i]) continue;
      drops_[drop_count_++ % drops_.size()] = {now, odometry_.x_mm() + c * at[i][0] - sn * at[i][1],
                                               odometry_.y_mm() + sn * at[i][0] + c * at[i][1]};
    }
  }
  // The turn (+1 CCW, -1 CW) that swings the nose away from a drop seen within
  // drop_memory_s and drop_memory_mm of here, if there is one.
  // Each drop seen within drop_memory_s, where it lies from the robot now: millimetres
  // ahead of the centre and to its left.
  template <class Visit>
  void for_each_recent_drop(TimePoint now, Visit visit) const {
    const double h = odometry_.heading_rad(), c = std::cos(h), sn = std::sin(h);
    for (std::size_t i = 0; i < std::min(drop_count_, drops_.size()); ++i) {
      const Hit& d = drops_[i];
      if (now - d.at > seconds(s_.drop_memory_s)) continue;
      const double dx = d.x_mm - odometry_.x_mm(), dy = d.y_mm - odometry_.y_mm();
      visit(c * dx + sn * dy, c * dy - sn * dx);
    }
  }

  std::optional<double> away_from_a_drop_near(TimePoint now) const {
    double nearest = s_.drop_memory_mm;
    std::optional<double> away;
    for_each_recent_drop(now, [&](double ahead_mm, double left_mm) {
      const double distance = std::hypot(ahead_mm, left_mm);
      if (distance >= nearest) return;
      nearest = distance;
      away = left_mm > 0 ? -1.0 : 1.0;
    });
    return away;
  }

  // A drop seen within drop_memory_s in the strip the body would sweep backing off: behind
  // the centre, within the body's half-width of its line, and within reach of the back.
  bool a_drop_behind(TimePoint now) const {
    const double half_width_mm = behave::create2::body_diameter_with_bumper_mm / 2.0;
    const double reach_mm = half_width_mm + s_.back_off_mm + drop_margin_mm;
    bool behind = false;
    for_each_recent_drop(now, [&](double ahead_mm, double left_mm) {
      behind =
          behind || (ahead_mm < 0 && -ahead_mm < reach_mm && std::abs(left_mm) < half_width_mm);
    });
    return behind;
  }

  struct Hit {
    TimePoint at{};
    double x_mm = 0.0, y_mm = 0.0;
  };
  std::array<Hit, 8> drops_{};
  std::size_t drop_count_ = 0;

  Settings s_;
  behave::EncoderOdometry odometry_;
  behave::plugins::Trail trail_;
  std::array<Hit, 8> hits_{};
  std::size_t hit_count_ = 0;
  std::size_t hits_in_a_row_ = 0;  // since the last retrace
  std::size_t retrace_to_ = 0, retrace_at_ = 0;
  Phase phase_ = Phase::idle;
  TimePoint phase_end_{};
  TimePoint last_end_{};
  nanoseconds rotate_time_{0};
  double clear_from_mm_ = 0.0;  // odometry's distance driven when backing from a cliff began
  double turn_sign_ = 1.0;
  int repeats_ = 0;
  bool hazard_last_ = false;
  double back_sign_ = -1.0;  // -1 backs off; +1 pushes out forwards when pinched
};

}  // namespace

BEHAVE_PLUGIN(ObstacleAvoidance, "obstacle_avoidance",
              "back off and rotate away from bumps and cliffs; hold on a wheel drop")
