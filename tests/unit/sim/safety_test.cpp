// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Safe mode's drops to Passive (create2-oi.md §2), and charging on the dock's contacts.
#include <gtest/gtest.h>

#include <algorithm>

#include "behave/sim/sensors.hpp"
#include "support/sim_host.hpp"

namespace behave::sim {
namespace {

using test::box_world;
using test::SimHost;
using namespace std::chrono_literals;

// A box with a drop-off 400 mm ahead of the robot, which faces east at (3000, 3000).
World world_with_cliff_ahead() {
  World w = box_world();
  w.cliffs.push_back({{Vec2(3400, 2000), Vec2(4000, 2000), Vec2(4000, 4000), Vec2(3400, 4000)}});
  return w;
}

TEST(SafeMode, ACliffWhileDrivingForwardDropsToPassiveAndStops) {
  SimHost host(world_with_cliff_ahead());
  host.start();
  host.send(oi::encode_drive_direct({150, 150}));
  host.run(3s);
  EXPECT_EQ(host.sim.oi().mode(), OiMode::passive);
  EXPECT_EQ(host.sim.oi().wheels(), DriveCommand::stop());
  EXPECT_FALSE(host.sim.body().fell());
  EXPECT_TRUE(host.latest().cliff_front_right);
}

TEST(SafeMode, ACliffWhileReversingStraightDoesNotTrip) {
  World w = world_with_cliff_ahead();
  w.starts[0].pose = {Vec2(3260, 3000), 0.0};  // front cliff sensors already over the edge
  SimHost host(std::move(w));
  host.start();
  host.send(oi::encode_drive_direct({-100, -100}));
  host.run(200ms);
  EXPECT_EQ(host.sim.oi().mode(), OiMode::safe);
  EXPECT_LT(host.sim.body().left_mm_s(), 0);
}

TEST(SafeMode, ACliffWhileSpinningInPlaceTrips) {
  World w = world_with_cliff_ahead();
  w.starts[0].pose = {Vec2(3260, 3000), 0.0};
  SimHost host(std::move(w));
  host.start();
  host.send(oi::encode_drive_direct({-100, 100}));
  host.run(50ms);
  EXPECT_EQ(host.sim.oi().mode(), OiMode::passive);
}

TEST(SafeMode, AWheelDropTripsToPassive) {
  SimHost host(box_world());
  host.start();
  host.send(oi::encode_drive_direct({100, 100}));
  host.run(100ms);
  host.sim.lift(true);
  const auto frame = host.latest();
  EXPECT_TRUE(frame.wheel_drop_left);
  EXPECT_TRUE(frame.wheel_drop_right);
  EXPECT_EQ(host.sim.oi().mode(), OiMode::passive);
}

TEST(FullMode, HasNoSafetyDrops) {
  SimHost host(world_with_cliff_ahead());
  host.start(oi::encode_full());
  host.send(oi::encode_drive_direct({150, 150}));
  host.run(200ms);
  host.sim.lift(true);
  host.run(100ms);
  EXPECT_EQ(host.sim.oi().mode(), OiMode::full);
}

// Starts just short of the contacts, facing the dock, and drives on.
SimHost host_driving_onto_dock(oi::Bytes mode) {
  World w = box_world(true);
  Pose docked = docked_pose(w.dock);
  docked.position_mm.y() += 150;
  w.starts[0].pose = docked;
  SimHost host(std::move(w));
  host.start(std::move(mode), {100});
  host.send(oi::encode_drive_direct({100, 100}));
  return host;
}

TEST(DockContacts, PoweredContactsDropSafeToPassiveAndCharge) {
  auto host = host_driving_onto_dock(oi::encode_safe());
  host.run(3s);
  EXPECT_TRUE(host.sim.on_dock_contacts());
  EXPECT_EQ(host.sim.oi().mode(), OiMode::passive);
  const auto frame = host.latest();
  EXPECT_TRUE(frame.charging_sources.home_base);
  EXPECT_TRUE(frame.is_charging());
  EXPECT_GT(frame.current_ma, 0);
}

TEST(DockContacts, FullModeOnTheContactsDoesNotCharge) {
  auto host = host_driving_onto_dock(oi::encode_full());
  host.run(1500ms);
  host.send(oi::encode_drive_direct({0, 0}));
  host.run(2s);
  ASSERT_TRUE(host.sim.on_dock_contacts());
  const auto frame = host.latest();
  EXPECT_EQ(frame.oi_mode, OiMode::full);
  EXPECT_TRUE(frame.charging_sources.home_base);
  EXPECT_FALSE(frame.is_charging());
  EXPECT_LT(frame.current_ma, 0);
}

bool has_event(const Simulation& sim, EventKind kind) {
  const auto& e = sim.events();
  return std::any_of(e.begin(), e.end(), [&](const SimEvent& x) { return x.kind == kind; });
}

// Full on the contacts stops the charger: the runner counts that as a loss of charging.
TEST(DockContacts, FullOnTheContactsStopsChargingAndSaysSo) {
  auto host = host_driving_onto_dock(oi::encode_safe());
  host.run(3s);
  ASSERT_TRUE(host.sim.charging());
  EXPECT_FALSE(has_event(host.sim, EventKind::charging_stopped));
  host.send(oi::encode_full());
  host.run(20ms);
  EXPECT_FALSE(host.sim.charging());
  EXPECT_TRUE(has_event(host.sim, EventKind::charging_stopped));
}

TEST(DockContacts, SafeEnteredOnTheContactsDropsBackAtOnce) {
  auto host = host_driving_onto_dock(oi::encode_safe());
  host.run(3s);
  host.send(oi::encode_safe());
  host.run(10ms);
  EXPECT_EQ(host.sim.oi().mode(), OiMode::passive);
}

TEST(DockContacts, ChargingStateTakesTheDetectDelayToAppear) {
  auto host = host_driving_onto_dock(oi::encode_safe());
  SensorFrame first_contact{};
  bool seen = false;
  for (const auto& f : host.run(3s)) {
    if (f.charging_sources.home_base && !seen) {
      first_contact = f;
      seen = true;
    }
  }
  ASSERT_TRUE(seen);
  EXPECT_FALSE(first_contact.is_charging());
}

}  // namespace
}  // namespace behave::sim

namespace behave::sim {
namespace {

TEST(WheelDrops, AWorldRegionDropsTheWheelOverIt) {
  World w = test::box_world();
  w.wheel_drop_regions.push_back(
      {{Vec2(3000, 2800), Vec2(3100, 2800), Vec2(3100, 2900), Vec2(3000, 2900)}});
  test::SimHost host(std::move(w));
  host.start();
  const auto frame = host.latest();
  EXPECT_TRUE(frame.wheel_drop_right);  // the right wheel is at y = 3000 - 117.5
  EXPECT_FALSE(frame.wheel_drop_left);
  EXPECT_EQ(host.sim.oi().mode(), OiMode::passive);
}

}  // namespace
}  // namespace behave::sim
