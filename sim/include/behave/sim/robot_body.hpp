// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
#include <limits>
// The Create 2's body in the world: differential-drive kinematics with acceleration-limited
// wheels, collisions that stop it at walls, obstacles and the dock, and the bumper.
#include <random>
#include <vector>

#include "behave/geometry.hpp"
#include "behave/sim/world.hpp"

namespace behave::sim {

inline constexpr double robot_radius_mm = create2::body_diameter_with_bumper_mm / 2.0;

struct Bumper {
  bool left = false;
  bool right = false;
};

class RobotBody {
 public:
  RobotBody(const World& world, Pose start);

  // What the OI asks of the wheels; the wheels reach it at the world's acceleration limit.
  void set_wheel_targets(double left_mm_s, double right_mm_s);
  void step(double dt_s, std::mt19937_64& rng);

  // The world lifts (or drops) the robot: both wheels hang, nothing moves.
  void set_lifted(bool lifted) { lifted_ = lifted; }
  bool lifted() const { return lifted_; }

  const Pose& pose() const { return pose_; }
  double left_mm_s() const { return left_mm_s_; }
  double right_mm_s() const { return right_mm_s_; }
  double target_left_mm_s() const { return target_left_; }
  double target_right_mm_s() const { return target_right_; }
  const Bumper& bumper() const { return bumper_; }
  bool fell() const { return fell_; }  // its centre, or a wheel well over, past a drop's edge
  // A drive wheel just over a drop's edge: it hangs (its drop switch open).
  bool wheel_hanging(bool left_wheel) const { return left_wheel ? hanging_left_ : hanging_right_; }
  bool blocked() const { return blocked_; }

  // Wheel travel in mm since the last call, as the wheels turned (for the encoders).
  double take_left_travel_mm();
  double take_right_travel_mm();

  const std::vector<Segment>& solid_segments() const { return solid_; }
  // From the centre to the nearest solid edge, at least (a lower bound kept every step).
  double clearance_at_least_mm() const { return clearance_mm_; }

 private:
  void update_bumper();
  double push_mm_s(const Vec2& towards) const;
  bool behind_bumper(const Vec2& towards) const;
  double ground_speed_factor(bool left_wheel) const;
  struct Nearest {
    double distance_mm = std::numeric_limits<double>::infinity();
    Vec2 away = Vec2::Zero();  // unit vector from the nearest solid point towards p
  };
  Nearest nearest_solid(const Vec2& p) const;
  double nearest_solid_mm(const Vec2& p) const;
  void check_cliffs_and_bumper();

  const World& world_;
  std::vector<Segment> solid_;
  Pose pose_;
  double clearance_mm_;  // from the centre to the nearest solid edge (at least this)
  double left_mm_s_ = 0, right_mm_s_ = 0;
  double target_left_ = 0, target_right_ = 0;
  double left_travel_ = 0, right_travel_ = 0;
  Bumper bumper_;
  bool lifted_ = false;
  bool fell_ = false;
  bool hanging_left_ = false, hanging_right_ = false;
  bool blocked_ = false;
};

// Walls and the edges of obstacles that block IR: what hides the dock's beams.
std::vector<Segment> wall_and_obstacle_segments(const World& world);

// Walls, the edges of obstacles that block the body, and the dock's body: everything the
// robot cannot drive through (and its light bumps see).
std::vector<Segment> solid_segments(const World& world);

// The dock's body, a rectangle in front of the wall.
Polygon dock_body(const DockModel& dock);

}  // namespace behave::sim
