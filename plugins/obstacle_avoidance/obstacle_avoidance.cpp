// Obstacle avoidance: on a bump or a cliff, back off and rotate away from the side hit for a
// random time between bounds derived from in-place rotation kinematics (ω = 2v/b); on a
// wheel drop, stop and hold until the wheels are down. Repeated hits soon after one another
// keep the turning direction and widen the turn, so an acute corner cannot trap the robot
// between turning clockwise and counter-clockwise.
#include <algorithm>
#include <numbers>

#include "../common/units.hpp"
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
enum class Phase { idle, back_off, rotate };

struct Settings {
  double back_off_speed_mm_s = 100.0;  // back_off_speed_mm_s
  double back_off_mm = 40.0;           // back_off_mm: how far to reverse first
  double spin_speed_mm_s = 150.0;      // spin_speed_mm_s: each wheel while rotating
  double min_turn_deg = 45.0;          // min_turn_deg, max_turn_deg: the random turn's bounds
  double max_turn_deg = 135.0;
  double widen_deg = 45.0;       // widen_deg: added per repeated hit, up to 180
  double repeat_window_s = 3.0;  // repeat_window_s: a hit this soon after the last repeats
};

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
    const auto side = hazard_side(ctx.frame);
    if (phase_ == Phase::back_off && ctx.now >= phase_end_) {
      // Still pressed after backing off: pinched (a wedge narrower behind than ahead), so
      // the next back-off goes the other way.
      if (side) back_sign_ = -back_sign_;
      phase_ = Phase::rotate;
      phase_end_ = ctx.now + rotate_time_;
    }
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
    }
    hazard_last_ = side.has_value();
    switch (phase_) {
      case Phase::back_off:
        return propose(DriveCommand::straight(back_sign_ * s_.back_off_speed_mm_s),
                       back_sign_ < 0 ? "back_off" : "push_out");
      case Phase::rotate:
        return propose(DriveCommand::spin(turn_sign_ * s_.spin_speed_mm_s),
                       turn_sign_ > 0 ? "rotate_ccw" : "rotate_cw");
      case Phase::idle:
        break;
    }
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
    std::uniform_real_distribution<double> angle(s_.min_turn_deg, s_.max_turn_deg);
    const double turn_deg = std::min(180.0, angle(ctx.rng) + repeats_ * s_.widen_deg);
    const double omega = behave::create2::spin_rate_rad_s(s_.spin_speed_mm_s);
    rotate_time_ = turn_time(radians(turn_deg), omega);
    phase_ = Phase::back_off;
    phase_end_ = ctx.now + seconds(s_.back_off_mm / s_.back_off_speed_mm_s);
  }

  Settings s_;
  Phase phase_ = Phase::idle;
  TimePoint phase_end_{};
  TimePoint last_end_{};
  nanoseconds rotate_time_{0};
  double turn_sign_ = 1.0;
  int repeats_ = 0;
  bool hazard_last_ = false;
  double back_sign_ = -1.0;  // -1 backs off; +1 pushes out forwards when pinched
};

}  // namespace

BEHAVE_PLUGIN(ObstacleAvoidance, "obstacle_avoidance",
              "back off and rotate away from bumps and cliffs; hold on a wheel drop")
