// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace behave::sim {
namespace {

constexpr const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                   "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
constexpr const char* unknown_colour = "#555555";

const char* label_colour(int label) {
  return label < 0 ? unknown_colour : palette[static_cast<std::size_t>(label) % std::size(palette)];
}

struct Bounds {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  void add(const Vec2& p) {
    min_x = std::min(min_x, p.x());
    min_y = std::min(min_y, p.y());
    max_x = std::max(max_x, p.x());
    max_y = std::max(max_y, p.y());
  }
};

// SVG's y grows downwards; the world's y grows north.
std::string point(const Vec2& p) {
  std::ostringstream out;
  out << std::lround(p.x()) << ',' << std::lround(-p.y());
  return out.str();
}

void polyline(std::ostream& out, const Polygon& p, bool closed, const char* style) {
  out << (closed ? "<polygon" : "<polyline") << " points=\"";
  for (const auto& v : p.points)
    out << point(v) << ' ';
  out << "\" " << style << "/>\n";
}

void dock_beams(std::ostream& out, const DockModel& d) {
  const Vec2 e = d.pose.position_mm + d.pose.forward() * d.body_depth_mm;
  const double lobe = degrees_to_radians(d.buoy_lobe_deg);
  const double half_overlap = degrees_to_radians(d.buoy_overlap_deg) / 2.0;
  const auto wedge = [&](double from, double to, const char* colour) {
    const Vec2 a = e + unit_vector(d.pose.heading_rad + from) * d.buoy_range_mm;
    const Vec2 b = e + unit_vector(d.pose.heading_rad + to) * d.buoy_range_mm;
    out << "<path d=\"M" << point(e) << " L" << point(a) << " A" << std::lround(d.buoy_range_mm)
        << ',' << std::lround(d.buoy_range_mm) << " 0 0 0 " << point(b) << " Z\" fill=\"" << colour
        << "\" fill-opacity=\"0.12\" stroke=\"" << colour << "\" stroke-opacity=\"0.4\"/>\n";
  };
  wedge(-half_overlap, lobe - half_overlap, "red");
  wedge(-(lobe - half_overlap), half_overlap, "green");
  // The force field is modelled only in front of the dock (sensors.cpp): a half disc.
  const double r = d.force_field_radius_mm;
  const Vec2 right = e + unit_vector(d.pose.heading_rad - std::numbers::pi / 2) * r;
  const Vec2 left = e + unit_vector(d.pose.heading_rad + std::numbers::pi / 2) * r;
  out << "<path class=\"force-field\" d=\"M" << point(right) << " A" << std::lround(r) << ','
      << std::lround(r) << " 0 0 0 " << point(left)
      << " Z\" fill=\"none\" stroke=\"#888\" stroke-dasharray=\"20,20\"/>\n";
  polyline(out, dock_body(d), true, "fill=\"#333\"");
}

const char* event_colour(EventKind kind) {
  switch (kind) {
    case EventKind::bump:
      return "orange";
    case EventKind::cliff:
    case EventKind::fell:
    case EventKind::wheel_drop:
      return "purple";
    case EventKind::dock_contact:
    case EventKind::charging:
      return "lime";
    default:
      return "";
  }
}

}  // namespace

