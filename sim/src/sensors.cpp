// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/sensors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace behave::sim {
namespace {

constexpr double pi = std::numbers::pi;
// Cliff sensor positions, robot frame, mm (create2-oi.md §7 ⚠): L, FL, FR, R.
const std::array<Vec2, 4> cliff_sensor_mm{Vec2(70, 140), Vec2(150, 40), Vec2(150, -40),
                                          Vec2(70, -140)};

bool chance(std::mt19937_64& rng, double probability) {
  if (probability <= 0) return false;
  return std::uniform_real_distribution<double>(0, 1)(rng) < probability;
}

}  // namespace

std::uint16_t clamp_signal(double value) {
  if (!(value > 0.0)) return 0;  // not "value <= 0": NaN reads 0 too
  if (value >= 4095.0) return 4095;
  const auto whole = static_cast<std::uint16_t>(value);  // truncated; value - whole is exact
  return value - whole >= 0.5 ? static_cast<std::uint16_t>(whole + 1) : whole;
}

std::array<double, 6> light_bump_yaws_rad(const LightBumpModel& m) {
  const auto r = degrees_to_radians;
  return {r(m.yaw_left_deg),         r(m.yaw_front_left_deg),  r(m.yaw_centre_left_deg),
          -r(m.yaw_centre_left_deg), -r(m.yaw_front_left_deg), -r(m.yaw_left_deg)};
}

LightBumpHits light_bump_hits(const World& world, const RobotBody& body) {
  const auto& m = world.light_bumps;
  LightBumpHits hits;
  // Every edge further than a ray reaches: nothing to see, and nothing to cast.
  if (body.clearance_at_least_mm() > robot_radius_mm + m.range_mm + 1.0) return hits;
  const auto yaws = light_bump_yaws_rad(m);
  const PlacedFrame frame = body.pose().placed();
  for (std::size_t i = 0; i < yaws.size(); ++i) {
    const Vec2 origin = frame.to_world(unit_vector(yaws[i]) * (robot_radius_mm - 5.0));
    const Vec2 direction = unit_vector(body.pose().heading_rad + yaws[i]);
    hits.distance_mm[i] = ray_distance(origin, direction, body.solid_segments(), m.range_mm);
  }
  return hits;
}

LightBumpReading light_bumps_from(const World& world, const LightBumpHits& hits,
                                  std::mt19937_64& rng) {
  const auto& m = world.light_bumps;
  LightBumpReading out;
  std::normal_distribution<double> noise(0.0, std::max(world.noise.light_bump_sd, 1e-9));
  for (std::size_t i = 0; i < hits.distance_mm.size(); ++i) {
    const auto& hit = hits.distance_mm[i];
    out.distance_mm[i] = hit ? std::max(0.0, *hit - 5.0) : std::numeric_limits<double>::infinity();
    double signal = 0.0;
    if (hit) {
      const double ratio = out.distance_mm[i] / m.half_signal_mm;
      signal = m.peak_signal / (1.0 + ratio * ratio);
    }
    if (world.noise.light_bump_sd > 0 && signal > 0) signal += noise(rng);  // a miss draws none
    out.signal[i] = clamp_signal(signal);
    out.detected[i] = out.signal[i] >= m.detect_signal;
  }
  return out;
}

LightBumpReading read_light_bumps(const World& world, const RobotBody& body, std::mt19937_64& rng) {
  return light_bumps_from(world, light_bump_hits(world, body), rng);
}

