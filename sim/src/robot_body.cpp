// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/robot_body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace behave::sim {

Polygon dock_body(const DockModel& dock) {
  const Vec2 out = dock.pose.forward();
  const Vec2 side(-out.y(), out.x());
  const Vec2 c = dock.pose.position_mm;
  const double w = dock.body_width_mm / 2.0;
  return {{c + side * w, c + side * w + out * dock.body_depth_mm,
           c - side * w + out * dock.body_depth_mm, c - side * w}};
}

namespace {

// Walls, and the obstacles `counts` says yes to.
template <class Counts>
std::vector<Segment> walls_and(const World& world, Counts counts) {
  std::vector<Segment> out;
  for (const auto& wall : world.walls) {
    auto e = edges(wall.points, false);
    out.insert(out.end(), e.begin(), e.end());
  }
  for (const auto& obstacle : world.obstacles) {
    if (!counts(obstacle)) continue;
    auto e = edges(obstacle.points, true);
    out.insert(out.end(), e.begin(), e.end());
  }
  return out;
}

}  // namespace

std::vector<Segment> wall_and_obstacle_segments(const World& world) {
  return walls_and(world, [](const Obstacle& o) { return o.blocks_ir; });
}

std::vector<Segment> solid_segments(const World& world) {
  auto out = walls_and(world, [](const Obstacle& o) { return o.blocks_body; });
  if (world.has_dock) {
    const auto body = dock_body(world.dock);
    auto e = edges(body.points, true);
    out.insert(out.end(), e.begin(), e.end());
  }
  return out;
}

RobotBody::RobotBody(const World& world, Pose start)
    : world_(world),
      solid_(sim::solid_segments(world)),
      pose_(start),
      clearance_mm_(nearest_solid_mm(start.position_mm)) {}

void RobotBody::set_wheel_targets(double left_mm_s, double right_mm_s) {
  target_left_ = left_mm_s;
  target_right_ = right_mm_s;
}

RobotBody::Nearest RobotBody::nearest_solid(const Vec2& p) const {
  Nearest n;
  for (const auto& s : solid_) {
    const Vec2 away = p - closest_point(s, p);
    const double d = away.norm();
    if (d < n.distance_mm) {
      n.distance_mm = d;
      n.away = d > 0 ? Vec2(away / d) : Vec2::Zero();
    }
  }
  return n;
}

double RobotBody::nearest_solid_mm(const Vec2& p) const {
  return nearest_solid(p).distance_mm;
}

double RobotBody::take_left_travel_mm() {
  return std::exchange(left_travel_, 0.0);
}
double RobotBody::take_right_travel_mm() {
  return std::exchange(right_travel_, 0.0);
}

void RobotBody::step(double dt_s, std::mt19937_64& rng) {
  const double max_change = world_.max_acceleration_mm_s2 * dt_s;
  const auto approach = [&](double current, double target) {
    return current + std::clamp(target - current, -max_change, max_change);
  };
  left_mm_s_ = approach(left_mm_s_, target_left_);
  right_mm_s_ = approach(right_mm_s_, target_right_);
  // The wheels turn even when the body cannot move (lifted, or pushing a wall).
  left_travel_ += left_mm_s_ * dt_s;
  right_travel_ += right_mm_s_ * dt_s;
  if (lifted_ || fell_) {
    update_bumper();
    return;
  }
  double left = left_mm_s_ * ground_speed_factor(true),
         right = right_mm_s_ * ground_speed_factor(false);
  if (world_.noise.wheel_slip_sd > 0) {
    std::normal_distribution<double> slip(1.0, world_.noise.wheel_slip_sd);
    left *= slip(rng);
    right *= slip(rng);
  }
  const double v = (left + right) / 2.0;
  const double omega = (right - left) / create2::wheelbase_mm;
  const double mid_heading = pose_.heading_rad + omega * dt_s / 2.0;
  const Vec2 step = unit_vector(mid_heading) * (v * dt_s);
  pose_.heading_rad = wrap_angle(pose_.heading_rad + omega * dt_s);
  // Moving away from a wall it touches is allowed; moving into one is not, but the part of
  // the motion along the wall is: the bumper slides, as the real robot's does.
  const auto allowed = [&](double clearance) {
    return clearance >= robot_radius_mm || clearance >= clearance_mm_;
  };
  // Far from everything the step cannot reach a wall: keep a lower bound on the clearance
  // instead of measuring it every millisecond (the measurement is most of the physics' cost).
  const double step_mm = step.norm();
  if (clearance_mm_ - step_mm > robot_radius_mm + 2.0) {
    pose_.position_mm += step;
    clearance_mm_ -= step_mm;
    blocked_ = false;
    check_cliffs_and_bumper();
    return;
  }
  const Nearest at_next = nearest_solid(pose_.position_mm + step);
  Vec2 moved = step;
  double clearance_next = at_next.distance_mm;
  if (!allowed(clearance_next)) {
    const double into = step.dot(at_next.away);
    // The bumper's shell slides freely along what it meets; the bare back drags (Coulomb
    // friction: the slide loses rear_friction times the push into the wall).
    moved = step;
    if (into < 0) {
      Vec2 along = step - into * at_next.away;
      if (behind_bumper(-at_next.away) && along.norm() > 0) {
        const double kept = std::max(0.0, along.norm() + world_.bumper.rear_friction * into);
        along *= kept / along.norm();
      }
      moved = along;
    }
    clearance_next = nearest_solid_mm(pose_.position_mm + moved);
  }
  const bool moves = allowed(clearance_next);
  blocked_ = !moves || moved.norm() < 0.5 * step.norm();
  if (moves) {
    pose_.position_mm += moved;
    clearance_mm_ = clearance_next;
  }
  check_cliffs_and_bumper();
}

