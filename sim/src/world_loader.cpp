// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/world_loader.hpp"

#include "behave/toml/toml_fields.hpp"

namespace behave::sim {
namespace {

// A world is at most a kilometre across each way; beyond that (or nan, or inf) the geometry
// loses its precision, so it is a typo, not a home.
constexpr double max_coordinate_mm = 1e6;

bool is_coordinate(double mm) {
  return mm >= -max_coordinate_mm && mm <= max_coordinate_mm;
}

std::optional<Vec2> read_point(const toml::node& node) {
  const auto* pair = node.as_array();
  if (!pair || pair->size() != 2) return std::nullopt;
  auto x = (*pair)[0].value<double>();
  auto y = (*pair)[1].value<double>();
  if (!x || !y || !is_coordinate(*x) || !is_coordinate(*y)) return std::nullopt;
  return Vec2(*x, *y);
}

Polygon read_polygon(TomlFields& fields, std::size_t min_points) {
  Polygon polygon;
  const auto* points = fields.array("points");
  if (!points) {
    fields.errors().add(fields.node().source(), fields.key_path("points"), "missing required key");
    return polygon;
  }
  for (const auto& node : *points) {
    auto point = read_point(node);
    if (!point) {
      fields.errors().add(
          node.source(), fields.key_path("points"),
          "each point must be [x_mm, y_mm], finite and within 1e6 mm of the origin");
      return polygon;
    }
    polygon.points.push_back(*point);
  }
  if (polygon.points.size() < min_points) {
    fields.errors().add(points->source(), fields.key_path("points"),
                        "needs at least " + std::to_string(min_points) + " points");
  }
  fields.reject_unknown_keys();
  return polygon;
}

// Each entry of an array of tables, read by `read_one`.
template <class ReadOne>
void for_each_table(TomlFields& fields, std::string_view key, ReadOne read_one) {
  const auto* entries = fields.array(key);
  if (!entries) return;
  std::size_t index = 0;
  for (const auto& node : *entries) {
    const auto prefix = fields.key_path(key) + "[" + std::to_string(index++) + "]";
    if (const auto* table = node.as_table()) {
      TomlFields entry(*table, prefix, fields.errors());
      read_one(entry);
    } else {
      fields.errors().add(node.source(), prefix, "expected a table");
    }
  }
}

std::vector<Polygon> read_polygons(TomlFields& fields, std::string_view key,
                                   std::size_t min_points) {
  std::vector<Polygon> out;
  for_each_table(fields, key,
                 [&](TomlFields& entry) { out.push_back(read_polygon(entry, min_points)); });
  return out;
}

std::vector<Obstacle> read_obstacles(TomlFields& fields) {
  std::vector<Obstacle> out;
  for_each_table(fields, "obstacle", [&](TomlFields& entry) {
    Obstacle o;
    entry.read("blocks_ir", o.blocks_ir).read("blocks_body", o.blocks_body);
    static_cast<Polygon&>(o) = read_polygon(entry, 3);
    out.push_back(o);
  });
  return out;
}

// [[rug]] slips (speed_factor 0.85 unless given); [[threshold]] slows (0.5).
void read_floor_patches(TomlFields& fields, std::string_view key, double speed_factor,
                        std::vector<FloorPatch>& out) {
  for_each_table(fields, key, [&](TomlFields& entry) {
    FloorPatch patch;
    patch.speed_factor = speed_factor;
    entry.read_in("speed_factor", patch.speed_factor, 0.05, 1.0);
    static_cast<Polygon&>(patch) = read_polygon(entry, 3);
    out.push_back(patch);
  });
}

Pose read_pose(TomlFields& fields) {
  double x = 0, y = 0, heading = 0;
  fields.read_in("x_mm", x, -max_coordinate_mm, max_coordinate_mm, true)
      .read_in("y_mm", y, -max_coordinate_mm, max_coordinate_mm, true)
      .read_in("heading_deg", heading, -720, 720, true);
  return {Vec2(x, y), degrees_to_radians(heading)};
}

void read_dock(TomlFields& f, DockModel& d) {
  d.pose = read_pose(f);
  f.read_in("buoy_range_mm", d.buoy_range_mm, 100, 10000)
      .read_in("buoy_lobe_deg", d.buoy_lobe_deg, 1, 180)
      .read_in("buoy_overlap_deg", d.buoy_overlap_deg, 0, 90)
      .read_in("force_field_radius_mm", d.force_field_radius_mm, 0, 5000)
      .read_in("body_depth_mm", d.body_depth_mm, 10, 500)
      .read_in("body_width_mm", d.body_width_mm, 10, 1000)
      .read_in("contact_lateral_mm", d.contact_lateral_mm, 1, 200)
      .read_in("contact_heading_deg", d.contact_heading_deg, 1, 90)
      .read_in("charge_detect_delay_s", d.charge_detect_delay_s, 0, 10)
      .read_in("reflection_range_scale", d.reflection_range_scale, 0, 1)
      .read_in("beam_flicker", d.beam_flicker, 0, 1);
  f.reject_unknown_keys();
}

template <class Read>
void read_table(TomlFields& fields, std::string_view key, Read read) {
  if (const auto* table = fields.table(key)) {
    TomlFields sub(*table, fields.key_path(key), fields.errors());
    read(sub);
    sub.reject_unknown_keys();
  }
}

void read_models(TomlFields& f, World& w) {
  read_table(f, "receivers", [&](TomlFields& r) {
    r.read_in("omni_fov_deg", w.receivers.omni_fov_deg, 1, 360)
        .read_in("side_yaw_deg", w.receivers.side_yaw_deg, 0, 180)
        .read_in("side_fov_deg", w.receivers.side_fov_deg, 1, 360)
        .read_in("side_range_scale", w.receivers.side_range_scale, 0.1, 2)
        .read_in("omni_forward_mm", w.receivers.omni_forward_mm, 0, 200);
  });
  read_table(f, "light_bumps", [&](TomlFields& l) {
    l.read_in("yaw_left_deg", w.light_bumps.yaw_left_deg, 0, 180)
        .read_in("yaw_front_left_deg", w.light_bumps.yaw_front_left_deg, 0, 180)
        .read_in("yaw_centre_left_deg", w.light_bumps.yaw_centre_left_deg, 0, 180)
        .read_in("range_mm", w.light_bumps.range_mm, 1, 2000)
        .read_in("half_signal_mm", w.light_bumps.half_signal_mm, 1, 1000)
        .read_in("peak_signal", w.light_bumps.peak_signal, 1, 4095)
        .read_in("detect_signal", w.light_bumps.detect_signal, 0, 4095);
  });
  read_table(f, "bumper", [&](TomlFields& b) {
    b.read_in("both_within_deg", w.bumper.both_within_deg, 0, 90)
        .read_in("side_to_deg", w.bumper.side_to_deg, 0, 180)
        .read_in("press_mm_s", w.bumper.press_mm_s, 0, 500)
        .read_in("rear_friction", w.bumper.rear_friction, 0, 10);
  });
  read_table(f, "noise", [&](TomlFields& n) {
    n.read_in("light_bump_sd", w.noise.light_bump_sd, 0, 1000)
        .read_in("cliff_signal_sd", w.noise.cliff_signal_sd, 0, 1000)
        .read_in("ir_dropout", w.noise.ir_dropout, 0, 1)
        .read_in("wheel_slip_sd", w.noise.wheel_slip_sd, 0, 0.5);
  });
  read_table(f, "battery", [&](TomlFields& b) {
    b.read_in("capacity_mah", w.battery.capacity_mah, 1, 65535)
        .read_in("charge_mah", w.battery.charge_mah, 0, 65535)
        .read_in("idle_current_ma", w.battery.idle_current_ma, -5000, 0)
        .read_in("drive_current_ma_per_mm_s", w.battery.drive_current_ma_per_mm_s, -100, 0)
        .read_in("charging_current_ma", w.battery.charging_current_ma, 0, 5000)
        .read_in("temperature_c", w.battery.temperature_c, -40, 80);
  });
  read_table(f, "robot", [&](TomlFields& r) { r.read_in("reset_boot_s", w.reset_boot_s, 0, 60); });
  read_table(f, "floor", [&](TomlFields& fl) {
    fl.read_in("cliff_floor_signal", w.cliff_floor_signal, 0, 4095)
        .read_in("cliff_drop_signal", w.cliff_drop_signal, 0, 4095)
        .read_in("cliff_dark_floor_signal", w.cliff_dark_floor_signal, 0, 4095)
        .read_in("max_acceleration_mm_s2", w.max_acceleration_mm_s2, 10, 100000)
        .read("wheel_over_edge_falls", w.wheel_over_edge_falls)
        .read_in("wheel_tip_mm", w.wheel_tip_mm, 0, 200);
  });
}

// "table.key=value" into the parsed file; the value is read as TOML.
Status apply_override(toml::table& root, const std::string& text) {
  const auto eq = text.find('=');
  const auto dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    return Error{"--set " + text + ": expected table.key=value"};
  const std::string table = text.substr(0, dot), key = text.substr(dot + 1, eq - dot - 1);
  toml::table value;
  try {
    value = toml::parse("v = " + text.substr(eq + 1));
  } catch (const toml::parse_error&) {
    return Error{"--set " + text + ": the value is not a TOML value (quote strings)"};
  }
  auto* sub = root[table].as_table();
  if (!sub) {
    root.insert_or_assign(table, toml::table{});
    sub = root[table].as_table();
  }
  sub->insert_or_assign(key, *value.get("v"));
  return {};
}

Result<World> world_from(Result<toml::table> parsed, const std::string& path,
                         const std::vector<std::string>& overrides) {
  if (!parsed) return Error{parsed.error()};
  for (const auto& o : overrides) {
    if (auto applied = apply_override(*parsed, o); !applied) return Error{applied.error()};
  }
  TomlErrors errors{path, {}};
  TomlFields f(*parsed, "", errors);
  World w;
  std::int64_t seed = 1;
  f.read("name", w.name).read("seed", seed);
  w.seed = static_cast<std::uint64_t>(seed);
  w.walls = read_polygons(f, "wall", 2);
  w.obstacles = read_obstacles(f);
  w.cliffs = read_polygons(f, "cliff", 3);
  w.wheel_drop_regions = read_polygons(f, "wheel_drop", 3);
  w.dark_floors = read_polygons(f, "dark_floor", 3);
  read_floor_patches(f, "rug", 0.85, w.floor_patches);
  read_floor_patches(f, "threshold", 0.5, w.floor_patches);
  if (const auto* dock = f.table("dock")) {
    TomlFields d(*dock, "dock", errors);
    w.has_dock = true;
    read_dock(d, w.dock);
  }
  read_models(f, w);
  for_each_table(f, "start", [&](TomlFields& s) {
    StartPose start;
    start.pose = read_pose(s);
    s.read_in("spread_mm", start.spread_mm, 0, 10000)
        .read_in("spread_deg", start.spread_deg, 0, 180);
    s.reject_unknown_keys();
    w.starts.push_back(start);
  });
  if (errors.ok() && w.starts.empty()) {
    errors.add(parsed->source(), "start", "a world needs at least one [[start]] pose");
  }
  f.reject_unknown_keys();
  if (!errors.ok()) return Error{errors.first};
  return w;
}

}  // namespace

Result<World> load_world(const std::string& path, const std::vector<std::string>& overrides) {
  return world_from(parse_toml_file(path), path, overrides);
}

Result<World> parse_world(std::string_view text, const std::string& source) {
  return world_from(parse_toml_text(text, source), source, {});
}

}  // namespace behave::sim