CliffReading read_cliffs(const World& world, const Pose& pose, std::mt19937_64& rng) {
  CliffReading out;
  std::normal_distribution<double> noise(0.0, std::max(world.noise.cliff_signal_sd, 1e-9));
  std::array<Vec2, cliff_sensor_mm.size()> at;
  bool placed = false;
  // Read every millisecond: only a region whose bounding box the robot is over (its cliff
  // sensors are all within its radius) is tested, which is nearly none nearly always, and
  // only then are the sensors placed (a sine and a cosine).
  const auto over = [&](const std::vector<Polygon>& regions, std::array<bool, 4>& flags) {
    for (const auto& c : regions) {
      if (!near_bounding_box(c.points, pose.position_mm, robot_radius_mm)) continue;
      if (!placed) {
        const PlacedFrame frame = pose.placed();
        for (std::size_t i = 0; i < at.size(); ++i)
          at[i] = frame.to_world(cliff_sensor_mm[i]);
        placed = true;
      }
      for (std::size_t i = 0; i < at.size(); ++i)
        flags[i] = flags[i] || inside_polygon(c.points, at[i]);
    }
  };
  std::array<bool, 4> dark{};
  over(world.cliffs, out.cliff);
  over(world.dark_floors, dark);
  for (std::size_t i = 0; i < at.size(); ++i) {
    double signal = out.cliff[i] ? world.cliff_drop_signal
                    : dark[i]    ? world.cliff_dark_floor_signal
                                 : world.cliff_floor_signal;
    out.cliff[i] = out.cliff[i] || dark[i];  // the sensor cannot tell dark from deep
    if (world.noise.cliff_signal_sd > 0) signal += noise(rng);
    out.signal[i] = clamp_signal(signal);
  }
  return out;
}

bool wheel_dropped(const World& world, const RobotBody& body, bool left_wheel) {
  if (body.lifted() || body.fell() || body.wheel_hanging(left_wheel)) return true;
  if (world.wheel_drop_regions.empty()) return false;
  const double y = (left_wheel ? 1.0 : -1.0) * create2::wheelbase_mm / 2.0;
  const Vec2 wheel = body.pose().to_world(Vec2(0, y));
  return std::any_of(world.wheel_drop_regions.begin(), world.wheel_drop_regions.end(),
                     [&](const Polygon& r) { return inside_polygon(r.points, wheel); });
}

namespace {

// The red and green lobes at a bearing from the dock's heading (CCW: the dock's left).
DockBeams buoys_at(const DockModel& dock, double bearing) {
  const double half_overlap = degrees_to_radians(dock.buoy_overlap_deg) / 2.0;
  const double lobe = degrees_to_radians(dock.buoy_lobe_deg);
  DockBeams beams;
  // From the dock looking out, red is on its left (positive bearing), green on its right.
  beams.red_buoy = bearing >= -half_overlap && bearing <= lobe - half_overlap;
  beams.green_buoy = bearing <= half_overlap && bearing >= -(lobe - half_overlap);
  return beams;
}

// Pulled 1 mm from `at` towards `from`: a line of sight that ends on a reflecting segment
// must not count that segment as in the way.
Vec2 short_of(const Vec2& at, const Vec2& from) {
  const Vec2 d = from - at;
  return d.norm() > 1.0 ? Vec2(at + d / d.norm()) : at;
}

Vec2 emitter_of(const DockModel& dock) {
  return dock.pose.position_mm + dock.pose.forward() * (dock.body_depth_mm + 1.0);
}

// The buoys seen in a mirror: the beam off one wall or furniture edge into the receiver. The
// mirror image of the emitter across the segment's line, with its heading mirrored too (a
// mirror swaps left and right, so red and green change sides).
DockBeams reflected_buoys(const DockModel& dock, const DockOptics& optics, const Vec2& position,
                          double facing_rad, double fov_rad, double reach_mm) {
  DockBeams seen;
  const Vec2& emitter = optics.emitter_mm;
  for (const auto& m : optics.mirrors) {
    const Vec2& d = m.along;
    const Vec2 from_a = position - m.segment.a;
    const double emitter_side = m.emitter_side_mm,
                 receiver_side = d.x() * from_a.y() - d.y() * from_a.x();
    if (emitter_side * receiver_side <= 0) continue;  // a mirror reflects only on its own side
    const Vec2 path = position - m.image_mm;
    if (path.norm() > reach_mm) continue;
    // Where the bounced path meets the segment's line, and whether that is on the segment.
    const double t = emitter_side / (emitter_side + receiver_side);
    const Vec2 bounce = m.image_mm + path * t;
    const double on = (bounce - m.segment.a).dot(d);
    if (on < 0 || on > m.length_mm) continue;
    const Vec2 to_bounce = bounce - position;
    const double look = wrap_angle(std::atan2(to_bounce.y(), to_bounce.x()) - facing_rad);
    if (std::abs(look) > fov_rad / 2.0 && fov_rad < 2.0 * pi) continue;
    const double bearing_in_image =
        wrap_angle(std::atan2(path.y(), path.x()) - m.image_heading_rad);
    const DockBeams lobes = buoys_at(dock, -bearing_in_image);
    if (!lobes.red_buoy && !lobes.green_buoy) continue;
    if (seen.red_buoy >= lobes.red_buoy && seen.green_buoy >= lobes.green_buoy) continue;
    if (blocked(emitter, short_of(bounce, emitter), optics.occluders) ||
        blocked(short_of(bounce, position), position, optics.occluders))
      continue;
    seen.red_buoy = seen.red_buoy || lobes.red_buoy;
    seen.green_buoy = seen.green_buoy || lobes.green_buoy;
  }
  return seen;
}

}  // namespace

