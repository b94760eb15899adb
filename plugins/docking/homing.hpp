#pragma once
// The `homing` docking strategy, written because the original table cannot line the robot
// up with the contacts: face the dock's emitter with the two side receivers (both see it
// when it is within about ±15° ahead), then drive at it while the omni receiver's colour
// steers onto the centre strip (only red: the robot is on the dock's left, so it arcs to its
// own left; only green: to its right). A bump backs off and starts again.
#include <chrono>
#include <optional>

#include "behave/behaviour.hpp"

namespace behave::plugins {

struct HomingSettings {
  double approach_mm_s = 100.0;  // forward_mm_s
  double close_mm_s = 50.0;      // close_forward_mm_s: inside the force field
  double back_mm_s = 100.0;      // back_mm_s
  double turn_mm_s = 40.0;       // rotate_mm_s: each wheel when turning to face the dock
  double lateral_rad_s = 0.3;    // lateral_rad_s: arc rate towards the centre strip
  double back_off_s = 3.0;       // back_off_s: long enough for the arc to correct the line
  double lost_after_s = 1.0;     // lost_after_s: no IR this long ends the attempt
};

class Homing {
 public:
  explicit Homing(HomingSettings s = {}) : s_(s) {}

  std::optional<Proposal> step(const Context& ctx) {
    const auto& f = ctx.frame;
    if (f.is_charging()) return Proposal{DriveCommand::stop(), "charging", false};
    if (ctx.now < back_until_)
      return Proposal{DriveCommand::straight(-s_.back_mm_s), "drive_back", true};
    const DockBeams left = f.ir_left.dock(), right = f.ir_right.dock(), omni = f.ir_omni.dock();
    const bool seen = left.any() || right.any() || omni.any();
    if (seen) last_seen_ = ctx.now;
    if (!seen) {
      // A dropped character or two keeps the last command; a real loss ends the attempt.
      if (!active_ || ctx.now - last_seen_ > seconds(s_.lost_after_s)) {
        active_ = false;
        return std::nullopt;
      }
      return last_;
    }
    active_ = true;
    if (f.any_bump()) {
      back_until_ = ctx.now + seconds(s_.back_off_s);
      return remember({DriveCommand::straight(-s_.back_mm_s), "drive_back", true});
    }
    if (!left.any() && !right.any())
      return remember({DriveCommand::spin(s_.turn_mm_s), "search_dock", false});
    // Which way the emitter lies: seen by one side receiver only, it is off to that side.
    const double heading = left.any() && !right.any()   ? 1.0
                           : right.any() && !left.any() ? -1.0
                                                        : 0.0;
    const bool close = left.force_field || right.force_field || omni.force_field;
    // Far out, turn on the spot to face it. Close in, the side receivers are too far apart to
    // see the emitter both at once (parallax), so keep rolling and steer instead.
    if (!close && heading != 0) {
      return remember({DriveCommand::spin(heading * s_.turn_mm_s),
                       heading > 0 ? "face_dock_ccw" : "face_dock_cw", false});
    }
    const double lateral = omni.red_buoy && !omni.green_buoy   ? 1.0
                           : omni.green_buoy && !omni.red_buoy ? -1.0
                                                               : 0.0;
    const double v = close ? s_.close_mm_s : s_.approach_mm_s;
    const double omega = lateral * s_.lateral_rad_s + heading * s_.lateral_rad_s * 0.5;
    const double half = omega * 235.0 / 2.0;
    return remember({DriveCommand{v - half, v + half},
                     lateral == 0 ? "home_on_centre" : "home_to_centre", false});
  }

  void reset() {
    active_ = false;
    back_until_ = {};
  }

 private:
  static std::chrono::nanoseconds seconds(double s) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
  }
  std::optional<Proposal> remember(Proposal p) {
    last_ = p;
    return p;
  }

  HomingSettings s_;
  bool active_ = false;
  TimePoint last_seen_{};
  TimePoint back_until_{};
  std::optional<Proposal> last_;
};

}  // namespace behave::plugins
