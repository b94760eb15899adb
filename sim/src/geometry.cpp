// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/geometry.hpp"

#include <cmath>
#include <numbers>

namespace behave::sim {
namespace {

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

Vec2 Pose::forward() const {
  return unit_vector(heading_rad);
}

PlacedFrame Pose::placed() const {
  return {position_mm, std::cos(heading_rad), std::sin(heading_rad)};
}

Vec2 unit_vector(double angle_rad) {
  return {std::cos(angle_rad), std::sin(angle_rad)};
}

double wrap_angle(double angle_rad) {
  if (angle_rad > -std::numbers::pi && angle_rad <= std::numbers::pi) return angle_rad;
  double wrapped = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

double degrees_to_radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}
double radians_to_degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

std::optional<double> ray_distance(const Vec2& origin, const Vec2& unit,
                                   std::span<const Segment> segments, double max_range) {
  std::optional<double> nearest;
  for (const auto& s : segments) {
    const Vec2 edge = s.b - s.a;
    const double denominator = cross(unit, edge);
    if (std::abs(denominator) < 1e-12) continue;  // parallel
    const Vec2 to_a = s.a - origin;
    const double t = cross(to_a, edge) / denominator;  // along the ray
    const double u = cross(to_a, unit) / denominator;  // along the segment
    if (t >= 0.0 && t <= max_range && u >= 0.0 && u <= 1.0 && (!nearest || t < *nearest)) {
      nearest = t;
    }
  }
  return nearest;
}

Vec2 closest_point(const Segment& segment, const Vec2& p) {
  const Vec2 edge = segment.b - segment.a;
  const double length_squared = edge.squaredNorm();
  if (length_squared == 0.0) return segment.a;
  const double t = std::clamp((p - segment.a).dot(edge) / length_squared, 0.0, 1.0);
  return segment.a + t * edge;
}

bool near_bounding_box(std::span<const Vec2> polygon, const Vec2& p, double margin) {
  if (polygon.empty()) return false;
  Vec2 low = polygon.front(), high = polygon.front();
  for (const auto& q : polygon) {
    low = low.cwiseMin(q);
    high = high.cwiseMax(q);
  }
  return p.x() > low.x() - margin && p.x() < high.x() + margin && p.y() > low.y() - margin &&
         p.y() < high.y() + margin;
}

bool inside_polygon(std::span<const Vec2> polygon, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

bool blocked(const Vec2& a, const Vec2& b, std::span<const Segment> segments) {
  const Vec2 d = b - a;
  const double length = d.norm();
  if (length == 0.0) return false;
  const auto hit = ray_distance(a, d / length, segments, length);
  return hit && *hit < length - 1e-6;
}

std::vector<Segment> edges(std::span<const Vec2> points, bool closed) {
  std::vector<Segment> out;
  for (std::size_t i = 1; i < points.size(); ++i)
    out.push_back({points[i - 1], points[i]});
  if (closed && points.size() > 2) out.push_back({points.back(), points.front()});
  return out;
}

}  // namespace behave::sim
