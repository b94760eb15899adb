// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/svg.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "support/sim_host.hpp"

namespace behave::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace std::chrono_literals;

TEST(Svg, DrawsTheWorldThePathByBehaviourAndTheEvents) {
  World w = test::box_world(true, {Vec2(3000, 1000), degrees_to_radians(-90)});
  w.obstacles.push_back(Obstacle{{{Vec2(500, 500), Vec2(900, 500), Vec2(900, 900)}}});
  w.cliffs.push_back({{Vec2(5000, 5000), Vec2(5900, 5000), Vec2(5900, 5900)}});
  test::SimHost host(std::move(w));
  host.start();
  host.sim.set_label("docking");
  host.send(oi::encode_drive_direct({100, 100}));
  host.run(2s);
  host.sim.set_label("obstacle_avoidance");
  host.run(6s);
  const auto svg =
      render_svg(host.sim.world(), host.sim.trace(), host.sim.labels(), host.sim.events());
  EXPECT_THAT(svg, HasSubstr("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_THAT(svg, HasSubstr("<polyline points=\"0,0 6000,0 "));       // the walls, y flipped
  EXPECT_THAT(svg, HasSubstr("<polyline points=\"3000,-1000 "));       // the path from the start
  EXPECT_THAT(svg, HasSubstr("<polygon points=\"500,-500 900,-500"));  // the obstacle
  EXPECT_THAT(svg, HasSubstr("fill=\"#c9b3e6\""));                     // the cliff region
  EXPECT_THAT(svg, HasSubstr("stroke=\"red\" stroke-opacity"));        // the red buoy lobe
  EXPECT_THAT(svg, HasSubstr("stroke=\"green\" stroke-opacity"));
  EXPECT_THAT(svg, HasSubstr("stroke=\"#1f77b4\""));  // path while "docking" was in control
  EXPECT_THAT(svg, HasSubstr("stroke=\"#d62728\""));  // and while "obstacle_avoidance" was
  EXPECT_THAT(svg, HasSubstr(">docking</text>"));
  EXPECT_THAT(svg, HasSubstr("fill=\"lime\""));  // the dock contact event
  EXPECT_THAT(svg, HasSubstr("</svg>"));
}

// The force field is modelled within ±90° of the dock's heading, so only that half is drawn:
// from the dock's right (east, facing north) round to its left, and no full circle.
TEST(Svg, TheForceFieldIsDrawnOnlyInFrontOfTheDock) {
  World w = test::box_world(true, {Vec2(3000, 1000), degrees_to_radians(-90)});
  w.dock.force_field_radius_mm = 550;
  const Vec2 emitter = w.dock.pose.position_mm + w.dock.pose.forward() * w.dock.body_depth_mm;
  const auto svg = render_svg(w, {}, {}, {});
  std::ostringstream expected;
  expected << "class=\"force-field\" d=\"M" << std::lround(emitter.x() + 550) << ','
           << std::lround(-emitter.y()) << " A550,550 0 0 0 " << std::lround(emitter.x() - 550)
           << ',' << std::lround(-emitter.y()) << " Z\"";
  EXPECT_THAT(svg, HasSubstr(expected.str()));
  EXPECT_THAT(svg, Not(HasSubstr("r=\"550\"")));
}

}  // namespace
}  // namespace behave::sim