bool RobotBody::behind_bumper(const Vec2& towards) const {
  const double angle = wrap_angle(std::atan2(towards.y(), towards.x()) - pose_.heading_rad);
  return std::abs(angle) > degrees_to_radians(world_.bumper.side_to_deg);
}

// A wheel on a rug or a threshold strip covers less ground than it turns.
double RobotBody::ground_speed_factor(bool left_wheel) const {
  if (world_.floor_patches.empty()) return 1.0;
  const double y = (left_wheel ? 1.0 : -1.0) * create2::wheelbase_mm / 2.0;
  const Vec2 wheel = pose_.to_world(Vec2(0, y));
  double factor = 1.0;
  for (const auto& patch : world_.floor_patches) {
    if (near_bounding_box(patch.points, wheel, 0.0) && inside_polygon(patch.points, wheel))
      factor = std::min(factor, patch.speed_factor);
  }
  return factor;
}

namespace {

// How far inside the region p is: its distance to the nearest edge (p inside it).
double depth_inside(const Polygon& region, const Vec2& p) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& e : edges(region.points, true))
    nearest = std::min(nearest, (closest_point(e, p) - p).norm());
  return nearest;
}

}  // namespace

// Over a drop the robot falls: its centre, or a drive wheel well over the edge (the wheels
// are at its sides, behind the cliff sensors), which tips it over. A wheel just over the
// edge hangs there: its drop switch opens and the robot rests on the edge.
void RobotBody::check_cliffs_and_bumper() {
  const double half_track = create2::wheelbase_mm / 2.0;
  hanging_left_ = hanging_right_ = false;
  for (const auto& cliff : world_.cliffs) {
    if (!near_bounding_box(cliff.points, pose_.position_mm, half_track)) continue;
    if (inside_polygon(cliff.points, pose_.position_mm)) fell_ = true;
    if (!world_.wheel_over_edge_falls) continue;
    for (const bool left : {true, false}) {
      const Vec2 wheel = pose_.to_world(Vec2(0, (left ? 1.0 : -1.0) * half_track));
      if (!inside_polygon(cliff.points, wheel)) continue;
      (left ? hanging_left_ : hanging_right_) = true;
      if (depth_inside(cliff, wheel) > world_.wheel_tip_mm) fell_ = true;
    }
  }
  update_bumper();
}

// Speed at which the bumper's point facing `towards` (unit) moves into what is there.
double RobotBody::push_mm_s(const Vec2& towards) const {
  const double v = (left_mm_s_ + right_mm_s_) / 2.0;
  const double omega = (right_mm_s_ - left_mm_s_) / create2::wheelbase_mm;
  const Vec2 r = towards * robot_radius_mm;
  const Vec2 point_velocity = pose_.forward() * v + Vec2(-r.y(), r.x()) * omega;
  return point_velocity.dot(towards);
}

void RobotBody::update_bumper() {
  bumper_ = {};
  const double touch = robot_radius_mm + 1.0;
  if (clearance_mm_ > touch) return;
  const double both = degrees_to_radians(world_.bumper.both_within_deg);
  const double side = degrees_to_radians(world_.bumper.side_to_deg);
  for (const auto& s : solid_) {
    const Vec2 contact = closest_point(s, pose_.position_mm);
    const Vec2 towards = contact - pose_.position_mm;
    if (towards.norm() > touch) continue;
    // Touching is not pressing: the shell must be pushed into the contact.
    if (towards.norm() > 0 && push_mm_s(towards / towards.norm()) < world_.bumper.press_mm_s)
      continue;
    const double angle = wrap_angle(std::atan2(towards.y(), towards.x()) - pose_.heading_rad);
    if (std::abs(angle) <= both) {
      bumper_.left = bumper_.right = true;
    } else if (angle > 0 && angle <= side) {
      bumper_.left = true;
    } else if (angle < 0 && angle >= -side) {
      bumper_.right = true;
    }
  }
}

}  // namespace behave::sim