std::string render_svg(const World& world, std::span<const TracePoint> trace,
                       std::span<const std::string> labels, std::span<const SimEvent> events) {
  Bounds bounds;
  for (const auto& wall : world.walls)
    std::for_each(wall.points.begin(), wall.points.end(), [&](auto& p) { bounds.add(p); });
  for (const auto& t : trace)
    bounds.add(t.pose.position_mm);
  if (world.has_dock) bounds.add(world.dock.pose.position_mm);
  if (!std::isfinite(bounds.min_x)) bounds.add(Vec2::Zero());
  const double margin = 300;
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\""
      << std::lround(bounds.min_x - margin) << ' ' << std::lround(-bounds.max_y - margin) << ' '
      << std::lround(bounds.max_x - bounds.min_x + 2 * margin) << ' '
      << std::lround(bounds.max_y - bounds.min_y + 2 * margin) << "\" width=\"900\">\n";
  out << "<title>" << world.name
      << "</title>\n<rect x=\"-100000\" y=\"-100000\" width=\"200000\" "
         "height=\"200000\" fill=\"white\"/>\n";
  for (const auto& c : world.cliffs)
    polyline(out, c, true, "fill=\"#c9b3e6\" stroke=\"purple\"");
  for (const auto& r : world.wheel_drop_regions)
    polyline(out, r, true, "fill=\"#eee\" stroke=\"#999\"");
  for (const auto& f : world.floor_patches)
    polyline(out, f, true, "fill=\"#f3e2c0\" stroke=\"#c9a86a\"");
  for (const auto& d : world.dark_floors)
    polyline(out, d, true, "fill=\"#5a4a3a\" stroke=\"#333\"");
  for (const auto& o : world.obstacles) {
    // Dashed: only part of the way down (beams pass under it, or the body does).
    polyline(out, o, true,
             o.blocks_ir && o.blocks_body
                 ? "fill=\"#bbb\" stroke=\"#333\" stroke-width=\"8\""
                 : "fill=\"#ddd\" stroke=\"#333\" stroke-width=\"8\" stroke-dasharray=\"30,20\"");
  }
  for (const auto& w : world.walls)
    polyline(out, w, false, "fill=\"none\" stroke=\"black\" stroke-width=\"20\"");
  if (world.has_dock) dock_beams(out, world.dock);
  // One polyline per run of the same behaviour in control.
  for (std::size_t start = 0; start + 1 < trace.size();) {
    std::size_t end = start + 1;
    while (end + 1 < trace.size() && trace[end + 1].label == trace[start + 1].label)
      ++end;
    out << "<polyline points=\"";
    for (std::size_t k = start; k <= end; ++k)
      out << point(trace[k].pose.position_mm) << ' ';
    out << "\" fill=\"none\" stroke=\"" << label_colour(trace[start + 1].label)
        << "\" stroke-width=\"12\" stroke-linejoin=\"round\"/>\n";
    start = end;
  }
  for (const auto& e : events) {
    const char* colour = event_colour(e.kind);
    if (*colour == '\0') continue;
    out << "<circle cx=\"" << std::lround(e.where_mm.x()) << "\" cy=\""
        << std::lround(-e.where_mm.y()) << "\" r=\"30\" fill=\"" << colour
        << "\" stroke=\"black\" stroke-width=\"4\"/>\n";
  }
  if (!trace.empty()) {
    const Pose& end = trace.back().pose;
    const Vec2 nose = end.position_mm + end.forward() * 174.0;
    out << "<circle cx=\"" << std::lround(end.position_mm.x()) << "\" cy=\""
        << std::lround(-end.position_mm.y())
        << "\" r=\"174\" fill=\"none\" stroke=\"#222\" stroke-width=\"8\"/>\n<line x1=\""
        << std::lround(end.position_mm.x()) << "\" y1=\"" << std::lround(-end.position_mm.y())
        << "\" x2=\"" << std::lround(nose.x()) << "\" y2=\"" << std::lround(-nose.y())
        << "\" stroke=\"#222\" stroke-width=\"8\"/>\n";
  }
  // Legend: one swatch per behaviour label, and the event colours.
  double y = -bounds.max_y - margin + 80;
  const double x = bounds.min_x - margin + 40;
  for (std::size_t i = 0; i < labels.size(); ++i, y += 90) {
    out << "<rect x=\"" << std::lround(x) << "\" y=\"" << std::lround(y - 50)
        << "\" width=\"60\" height=\"60\" fill=\"" << label_colour(static_cast<int>(i))
        << "\"/><text x=\"" << std::lround(x + 80) << "\" y=\"" << std::lround(y)
        << "\" font-size=\"70\">" << labels[i] << "</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace behave::sim