DockOptics dock_optics(const World& world) {
  DockOptics optics;
  optics.occluders = wall_and_obstacle_segments(world);
  if (!world.has_dock) return optics;
  const auto& dock = world.dock;
  optics.emitter_mm = emitter_of(dock);
  const Vec2& emitter = optics.emitter_mm;
  const Vec2 forward = dock.pose.forward();
  for (const auto& s : optics.occluders) {
    const Vec2 along = s.b - s.a;
    const double length = along.norm();
    if (length < 1.0) continue;
    const Vec2 d = along / length;
    DockMirror m{s, d, length, d.x() * (emitter - s.a).y() - d.y() * (emitter - s.a).x()};
    if (m.emitter_side_mm == 0) continue;  // the emitter on its line: nothing to reflect
    m.image_mm = s.a + 2.0 * (emitter - s.a).dot(d) * d - (emitter - s.a);
    const Vec2 image_forward = 2.0 * forward.dot(d) * d - forward;
    m.image_heading_rad = std::atan2(image_forward.y(), image_forward.x());
    optics.mirrors.push_back(m);
  }
  return optics;
}

DockBeams beams_at(const World& world, const DockOptics& optics, const Vec2& position,
                   double facing_rad, double fov_rad, double range_scale) {
  if (!world.has_dock) return {};
  const auto& dock = world.dock;
  const Vec2& emitter = optics.emitter_mm;
  const Vec2 from_dock = position - emitter;
  const double distance = from_dock.norm();
  const Vec2 to_dock = -from_dock;
  // Out of reach of every beam: nothing to see (and no occlusion test, the costly part).
  const double reflected_reach = dock.buoy_range_mm * dock.reflection_range_scale * range_scale;
  if (distance > std::max({dock.buoy_range_mm, dock.force_field_radius_mm}) * range_scale)
    return {};
  DockBeams beams;
  // A bounced path is longer than the direct one: within its reach, look in the mirrors.
  if (distance <= reflected_reach)
    beams = reflected_buoys(dock, optics, position, facing_rad, fov_rad, reflected_reach);
  const double look = wrap_angle(std::atan2(to_dock.y(), to_dock.x()) - facing_rad);
  if (std::abs(look) > fov_rad / 2.0 && fov_rad < 2.0 * pi) return beams;
  if (blocked(position, emitter, optics.occluders)) return beams;
  const double bearing =
      wrap_angle(std::atan2(from_dock.y(), from_dock.x()) - dock.pose.heading_rad);
  if (distance <= dock.buoy_range_mm * range_scale) {
    const DockBeams direct = buoys_at(dock, bearing);
    beams.red_buoy = beams.red_buoy || direct.red_buoy;
    beams.green_buoy = beams.green_buoy || direct.green_buoy;
  }
  beams.force_field =
      distance <= dock.force_field_radius_mm * range_scale && std::abs(bearing) < pi / 2.0;
  return beams;
}

