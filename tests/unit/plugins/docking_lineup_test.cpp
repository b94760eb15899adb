// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The `lineup` docking strategy through the real loader, against a small kinematic fake:
// the robot's pose follows its wheel commands exactly, its encoders count the wheels' travel,
// and its three IR receivers see a dock at the origin facing +x with behave-sim's default
// beams (red −5..23°, green −23..5° from the dock's axis, 2 m; force field 550 mm).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "behave/core/behaviour_set.hpp"
#include "support/plugin_rig.hpp"
#include "support/scratch_file.hpp"

namespace behave {
namespace {

using test::PluginRig;

constexpr double pi = std::numbers::pi;
constexpr double emitter_x_mm = 91.0, radius_mm = 174.0, omni_forward_mm = 145.0;

double deg(double rad) {
  return rad * 180.0 / pi;
}
double wrap(double rad) {
  return std::remainder(rad, 2.0 * pi);
}

struct FakeDock {
  double x_mm, y_mm, heading_rad;
  double left_mm = 0.0, right_mm = 0.0;  // wheel travel, for the encoders
  bool sides_see = true;                 // false: the side receivers are out of range
  bool charging = false;
  double omni_lead_mm = omni_forward_mm;        // where the omni receiver really is
  double omni_fov_rad = 2 * pi + 1;             // all round, or less (create2-oi.md §5)
  double strip_half_deg = 5.0;                  // half the centre strip (red and green overlap)
  std::uint16_t wall_left = 0, wall_right = 0;  // the side light bumps' signals
  double floor_grip = 1.0;  // on a rug (< 1) the body moves this share of the wheels' travel
  double side_yaw_deg = 35.0, side_fov_deg = 100.0;  // the side receivers (create2-oi.md §5)

  // What a receiver at (px, py) looking along `facing` (± fov/2) receives.
  DockBeams beams_at(double px, double py, double facing, double fov_rad) const {
    const double dx = px - emitter_x_mm, dy = py;
    const double distance = std::hypot(dx, dy);
    const double look = wrap(std::atan2(-dy, -dx) - facing);
    if (std::abs(look) > fov_rad / 2.0) return {};
    const double bearing = std::atan2(dy, dx);  // from the dock's axis, + to its left
    DockBeams b;
    if (distance <= 2000.0) {
      b.red_buoy = bearing >= -strip_half_deg * pi / 180 && bearing <= 23.0 * pi / 180;
      b.green_buoy = bearing <= strip_half_deg * pi / 180 && bearing >= -23.0 * pi / 180;
    }
    b.force_field = distance <= 550.0 && std::abs(bearing) < pi / 2;
    return b;
  }

  SensorFrame frame() const {
    auto f = test::frame_at(TimePoint{});
    const double omni_x = x_mm + omni_lead_mm * std::cos(heading_rad);
    const double omni_y = y_mm + omni_lead_mm * std::sin(heading_rad);
    f.ir_omni = home_base_character(beams_at(omni_x, omni_y, heading_rad, omni_fov_rad));
    if (sides_see) {
      for (const double side : {1.0, -1.0}) {
        const double yaw = heading_rad + side * side_yaw_deg * pi / 180;
        const auto beams = beams_at(x_mm + radius_mm * std::cos(yaw),
                                    y_mm + radius_mm * std::sin(yaw), yaw, side_fov_deg * pi / 180);
        (side > 0 ? f.ir_left : f.ir_right) = home_base_character(beams);
      }
    }
    f.left_encoder_counts = test::encoder_counts(left_mm);
    f.right_encoder_counts = test::encoder_counts(right_mm);
    if (charging) f.charging_state = ChargingState::full_charging;
    f.light_bump_left_signal = wall_left;
    f.light_bump_right_signal = wall_right;
    return f;
  }

  void drive(const DriveCommand& d, double dt_s) {
    const double turned = d.turn_rate_rad_s() * dt_s * floor_grip;
    const double moved = d.forward_mm_s() * dt_s * floor_grip;
    const double mid = heading_rad + turned / 2.0;
    const double to_x = x_mm + moved * std::cos(mid);
    const double to_y = y_mm + moved * std::sin(mid);
    heading_rad = wrap(heading_rad + turned);
    left_mm += d.left_mm_s * dt_s;
    right_mm += d.right_mm_s * dt_s;
    x_mm = to_x;
    y_mm = to_y;
    // On the contacts: within 35 mm of the axis and 20° of facing the dock.
    charging = x_mm <= emitter_x_mm + radius_mm + 15.0 && std::abs(y_mm) <= 35.0 &&
               std::abs(wrap(heading_rad - pi)) <= 20.0 * pi / 180;
  }

