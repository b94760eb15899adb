// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Plane geometry for the simulated world, in millimetres (x east, y north, angles CCW).
#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

namespace behave::sim {

using Vec2 = Eigen::Vector2d;

struct Segment {
  Vec2 a;
  Vec2 b;
};

// A pose with its heading's sine and cosine worked out once, for many transforms.
struct PlacedFrame {
  Vec2 origin_mm;
  double cos_heading;
  double sin_heading;
  // A point given in the robot's frame (x forward, y left), in world coordinates.
  Vec2 to_world(const Vec2& local_mm) const {
    return origin_mm + Vec2(cos_heading * local_mm.x() - sin_heading * local_mm.y(),
                            sin_heading * local_mm.x() + cos_heading * local_mm.y());
  }
};

struct Pose {
  Vec2 position_mm = Vec2::Zero();
  double heading_rad = 0.0;  // CCW from +x

  Vec2 forward() const;
  PlacedFrame placed() const;
  Vec2 to_world(const Vec2& local_mm) const { return placed().to_world(local_mm); }
};

Vec2 unit_vector(double angle_rad);
double wrap_angle(double angle_rad);  // into (-pi, pi]
double degrees_to_radians(double degrees);
double radians_to_degrees(double radians);

// Distance along a ray from `origin` in direction `unit` to the first segment it hits.
std::optional<double> ray_distance(const Vec2& origin, const Vec2& unit,
                                   std::span<const Segment> segments, double max_range);

// The closest point of a segment to p.
Vec2 closest_point(const Segment& segment, const Vec2& p);

// Even-odd rule; the polygon's last point joins its first.
bool inside_polygon(std::span<const Vec2> polygon, const Vec2& p);

// Whether p is within `margin` of the polygon's bounding box: a cheap test before the exact
// one, nearly always false for a sensor or a wheel far from a region.
bool near_bounding_box(std::span<const Vec2> polygon, const Vec2& p, double margin);

// Whether the segment from a to b crosses any of the segments (line of sight).
bool blocked(const Vec2& a, const Vec2& b, std::span<const Segment> segments);

// The edges of a polyline; a closed polygon adds its closing edge.
std::vector<Segment> edges(std::span<const Vec2> points, bool closed);

}  // namespace behave::sim
