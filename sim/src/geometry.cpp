// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/geometry.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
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
  const Vec2 u = unit_vector(heading_rad);
  return {position_mm, u.x(), u.y()};
}

// The last few angles' sines and cosines: each millisecond the physics asks again for the
// same few headings (a robot that stands or drives straight keeps its own, the dock never
// turns), and sincos was a tenth of the simulator's time. Per thread, so jobs share nothing.
Vec2 unit_vector(double angle_rad) {
  // Keyed by the bits: -0.0 equals 0.0 but its sine is -0.0, and atan2 tells them apart.
  struct Entry {
    std::uint64_t angle_bits = 0;
    Vec2 unit = Vec2::UnitX();  // of angle 0
  };
  thread_local std::array<Entry, 4> recent;
  thread_local std::size_t next = 0;
  const auto bits = std::bit_cast<std::uint64_t>(angle_rad);
  for (const auto& e : recent)
    if (e.angle_bits == bits) return e.unit;
  Entry& e = recent[next];
  next = (next + 1) % recent.size();
  e = {bits, Vec2(std::cos(angle_rad), std::sin(angle_rad))};
  return e.unit;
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
  // Only a segment whose box meets the ray's box can be hit (the margin covers rounding): the
  // boxes are cheaper to compare than the two divisions, and most segments are far.
  constexpr double margin_mm = 1e-6;
  const bool bounded = std::isfinite(max_range);
  const Vec2 end = bounded ? Vec2(origin + unit * max_range) : origin;
  const Vec2 low = origin.cwiseMin(end).array() - margin_mm,
             high = origin.cwiseMax(end).array() + margin_mm;
  for (const auto& s : segments) {
    if (bounded && (std::max(s.a.x(), s.b.x()) < low.x() || std::min(s.a.x(), s.b.x()) > high.x() ||
                    std::max(s.a.y(), s.b.y()) < low.y() || std::min(s.a.y(), s.b.y()) > high.y()))
      continue;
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