  double bearing_to_emitter() const { return std::atan2(-y_mm, emitter_x_mm - x_mm); }
};

std::string action(const std::optional<Proposal>& p) {
  return p ? std::string(p.value().action.view()) : "no opinion";
}

// Steps the plugin against the fake until `done` holds (true) or `limit_s` passes (false).
template <class Done>
bool run_until(PluginRig& rig, FakeDock& robot, Done done, double limit_s = 120.0) {
  for (int tick = 0; tick < static_cast<int>(limit_s / 0.015); ++tick) {
    const auto p = rig.step(robot.frame());
    if (done(p)) return true;
    robot.drive(p ? p.value().drive : DriveCommand::stop(), 0.015);
  }
  return false;
}

auto is(const std::string& name) {
  return [name](const std::optional<Proposal>& p) { return action(p) == name; };
}

// One step on the robot's frame changed by `hazard` (a bump, a cliff); the action taken.
template <class Hazard>
std::string hit(PluginRig& rig, FakeDock& robot, Hazard hazard) {
  auto f = robot.frame();
  hazard(f);
  return action(rig.step(f));
}

// Runs until it approaches on the line, then hits `hazard` there.
template <class Hazard>
std::string approach_then(PluginRig& rig, FakeDock& robot, Hazard hazard) {
  if (!run_until(rig, robot, is("approach_on_line"))) return "never approached the line";
  return hit(rig, robot, hazard);
}

// Driving across onto the centre line (not turning to it).
bool crossing_forward(const std::optional<Proposal>& p) {
  return action(p) == "cross_to_line" && p.value().drive.forward_mm_s() > 0;
}

void bump_left(SensorFrame& f) {
  f.bump_left = true;
}

// The turn the sweep makes (sweep_for_dock), and the heading when the robot then samples.
struct SweepSeen {
  double turned_deg = 0.0, spin_sign = 0.0;
  bool sampled = false;
};
SweepSeen sweep_from_here(PluginRig& rig, FakeDock& robot) {
  SweepSeen seen;
  double last = robot.heading_rad;
  seen.sampled = run_until(rig, robot, [&](const auto& p) {
    if (action(p) == "sweep_for_dock") {
      seen.turned_deg += std::abs(deg(wrap(robot.heading_rad - last)));
      if (seen.spin_sign == 0.0) seen.spin_sign = p.value().drive.turn_rate_rad_s() > 0 ? 1 : -1;
    }
    last = robot.heading_rad;
    return action(p) == "sample_dock";
  });
  return seen;
}

// Side receivers blind at the start: the first arc passes whole and the other receiver
// begins to see; the first's end and the other's start are the two inner edges, either side
// of the bearing, and the sweep ends there.
TEST(DockingLineup, ASweepBegunBlindEndsOnTheArcsInnerEdgesThenFacesTheEmitter) {
  PluginRig rig("docking");
  FakeDock robot{1200, 250, pi / 2};  // in the red lobe only, the dock 103° to the left
  ASSERT_FALSE(robot.frame().ir_left.dock().any() || robot.frame().ir_right.dock().any());
  const auto seen = sweep_from_here(rig, robot);
  ASSERT_TRUE(seen.sampled);
  // The left receiver's arc ends 103 + 15 = 118° into the turn, confirmed 26° later; a whole
  // arc from the right one as well would take until 188° and more.
  EXPECT_GT(seen.turned_deg, 118.0);
  EXPECT_LT(seen.turned_deg, 170.0);
  EXPECT_NEAR(deg(wrap(robot.heading_rad - robot.bearing_to_emitter())), 0.0, 4.0);
}

// One side receiver seeing the dock at the start: the sweep spins towards it, and the dock
// passes from that receiver's field into the other's. Midway between the other's first
// sighting and the first one's last is the bearing, whatever the receivers' yaw and field of
// view (the plugin assumes 35° and 100°), so the sweep ends there, not after a whole turn.
TEST(DockingLineup, ASweepBegunWithOneSideReceiverSeeingEndsOnTheArcsInnerEdges) {
  const std::pair<double, double> yaw_fov_deg[] = {
      {35.0, 100.0}, {20.0, 100.0}, {50.0, 100.0}, {35.0, 60.0}, {35.0, 140.0}};
  for (const auto& [yaw, fov] : yaw_fov_deg) {
    for (const double side : {1.0, -1.0}) {
      PluginRig rig("docking");
      FakeDock robot{1200, 0, 0.0};
      robot.side_yaw_deg = yaw;
      robot.side_fov_deg = fov;
      // The dock 50° off to one side (outside the other receiver's field at every yaw here).
      robot.heading_rad = robot.bearing_to_emitter() - side * 50.0 * pi / 180;
      const auto f = robot.frame();
      ASSERT_NE(f.ir_left.dock().any(), f.ir_right.dock().any()) << yaw << " " << fov;
      const auto seen = sweep_from_here(rig, robot);
      ASSERT_TRUE(seen.sampled) << yaw << " " << fov << " " << side;
      EXPECT_EQ(seen.spin_sign, side) << yaw << " " << fov << " " << side;
      EXPECT_LT(seen.turned_deg, 150.0) << yaw << " " << fov << " " << side;
      EXPECT_NEAR(deg(wrap(robot.heading_rad - robot.bearing_to_emitter())), 0.0, 4.0)
          << yaw << " " << fov << " " << side;
    }
  }
}

// Both side receivers seeing the dock at the start: either may be in the middle of its arc,
// so the sweep goes the whole turn, and the arcs are whole in it.
TEST(DockingLineup, ASweepBegunWithBothSideReceiversSeeingTurnsAWholeTurn) {
  PluginRig rig("docking");
  FakeDock robot{1200, 0, 0.0};
  robot.heading_rad = robot.bearing_to_emitter() + 5.0 * pi / 180;
  ASSERT_TRUE(robot.frame().ir_left.dock().any() && robot.frame().ir_right.dock().any());
  const auto seen = sweep_from_here(rig, robot);
  ASSERT_TRUE(seen.sampled);
  EXPECT_GE(seen.turned_deg, 360.0);
  EXPECT_NEAR(deg(wrap(robot.heading_rad - robot.bearing_to_emitter())), 0.0, 6.0);
}

// On the line after crossing, the dock lies to the side it crossed from: the sweep spins
// that way and is done in well under a turn.
TEST(DockingLineup, OnTheLineAfterCrossingTheSweepSpinsTowardsTheDock) {
  for (const double y : {250.0, -250.0}) {  // in the red lobe, then the green
    PluginRig rig("docking");
    FakeDock robot{1200, y, pi / 2};
    ASSERT_TRUE(run_until(rig, robot, is("centre_on_line"))) << y;
    ASSERT_TRUE(run_until(rig, robot, is("sweep_for_dock"))) << y;
    const double dock_side = wrap(robot.bearing_to_emitter() - robot.heading_rad) > 0 ? 1 : -1;
    const auto seen = sweep_from_here(rig, robot);
    ASSERT_TRUE(seen.sampled) << y;
    EXPECT_EQ(seen.spin_sign, dock_side) << y;
    EXPECT_LT(seen.turned_deg, 300.0) << y;
    EXPECT_NEAR(deg(wrap(robot.heading_rad - robot.bearing_to_emitter())), 0.0, 6.0) << y;
  }
}

// On a rug the encoders count 18% more turn than the robot makes: the sweep measures that
// from an arc's edge coming round again, so it still faces the emitter (unscaled, it would
// be about 65° off after a turn and a quarter).
TEST(DockingLineup, OnARugThatSlipsTheSweepStillFacesTheEmitter) {
  for (const double heading : {pi / 2, 0.0, -pi / 2}) {
    PluginRig rig("docking");
    FakeDock robot{1200, 250, heading};
    robot.floor_grip = 0.85;
    ASSERT_TRUE(run_until(rig, robot, is("sample_dock"))) << heading;
    EXPECT_NEAR(deg(wrap(robot.heading_rad - robot.bearing_to_emitter())), 0.0, 6.0) << heading;
  }
}

TEST(DockingLineup, OnARugThatSlipsItStillReachesTheContacts) {
  PluginRig rig("docking");
  FakeDock robot{1300, 150, 0.0};
  robot.floor_grip = 0.85;
  EXPECT_TRUE(run_until(rig, robot, [&](const auto&) { return robot.charging; }));
}

TEST(DockingLineup, OnlyRedCrossesLeftOntoTheCentreLineAndStopsInTheMiddleOfTheStrip) {
  PluginRig rig("docking");
  FakeDock robot{1200, 250, pi / 2};
  ASSERT_TRUE(run_until(rig, robot, is("cross_to_line")));
  // Facing the dock with only red seen, the line is to the robot's left: it turned CCW, by
  // cross_angle_deg (70), not square, so a narrower omni would still see the dock.
  EXPECT_NEAR(deg(wrap(robot.heading_rad - robot.bearing_to_emitter())), 70.0, 8.0);
  ASSERT_TRUE(run_until(rig, robot, is("centre_on_line")));
  ASSERT_TRUE(run_until(rig, robot, [](const auto& p) { return action(p) != "centre_on_line"; }));
  const double strip_half_width_mm = (robot.x_mm - emitter_x_mm) * std::tan(5.0 * pi / 180);
  EXPECT_LT(std::abs(robot.y_mm), strip_half_width_mm);
}

TEST(DockingLineup, ReachesTheContactsOnTheLineFromOffCentre) {
  for (const double y_mm : {-300.0, -120.0, 0.0, 150.0, 320.0}) {
    PluginRig rig("docking");
    FakeDock robot{1300, y_mm, 0.0};  // facing away from the dock
    ASSERT_TRUE(run_until(rig, robot, is("charging"))) << "from y = " << y_mm;
    EXPECT_LE(std::abs(robot.y_mm), 35.0);
    EXPECT_TRUE(rig.step(robot.frame()).value().drive.is_stop());
  }
}

// The last stretch, inside the force field, is driven slower than the approach to it, but at
// 100 mm/s, not the 60 of the original table: 3.6 s instead of 6 from the field's edge, and
// the contacts' 10 mm before the bumper meets the dock are 100 ms at that speed, more than the
// 45 ms the daemon takes to believe them.
TEST(DockingLineup, InsideTheForceFieldTheApproachSlowsTo100MillimetresASecond) {
  PluginRig rig("docking");
  FakeDock robot{1300, 0.0, 0.0};
  std::vector<double> outside_mm_s, inside_mm_s;
  ASSERT_TRUE(run_until(rig, robot, [&](const std::optional<Proposal>& p) {
    if (action(p).starts_with("approach")) {
      // The omni receiver, ahead of the centre, is the first to see the field.
      const double r =
          std::hypot(robot.x_mm + omni_forward_mm * std::cos(robot.heading_rad) - emitter_x_mm,
                     robot.y_mm + omni_forward_mm * std::sin(robot.heading_rad));
      if (std::abs(r - 550.0) > 10.0)
        (r < 550.0 ? inside_mm_s : outside_mm_s).push_back(p->drive.forward_mm_s());
    }
    return action(p) == "charging";
  }));
  ASSERT_FALSE(outside_mm_s.empty());
  ASSERT_FALSE(inside_mm_s.empty());
  for (const double v : outside_mm_s)
    EXPECT_DOUBLE_EQ(v, 180.0);
  for (const double v : inside_mm_s)
    EXPECT_DOUBLE_EQ(v, 100.0);
}

// The omni receiver 35 mm nearer the centre than omni_forward_mm says, and a narrow strip:
// recentring after a crossing leaves the robot that far past the line, just outside the
// strip. Crossing again would overshoot as far the other way, for ever; it leans in instead.
TEST(DockingLineup, AnOmniReceiverNearerTheCentreThanAssumedDocksAfterOneCrossing) {
  for (const double y_mm : {-250.0, 250.0}) {
    PluginRig rig("docking");
    FakeDock robot{1200, y_mm, pi / 2};
    robot.omni_lead_mm = 110.0;
    robot.strip_half_deg = 1.5;
    int crossings = 0;
    bool crossing = false;
    ASSERT_TRUE(run_until(rig, robot,
                          [&](const auto& p) {
                            const bool now = action(p) == "cross_to_line";
                            crossings += now && !crossing;
                            crossing = now;
                            return action(p) == "charging";
                          }))
        << "from y = " << y_mm;
    EXPECT_EQ(crossings, 1) << "from y = " << y_mm;
  }
}

TEST(DockingLineup, BesideTheDockInTheForceFieldOnlyItOrbitsIntoABeamAndDocks) {
  PluginRig rig("docking");
  FakeDock robot{250, 420, 0.0};  // 76° off the axis: the force field, no colour
  ASSERT_TRUE(run_until(rig, robot, is("orbit_dock")));
  EXPECT_EQ(robot.frame().ir_omni.dock().red_buoy, false);
  EXPECT_TRUE(run_until(rig, robot, is("charging"), 180.0));
}

// With side receivers that do not reach, a sweep beside the dock shows the force field on
// the omni receiver alone. Closing in along that bearing runs along the dock's wall into
// it; going round the emitter finds the beams.
TEST(DockingLineup, BesideTheDockWithOnlyTheOmniSeeingTheFieldItOrbitsInsteadOfClosingIn) {
  PluginRig rig("docking");
  FakeDock robot{250, 420, pi};  // along the dock's wall, towards it
  robot.sides_see = false;
  robot.omni_fov_rad = 220.0 * pi / 180;
  std::vector<std::string> actions;
  ASSERT_TRUE(run_until(rig, robot, [&](const std::optional<Proposal>& p) {
    if (actions.empty() || actions.back() != action(p)) actions.push_back(action(p));
    return action(p) == "orbit_dock" || action(p) == "close_in";
  })) << testing::PrintToString(actions);
  EXPECT_EQ(actions.back(), "orbit_dock") << testing::PrintToString(actions);
  EXPECT_FALSE(robot.frame().ir_omni.dock().red_buoy);
}

// Inside the force field what the robot meets is most likely the dock: back off, sweep.
TEST(DockingLineup, ABumpNearTheDockBacksOffItsDistanceThenSweepsAgain) {
  PluginRig rig("docking");
  FakeDock robot{480, 0, pi};
  ASSERT_EQ(approach_then(rig, robot, bump_left), "drive_back");
  const double from_x = robot.x_mm;
  ASSERT_TRUE(run_until(rig, robot, is("sweep_for_dock")));
  EXPECT_NEAR(robot.x_mm - from_x, 150.0, 10.0);  // backed away from the dock
}

// Outside it, an obstacle on the way: back off, turn detour_deg (90) away from the bumped
// side, drive detour_mm (450) aside, turn back to the old heading and drive detour_pass_mm
// (500) on past the obstacle, then sweep again: nearer the dock, beside the obstacle.
TEST(DockingLineup, ABumpOnTheWayBacksOffThenGoesRoundTheObstacle) {
  PluginRig rig("docking");
  FakeDock robot{1500, 0, pi};
  ASSERT_EQ(approach_then(rig, robot, bump_left), "drive_back");
  const double from_x = robot.x_mm, from_heading = robot.heading_rad;
  ASSERT_TRUE(run_until(rig, robot, is("detour")));
  EXPECT_NEAR(robot.x_mm - from_x, 150.0, 10.0);
  const auto driving = [](const auto& p) {
    return action(p) == "detour" && p.value().drive.forward_mm_s() > 0;
  };
  ASSERT_TRUE(run_until(rig, robot, driving));
  EXPECT_NEAR(deg(wrap(robot.heading_rad - from_heading)), -90.0, 3.0);  // right: clockwise
  const double aside_x = robot.x_mm, aside_y = robot.y_mm;
  ASSERT_TRUE(run_until(rig, robot, [](const auto& p) {
    return action(p) == "detour" && p.value().drive.forward_mm_s() == 0;  // turning back
  }));
  EXPECT_NEAR(std::hypot(robot.x_mm - aside_x, robot.y_mm - aside_y), 450.0, 15.0);
  ASSERT_TRUE(run_until(rig, robot, driving));
  EXPECT_NEAR(deg(wrap(robot.heading_rad - from_heading)), 0.0, 3.0);
  const double pass_x = robot.x_mm;
  ASSERT_TRUE(run_until(rig, robot, is("sweep_for_dock")));
  EXPECT_NEAR(pass_x - robot.x_mm, 500.0, 15.0);  // on towards the dock, past the obstacle
  EXPECT_LT(robot.x_mm, from_x - 300.0);
}

// A crossing blocked (a rug or a table's legs between the robot and the line) backs off and
// closes in towards the dock, where the way across is shorter, instead of going round on
// the crossing heading; a second one in the same attempt goes round, as on the approach.
TEST(DockingLineup, ACrossingBlockedClosesInTowardsTheDockFirstAndGoesRoundTheSecond) {
  PluginRig rig("docking");
  FakeDock robot{1200, 250, pi / 2};
  ASSERT_TRUE(run_until(rig, robot, crossing_forward));
  const double dock_bearing = robot.bearing_to_emitter();  // from where it faced the dock
  EXPECT_EQ(hit(rig, robot, bump_left), "drive_back");
  const double blocked_x = robot.x_mm, blocked_y = robot.y_mm;
  bool detoured = false;
  const auto closing_in = [&](const auto& p) {
    detoured = detoured || action(p) == "detour";
    return action(p) == "close_in" && p.value().drive.forward_mm_s() > 0;
  };
  ASSERT_TRUE(run_until(rig, robot, closing_in));
  EXPECT_NEAR(std::hypot(robot.x_mm - blocked_x, robot.y_mm - blocked_y), 150.0, 10.0);
  // Along the heading it sampled on: the sweep's bearing (within 2°) and the turn's 2°.
  EXPECT_NEAR(deg(wrap(robot.heading_rad - dock_bearing)), 0.0, 4.0);
  const double from_x = robot.x_mm;
  ASSERT_TRUE(run_until(rig, robot, [&](const auto& p) {
    detoured = detoured || action(p) == "detour";
    return action(p) == "sweep_for_dock";
  }));
  EXPECT_FALSE(detoured);
  EXPECT_NEAR(from_x - robot.x_mm, 500.0, 25.0);  // nearer the dock by close_in_mm
  ASSERT_TRUE(run_until(rig, robot, crossing_forward));
  EXPECT_EQ(hit(rig, robot, bump_left), "drive_back");
  EXPECT_TRUE(run_until(rig, robot, is("detour")));
}

// Blocked just outside the force field, the close-in towards the dock enters it: from there
// it goes at close_forward_mm_s (100), as the approach does, in case what it meets is the dock.
TEST(DockingLineup, ACloseInThatEntersTheForceFieldSlowsTo100MillimetresASecond) {
  PluginRig rig("docking");
  FakeDock robot{850, 160, pi / 2};  // 775 mm from the emitter, in the red beam alone
  ASSERT_TRUE(run_until(rig, robot, crossing_forward));
  ASSERT_GT(std::hypot(robot.x_mm - emitter_x_mm, robot.y_mm), 550.0);
  EXPECT_EQ(hit(rig, robot, bump_left), "drive_back");
  double outside_mm_s = 0.0, inside_mm_s = 0.0;
  ASSERT_TRUE(run_until(rig, robot, [&](const auto& p) {
    if (action(p) != "close_in") return action(p) == "sweep_for_dock";
    const double omni_x = robot.x_mm + omni_forward_mm * std::cos(robot.heading_rad);
    const double omni_y = robot.y_mm + omni_forward_mm * std::sin(robot.heading_rad);
    const bool in_field = std::hypot(omni_x - emitter_x_mm, omni_y) <= 550.0;
    auto& fastest = in_field ? inside_mm_s : outside_mm_s;
    fastest = std::max(fastest, p.value().drive.forward_mm_s());
    return false;
  }));
  EXPECT_DOUBLE_EQ(outside_mm_s, 180.0);
  EXPECT_DOUBLE_EQ(inside_mm_s, 100.0);
}

// Met again on the way (a pocket, the far legs of a chair it drove under): each bump of
// the attempt backs it further out the way it came, up to four back-offs' worth.
TEST(DockingLineup, EachFurtherBumpOnTheWayBacksOffFurther) {
  PluginRig rig("docking");
  FakeDock robot{1500, 0, pi};
  ASSERT_TRUE(run_until(rig, robot, is("approach_on_line")));
  for (const double expected_mm : {150.0, 300.0, 450.0, 600.0}) {
    EXPECT_EQ(hit(rig, robot, [](SensorFrame& f) { f.bump_right = true; }), "drive_back");
    const double from_x = robot.x_mm, from_y = robot.y_mm;
    ASSERT_TRUE(run_until(rig, robot, is("detour")));
    EXPECT_NEAR(std::hypot(robot.x_mm - from_x, robot.y_mm - from_y), expected_mm, 10.0);
    ASSERT_TRUE(run_until(rig, robot, [](const auto& p) {
      return action(p) == "detour" && p.value().drive.forward_mm_s() > 0;
    }));
  }
}

// Met once more than max_detours (4) in one attempt, the obstacles are not gone round again:
// it backs off as far as the last and leaves the robot to the other behaviours for rest_s
// (5 s), though it still sees the dock; then it starts a new attempt with a sweep.
TEST(DockingLineup, OutOfDetoursInAnAttemptItBacksOffAndRests) {
  PluginRig rig("docking");
  FakeDock robot{1500, 0, pi};
  ASSERT_TRUE(run_until(rig, robot, is("approach_on_line")));
  const auto bump = [](SensorFrame& f) { f.bump_right = true; };
  const auto detouring = [](const auto& p) {
    return action(p) == "detour" && p.value().drive.forward_mm_s() > 0;
  };
  for (int detour = 1; detour <= 4; ++detour) {
    EXPECT_EQ(hit(rig, robot, bump), "drive_back") << detour;
    ASSERT_TRUE(run_until(rig, robot, detouring)) << detour;
  }
  EXPECT_EQ(hit(rig, robot, bump), "drive_back");
  const double from_x = robot.x_mm, from_y = robot.y_mm;
  bool detoured = false;
  ASSERT_TRUE(run_until(rig, robot, [&](const auto& p) {
    detoured = detoured || action(p) == "detour";
    return !p.has_value();
  }));
  EXPECT_FALSE(detoured);
  EXPECT_NEAR(std::hypot(robot.x_mm - from_x, robot.y_mm - from_y), 600.0, 10.0);
  ASSERT_TRUE(robot.frame().ir_omni.dock().any());
  int quiet_ticks = 0;
  ASSERT_TRUE(run_until(rig, robot, [&](const auto& p) {
    if (!p.has_value()) ++quiet_ticks;
    return p.has_value();
  }));
  EXPECT_NEAR(quiet_ticks * 0.015, 5.0, 0.05);
  EXPECT_EQ(action(rig.step(robot.frame())), "sweep_for_dock");
}

// Beside the dock along its wall (the light bumps see the wall on the left), the orbit
// round the dock starts away from the wall, clockwise, not into it.
TEST(DockingLineup, AnOrbitBesideAWallStartsAwayFromIt) {
  for (const double wall_side : {1.0, -1.0}) {
    PluginRig rig("docking");
    FakeDock robot{250, -420 * wall_side, 0.0};
    (wall_side > 0 ? robot.wall_left : robot.wall_right) = 900;
    ASSERT_TRUE(run_until(rig, robot, is("turn_to_line")));
    const double facing = robot.heading_rad;
    ASSERT_TRUE(run_until(rig, robot, is("orbit_dock")));
    const double turn = deg(wrap(robot.heading_rad - facing));
    EXPECT_NEAR(std::abs(turn), 90.0, 5.0);
    EXPECT_LT(turn * wall_side, 0.0) << "wall on the " << (wall_side > 0 ? "left" : "right");
  }
}

// Out of sweeps close to the dock (its force field seen), it does not rest there, where
// wall following would drive it on past the dock: it backs out retreat_mm from the dock
// and starts afresh.
TEST(DockingLineup, OutOfSweepsBesideTheDockItRetreatsInsteadOfResting) {
  PluginRig rig("docking", {{"max_sweeps", std::int64_t{1}}});
  FakeDock robot{250, 420, 0.0};  // the force field, no colour: an orbit, then sweeps
  const auto from = [&] { return std::hypot(robot.x_mm - emitter_x_mm, robot.y_mm); };
  ASSERT_TRUE(run_until(rig, robot, is("retreat_from_dock"), 120.0));
  ASSERT_TRUE(run_until(rig, robot, [](const auto& p) {
    return action(p) == "retreat_from_dock" && p.value().drive.forward_mm_s() > 0;
  }));
  const double start = from();
  ASSERT_TRUE(run_until(rig, robot, is("sweep_for_dock")));
  EXPECT_GT(from() - start, 500.0);  // away from the dock (along the bearing swept, ±)
}

// Docking, the highest priority, reads the cliffs itself. A stair edge on the way is gone
// round like an obstacle, away from the side that saw it, so the next sweep does not find
// the same bearing into the same edge; but each back-off from a cliff is the first one's
// length, since the robot has no cliff sensor behind it.
TEST(DockingLineup, ACliffOnTheWayBacksOffAndGoesRoundItAwayFromTheSideThatSawIt) {
  for (const bool on_left : {true, false}) {
    PluginRig rig("docking");
    FakeDock robot{1500, 0, pi};
    ASSERT_TRUE(run_until(rig, robot, is("approach_on_line")));
    for (int edge = 0; edge < 2; ++edge) {
      EXPECT_EQ(hit(rig, robot,
                    [&](SensorFrame& f) { (on_left ? f.cliff_front_left : f.cliff_right) = true; }),
                "drive_back");
      const double from_x = robot.x_mm, from_y = robot.y_mm, from_heading = robot.heading_rad;
      ASSERT_TRUE(run_until(rig, robot, is("detour")));
      EXPECT_NEAR(std::hypot(robot.x_mm - from_x, robot.y_mm - from_y), 150.0, 10.0);
      ASSERT_TRUE(run_until(rig, robot, [](const auto& p) {
        return action(p) == "detour" && p.value().drive.forward_mm_s() > 0;
      }));
      // Seen on the left: turned right (clockwise), and the other way round.
      EXPECT_NEAR(deg(wrap(robot.heading_rad - from_heading)), on_left ? -90.0 : 90.0, 3.0)
          << (on_left ? "left" : "right") << " edge " << edge;
    }
  }
}

// Inside the force field a cliff leaves no room to go round: back off and sweep again.
TEST(DockingLineup, ACliffNearTheDockBacksOffAndSweepsAgainWithoutADetour) {
  PluginRig rig("docking");
  FakeDock robot{480, 0, pi};
  ASSERT_EQ(approach_then(rig, robot, [](SensorFrame& f) { f.cliff_front_left = true; }),
            "drive_back");
  const double from_x = robot.x_mm;
  bool detoured = false;
  ASSERT_TRUE(run_until(rig, robot, [&](const auto& p) {
    detoured = detoured || action(p) == "detour";
    return action(p) == "sweep_for_dock";
  }));
  EXPECT_FALSE(detoured);
  EXPECT_NEAR(robot.x_mm - from_x, 150.0, 10.0);
}

TEST(DockingLineup, WhenOnlyTheOmniSeesTheDockItRestsAndLeavesTheRobotToOthers) {
  PluginRig rig("docking");
  FakeDock robot{1500, 0, 0.0};
  robot.sides_see = false;
  ASSERT_TRUE(run_until(rig, robot, is("no opinion")));
  for (int i = 0; i < 300; ++i)  // 4.5 s of the 5 s rest: still no opinion
    EXPECT_EQ(action(rig.step(robot.frame())), "no opinion");
}

TEST(DockingLineup, LosingTheDockWhileCrossingAtRangeClosesInAlongTheBeam) {
  PluginRig rig("docking");
  FakeDock robot{1200, 250, pi / 2};
  ASSERT_TRUE(run_until(rig, robot, is("cross_to_line")));
  // Now out of range (as at the beams' edge, turned away): nothing is received.
  FakeDock blind = robot;
  blind.sides_see = false;
  std::optional<Proposal> p;
  for (int i = 0; i < 120 && action(p) != "close_in"; ++i) {
    auto f = blind.frame();
    f.ir_omni = {};
    p = rig.step(f);
  }
  EXPECT_EQ(action(p), "close_in");
}

TEST(DockingLineup, TerminatesWhenCharging) {
  PluginRig rig("docking");
  FakeDock robot{300, 0, pi};
  robot.charging = true;
  const auto p = rig.step(robot.frame());
  EXPECT_EQ(action(p), "charging");
  EXPECT_TRUE(p.value().drive.is_stop());
}

TEST(DockingLineup, RefusesImpossibleSettingsAndTheOtherStrategysParams) {
  EXPECT_FALSE(PluginRig("docking", {{"sweep_mm_s", 0.0}}).status());
  EXPECT_FALSE(PluginRig("docking", {{"max_sweeps", std::int64_t{0}}}).status());
  EXPECT_TRUE(PluginRig("docking", {{"strategy", std::string("seed")}}).status());
  // A lineup param given to the seed strategy is reported, not silently ignored.
  const auto other =
      PluginRig("docking", {{"strategy", std::string("seed")}, {"side_yaw_deg", 35.0}}).status();
  ASSERT_FALSE(other);
  EXPECT_NE(other.error().find("side_yaw_deg"), std::string::npos) << other.error();
  // (The other way round cannot happen: every seed param is a lineup param too.)
}

// The shipped config switches strategy by its one `strategy` line.
TEST(DockingLineup, EitherStrategyIsOneLineOfTheShippedConfig) {
  std::ifstream in(std::string(BEHAVE_SOURCE_DIR) + "/config/behaved.toml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string shipped = text.str();
  const std::string line = "strategy = \"lineup\"";
  const auto at = shipped.find(line);
  ASSERT_NE(at, std::string::npos);
  for (const std::string strategy : {"lineup", "seed"}) {
    auto edited = shipped;
    edited.replace(at, line.size(), "strategy = \"" + strategy + "\"");
    const auto config = core::load_config(test::scratch_file("behaved", edited));
    ASSERT_TRUE(config) << config.error();
    const auto set = core::build_behaviours(*config, BEHAVE_PLUGIN_DIR);
    EXPECT_TRUE(set) << strategy << ": " << set.error();
  }
}

// Building a set reads a copy of each behaviour's params: the runner's threads build their
// sets from one config at once, and marking keys read in the shared one was a data race
// (CI's ASan stage saw its set nodes leak).
TEST(DockingLineup, BuildingTheSetLeavesTheSharedConfigsParamsUnread) {
  const auto config = core::load_config(std::string(BEHAVE_SOURCE_DIR) + "/config/behaved.toml");
  ASSERT_TRUE(config) << config.error();
  std::vector<std::vector<std::string>> unread_before;
  for (const auto& b : config->behaviours)
    unread_before.push_back(b.params.unread_keys());
  ASSERT_FALSE(unread_before.front().empty());
  const auto set = core::build_behaviours(*config, BEHAVE_PLUGIN_DIR);
  ASSERT_TRUE(set) << set.error();
  for (std::size_t i = 0; i < config->behaviours.size(); ++i)
    EXPECT_EQ(config->behaviours[i].params.unread_keys(), unread_before[i]);
}

}  // namespace
}  // namespace behave
