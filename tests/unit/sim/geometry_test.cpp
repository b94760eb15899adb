// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The simulator's geometry shortcuts against the plain computations they stand in for: the
// ray's bounding-box test, the remembered sines and cosines, and the dock's mirrors worked
// out once. Each must give exactly the answer of the long way round.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "behave/sim/geometry.hpp"
#include "behave/sim/sensors.hpp"
#include "support/sim_host.hpp"

namespace behave::sim {
namespace {

double cross2(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Every segment tried, as ray_distance did before it skipped the far ones.
std::optional<double> every_segment_ray(const Vec2& origin, const Vec2& unit,
                                        const std::vector<Segment>& segments, double max_range) {
  std::optional<double> nearest;
  for (const auto& s : segments) {
    const Vec2 edge = s.b - s.a;
    const double denominator = cross2(unit, edge);
    if (std::abs(denominator) < 1e-12) continue;
    const Vec2 to_a = s.a - origin;
    const double t = cross2(to_a, edge) / denominator;
    const double u = cross2(to_a, unit) / denominator;
    if (t >= 0.0 && t <= max_range && u >= 0.0 && u <= 1.0 && (!nearest || t < *nearest))
      nearest = t;
  }
  return nearest;
}

TEST(Geometry, ARayHitsWhatTryingEverySegmentHitsAtTheSameDistance) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coordinate(0, 2000), angle(-4, 4), range(1, 3000);
  std::vector<Segment> segments;
  for (int i = 0; i < 200; ++i) {
    const Vec2 a(coordinate(rng), coordinate(rng));
    segments.push_back({a, a + unit_vector(angle(rng)) * range(rng) * 0.2});
  }
  // Axis-aligned ones too, and one ending exactly where a ray ends: the box test's edges.
  segments.push_back({Vec2(500, 0), Vec2(500, 2000)});
  segments.push_back({Vec2(0, 700), Vec2(2000, 700)});
  segments.push_back({Vec2(1100, 1000), Vec2(1100, 1300)});
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec2 origin(coordinate(rng), coordinate(rng));
    const Vec2 unit = i % 7 == 0 ? Vec2(1, 0) : unit_vector(angle(rng));
    const double reach = i % 11 == 0 ? std::numeric_limits<double>::infinity() : range(rng);
    const auto fast = ray_distance(origin, unit, segments, reach);
    const auto slow = every_segment_ray(origin, unit, segments, reach);
    ASSERT_EQ(fast.has_value(), slow.has_value()) << "ray " << i;
    if (fast) {
      ASSERT_EQ(*fast, *slow) << "ray " << i;  // exactly: the same segment, the same sums
      ++hits;
    }
  }
  const auto to_the_end = ray_distance(Vec2(1000, 1100), Vec2(1, 0), segments, 100.0);
  ASSERT_TRUE(to_the_end);
  EXPECT_DOUBLE_EQ(*to_the_end, 100.0);
  EXPECT_GT(hits, 500);  // the sample is not all misses
}

TEST(Geometry, TheRememberedSinesAndCosinesAreTheLibrarysWhateverCameBefore) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> any(-10, 10);
  std::vector<double> angles;
  for (int i = 0; i < 2000; ++i) {
    // Runs of one angle, a few alternating, and fresh ones: every path through the memory.
    const double a = any(rng);
    for (int k = 0; k < i % 4 + 1; ++k)
      angles.push_back(a);
    if (i % 3 == 0 && angles.size() > 5) angles.push_back(angles[angles.size() - 5]);
  }
  angles.push_back(0.0);
  angles.push_back(-0.0);
  for (const double a : angles) {
    const Vec2 u = unit_vector(a);
    ASSERT_EQ(u.x(), std::cos(a)) << a;
    ASSERT_EQ(u.y(), std::sin(a)) << a;
    const PlacedFrame frame = Pose{Vec2(1, 2), a}.placed();
    ASSERT_EQ(frame.cos_heading, std::cos(a));
    ASSERT_EQ(frame.sin_heading, std::sin(a));
  }
  EXPECT_TRUE(std::isnan(unit_vector(std::numeric_limits<double>::quiet_NaN()).x()));
  EXPECT_EQ(std::signbit(unit_vector(-0.0).y()), std::signbit(std::sin(-0.0)));
}

// The mirrors are the occluders that can reflect at all, each with the emitter's image.
TEST(DockOptics, EachMirrorHoldsTheEmittersImageAcrossItsLine) {
  World w = test::box_world(true);
  w.obstacles.push_back(Obstacle{{{Vec2(3150, 100), Vec2(3170, 100), Vec2(3170, 2000)}}});
  const auto optics = dock_optics(w);
  EXPECT_EQ(optics.occluders.size(), wall_and_obstacle_segments(w).size());
  ASSERT_FALSE(optics.mirrors.empty());
  for (const auto& m : optics.mirrors) {
    // The image is as far behind the line as the emitter is before it, straight across.
    const Vec2 mid = (m.image_mm + optics.emitter_mm) / 2.0;
    EXPECT_NEAR(cross2(m.along, mid - m.segment.a), 0.0, 1e-6);
    EXPECT_NEAR((m.image_mm - optics.emitter_mm).dot(m.along), 0.0, 1e-6);
    EXPECT_NEAR(std::abs(cross2(m.along, optics.emitter_mm - m.segment.a)),
                std::abs(m.emitter_side_mm), 1e-9);
    EXPECT_NEAR(m.length_mm, (m.segment.b - m.segment.a).norm(), 1e-9);
  }
}

// A runner that draws nothing keeps no trace; the world steps exactly the same without it.
TEST(Trace, ASimulationWithoutATraceSendsTheSameBytesAndKeepsOnlyItsStart) {
  World w = test::box_world(true);
  w.noise.wheel_slip_sd = 0.02;  // the random draws must line up too
  SimOptions drawn, undrawn;
  drawn.seed = undrawn.seed = 7;
  undrawn.keep_trace = false;
  test::SimHost a(w, drawn), b(w, undrawn);
  for (auto* host : {&a, &b}) {
    host->start();
    host->send(oi::encode_drive_direct({150, 90}));
    host->run(std::chrono::seconds(3));
  }
  EXPECT_EQ(a.raw, b.raw);
  EXPECT_EQ(a.sim.body().pose().position_mm, b.sim.body().pose().position_mm);
  EXPECT_GT(a.sim.trace().size(), 100U);
  EXPECT_EQ(b.sim.trace().size(), 1U);
}

}  // namespace
}  // namespace behave::sim