IrBeams ir_beams_at(const World& world, const Pose& pose, const DockOptics& optics) {
  if (!world.has_dock) return {};
  const auto& r = world.receivers;
  const double side_yaw = degrees_to_radians(r.side_yaw_deg);
  const double side_fov = degrees_to_radians(r.side_fov_deg);
  IrBeams beams;
  beams.omni = beams_at(world, optics, pose.to_world(Vec2(r.omni_forward_mm, 0)), pose.heading_rad,
                        degrees_to_radians(r.omni_fov_deg), 1.0);
  const Vec2 left_at = pose.to_world(unit_vector(side_yaw) * robot_radius_mm);
  const Vec2 right_at = pose.to_world(unit_vector(-side_yaw) * robot_radius_mm);
  beams.left =
      beams_at(world, optics, left_at, pose.heading_rad + side_yaw, side_fov, r.side_range_scale);
  beams.right =
      beams_at(world, optics, right_at, pose.heading_rad - side_yaw, side_fov, r.side_range_scale);
  return beams;
}

IrReading receive_ir(const World& world, const IrBeams& beams, std::mt19937_64& rng) {
  if (!world.has_dock) return {};
  // A flickering beam is missed by every receiver in the same frame.
  const double flicker = world.dock.beam_flicker;
  const bool red_off = chance(rng, flicker), green_off = chance(rng, flicker),
             field_off = chance(rng, flicker);
  const auto receive = [&](DockBeams seen) {
    seen.red_buoy = seen.red_buoy && !red_off;
    seen.green_buoy = seen.green_buoy && !green_off;
    seen.force_field = seen.force_field && !field_off;
    return chance(rng, world.noise.ir_dropout) ? IrCharacter{} : home_base_character(seen);
  };
  IrReading out;
  out.omni = receive(beams.omni);
  out.left = receive(beams.left);
  out.right = receive(beams.right);
  return out;
}

IrReading read_ir(const World& world, const RobotBody& body, const DockOptics& optics,
                  std::mt19937_64& rng) {
  return receive_ir(world, ir_beams_at(world, body.pose(), optics), rng);
}

Pose docked_pose(const DockModel& dock) {
  // The contacts engage 10 mm before the bumper would touch the dock's body.
  const double along = dock.body_depth_mm + robot_radius_mm + 10.0;
  return {dock.pose.position_mm + dock.pose.forward() * along,
          wrap_angle(dock.pose.heading_rad + pi)};
}

DockSeat dock_seat(const DockModel& dock) {
  return {docked_pose(dock), dock.pose.forward()};
}

DockContact read_dock_contact(const World& world, const DockSeat& seat, const Pose& pose) {
  if (!world.has_dock) return {};
  const auto& dock = world.dock;
  // Read every millisecond: far from the dock (the contacts engage within a few cm of the
  // docked pose, `reach` from the dock's centre) there is nothing to place.
  const double reach = dock.body_depth_mm + robot_radius_mm + 10.0 + 15.0 + dock.contact_lateral_mm;
  if ((pose.position_mm - dock.pose.position_mm).squaredNorm() > (reach + 1.0) * (reach + 1.0))
    return {};
  const Pose& docked = seat.docked;
  const Vec2 offset = pose.position_mm - docked.position_mm;
  const Vec2& out = seat.out_of_dock;
  const double along = offset.dot(out);  // positive: further from the dock
  const double lateral = offset.dot(Vec2(-out.y(), out.x()));
  const double heading_error = std::abs(wrap_angle(pose.heading_rad - docked.heading_rad));
  return {along <= 15.0 && along >= -12.0 && std::abs(lateral) <= dock.contact_lateral_mm &&
          heading_error <= degrees_to_radians(dock.contact_heading_deg)};
}

DockContact read_dock_contact(const World& world, const Pose& pose) {
  return read_dock_contact(world, dock_seat(world.dock), pose);
}

}  // namespace behave::sim
